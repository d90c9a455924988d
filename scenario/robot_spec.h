// The `robot:` section of a scenario: which arm, its parameters and its initial configuration;
// and how to build it inside a Simulation.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "framework/config_node.h"
#include "framework/graph.h"
#include "framework/types.h"
#include "sim/planar_arm.h"
#include "sim/position_servo.h"
#include "sim/simulation.h"
#include "sim/urdf_arm.h"

namespace mvdc::sim {

struct RobotSpec {
  std::string type = "planar_2link";
  PlanarArmParams arm;                                 ///< planar_2link
  UrdfArmParams urdf;                                  ///< urdf (urdf.chain is loaded while reading)
  std::string urdf_path;                               ///< urdf: the file, resolved against the scenario's folder
  std::optional<AxisVector> initial_tool_position;     ///< on the task axes, m (IK)
  std::optional<JointVector> initial_joint_positions;  ///< rad
  /// `position_servo:` the arm takes joint position commands through this servo (a graph whose
  /// command node commands joint positions needs it; a torque graph must not have it).
  std::optional<PositionServoParams> position_servo;
  /// `tool:` the shape that touches the environment (sim/tool_shape.h; a URDF arm's): a point by default.
  ToolShape tool;
};

/// Reads `robot:` strictly; files it names are relative to `base_dir`.
void read_robot(const ConfigNode& node, const std::string& base_dir, RobotSpec& robot, Diagnostics& diagnostics);
/// The task axes the robot offers ({} when unknown because of an earlier error).
std::vector<std::string> robot_task_axes(const RobotSpec& robot);
/// Checks `position_servo:` against the controller graph: present exactly when the graph's command
/// node commands joint positions, its dead time a whole number of the graph's control periods.
/// `robot_node` is the scenario's `robot:` mapping (for the positions of the errors).
void check_position_servo(const RobotSpec& robot, const Graph& graph, const ConfigNode& robot_node,
                          Diagnostics& diagnostics);
/// The joint-space mass matrix M(q) of the robot's model (the position servo's), kg*m^2.
PositionServo::MassMatrix mass_matrix_function(const RobotSpec& robot);
/// Builds the robot inside a Simulation's world.
Simulation::RobotFactory robot_factory(const RobotSpec& robot);
/// The initial joint positions: given, or by IK from the initial tool position.
JointVector initial_joint_positions(const RobotModel& model, const RobotSpec& robot);

}  // namespace mvdc::sim
