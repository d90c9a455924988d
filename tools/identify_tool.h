// `mvdc identify-tool LOG.csv [--graph G]` (docs/hardware.md, "Identifying the tool"): the tool's
// mass, centre of mass and the sensor bias from a log of the wrist sensor at several static
// orientations (tools/static_poses.h finds them, framework/tool_identification.h solves).
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/graph.h"
#include "framework/tool_identification.h"
#include "tools/static_poses.h"

namespace mvdc::sim {

struct ToolIdentificationResult {
  std::vector<StaticPose> poses;
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};  ///< m/s^2, world
  ToolEstimate estimate;
};

/// The static poses of `log` and the estimate. With `graph` (its `sensor:` section) the reading's
/// sign, the sensor frame and gravity are the graph's; without, +1, the tool frame and (0, 0, -9.81).
/// Throws LogError for a bad log and IllPosedPoses for too few or too similar poses.
ToolIdentificationResult identify_tool_from_log(const std::string& log, const Graph* graph);

/// What `mvdc identify-tool` prints: the poses, the estimate with its residuals and condition
/// numbers, and the `sensor:` lines to paste into the graph.
std::string tool_identification_report(const std::string& log, const ToolIdentificationResult& result);

}  // namespace mvdc::sim
