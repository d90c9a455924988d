// The small readers the robot types share (robot_spec.cc).
#pragma once

#include <optional>

#include <Eigen/Core>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "framework/types.h"
#include "scenario/robot_spec.h"

namespace mvdc::sim::robot_read {

/// A list of exactly n numbers.
std::optional<AxisVector> read_list(const ConfigNode& node, int n, Diagnostics& d);
/// One number per joint (n joints).
std::optional<JointVector> read_joint_list(const ConfigNode& node, int n, Diagnostics& d);
std::optional<Eigen::Vector3d> read_vec3(const ConfigNode& node, Diagnostics& d);
/// `position_servo: {bandwidth, damping_ratio, dead_time}` (sim/position_servo.h), when given.
void read_position_servo(MappingReader& robot_reader, RobotSpec& robot, Diagnostics& d);
/// `tool: {shape, radius, ring_points}` (sim/tool_shape.h), when given.
void read_tool(MappingReader& robot_reader, RobotSpec& robot, Diagnostics& d);

}  // namespace mvdc::sim::robot_read
