// The fixed points a graph's sources send the tool to: a target's position, a trajectory's start
// and waypoints, in the world on the graph's axes, each with its place in the file. The robot
// types check them against their reach (scenario/robots/).
#pragma once

#include <string>
#include <vector>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "framework/types.h"

namespace mvdc::sim {

struct ScenarioCase;

struct SourcePoint {
  AxisVector world;  ///< m, world frame, on the graph's axes (in their order), after the task frame
  SourceMark mark;   ///< the point's value in the file
  std::string path;  ///< its key path, e.g. controller.nodes.target.position
  bool target;       ///< a target's position (held), not a point of a path (passed through)
};

/// The points of every source node on all of the graph's axes (graph_root: the controller's tree).
std::vector<SourcePoint> source_points(const ScenarioCase& c, const ConfigNode& graph_root);

/// Reports an unreachable point (`why`: the robot's reason): an error on a path (the arm would run
/// to full stretch with an ever larger command), a warning on a target (its spring pulls the arm
/// to full stretch, where the command is not delivered, fault 512; e.g. a position written in mm).
void report_unreachable(const SourcePoint& point, const std::string& why, Diagnostics& d);

}  // namespace mvdc::sim
