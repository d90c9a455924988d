// One robot type of a scenario's `robot:` (planar_2link, urdf): its keys, reader, joints, task
// axes, checks and how it is built for the world, in one table, one file per type
// (scenario/robots/<type>.cc, its keys in <type>.h), registered in RobotTypeList (robot_list.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "framework/param_decl.h"
#include "scenario/robot_spec.h"

namespace mvdc::sim {

struct ScenarioCase;

struct RobotType {
  const char* name;  ///< its `type:` under robot
  /// Its `robot:` section (scenario_keys::robot(): its keys, in <type>.h, after `type`).
  const KeySection& keys;
  /// Reads its keys from the `robot:` mapping (files relative to base_dir) into robot, every error to d.
  void (*read)(MappingReader& r, const ConfigNode& node, const std::string& base_dir, RobotSpec& robot, Diagnostics& d);
  /// Its joint count (-1 when unknown because of an earlier error).
  int (*joints)(const RobotSpec& robot);
  /// The task axes it offers ({} when unknown because of an earlier error).
  std::vector<std::string> (*task_axes)(const RobotSpec& robot);
  /// The tool point at t = 0, m, world (nullopt when it cannot be computed).
  std::optional<Eigen::Vector3d> (*initial_tool_point)(const RobotSpec& robot);
  /// Its own checks of a case (root: the scenario tree, graph_root: the controller's), in file order.
  void (*check)(const ScenarioCase& c, const ConfigNode& root, const ConfigNode& graph_root, Diagnostics& d);
  /// The joint-space mass matrix M(q) of its model, kg*m^2.
  PositionServo::MassMatrix (*mass_matrix)(const RobotSpec& robot);
  /// Builds it inside a Simulation's world.
  Simulation::RobotFactory (*factory)(const RobotSpec& robot);
  bool orientation;  ///< it reports its tool orientation (a wrist sensor needs one)
  bool planar;       ///< the paper's two-link arm in the x-z plane (the viewer draws its links)
};

/// Every robot type, in the order the messages list them.
const std::vector<const RobotType*>& robot_types();
/// The type named `name`, nullptr for none.
const RobotType* find_robot_type(const std::string& name);
/// The type of a robot read without error (std::logic_error otherwise).
const RobotType& robot_type(const RobotSpec& robot);

}  // namespace mvdc::sim
