#include "scenario/robot_spec.h"

#include <filesystem>

#include <fmt/format.h>

#include "scenario/robots/robot_read.h"
#include "scenario/robots/robot_type.h"
#include "scenario/scenario_keys.h"

namespace mvdc::sim {

namespace robot_read {

std::optional<AxisVector> read_list(const ConfigNode& node, int n, Diagnostics& d) {
  if (!node.is_sequence() || static_cast<int>(node.size()) != n) {
    d.error(node.mark(), node.path(), fmt::format("expected a list of {} numbers, found {}", n, node.describe()));
    return std::nullopt;
  }
  AxisVector out(n);
  for (int i = 0; i < n; ++i) {
    auto v = read_number(node.at(static_cast<std::size_t>(i)), d);
    if (!v) return std::nullopt;
    out[i] = *v;
  }
  return out;
}

namespace {

// A mapping of the robot section read strictly by its key section.
struct RobotSubsection {
  ConfigNode node;
  ParamValues values;
};

// The mapping under `key`, when given and read without an error (its errors reported).
std::optional<RobotSubsection> read_subsection(MappingReader& robot_reader, std::string_view key,
                                               const KeySection& keys, Diagnostics& d) {
  auto node = robot_reader.take(key);
  if (!node) return std::nullopt;
  MappingReader r(*node, d);
  if (!r.ok()) return std::nullopt;
  r.declare_keys(keys.names());
  const std::size_t errors = d.size();
  ParamValues values = read_params(keys.keys, r, 0, d);
  r.finish();
  if (d.size() != errors) return std::nullopt;
  return RobotSubsection{*node, std::move(values)};
}

}  // namespace

// `position_servo: {bandwidth, damping_ratio, dead_time}` (sim/position_servo.h).
void read_position_servo(MappingReader& robot_reader, RobotSpec& robot, Diagnostics& d) {
  const auto section = read_subsection(robot_reader, "position_servo", scenario_keys::position_servo(), d);
  if (!section) return;
  const ParamValues& values = section->values;
  PositionServoParams servo;
  servo.bandwidth = values.number("bandwidth");
  servo.damping_ratio = values.number("damping_ratio");
  servo.dead_time = values.number("dead_time");
  robot.position_servo = servo;
}

// `tool: {shape: point | disc | sphere, radius, ring_points}` (sim/tool_shape.h).
void read_tool(MappingReader& robot_reader, RobotSpec& robot, Diagnostics& d) {
  const auto section = read_subsection(robot_reader, "tool", scenario_keys::tool(), d);
  if (!section) return;
  const ParamValues& values = section->values;
  const std::string shape = values.choice("shape");
  const bool disc = shape == "disc", ball = shape == "sphere";
  if ((disc || ball) && !values.given("radius")) {
    d.error(section->node.mark(), section->node.path(), fmt::format("a {} tool needs its `radius` (m)", shape));
    return;
  }
  if (!disc && !ball && values.given("radius")) {
    d.error(values.mark("radius"), values.path("radius"), "`radius` is a disc's or a sphere's; a point tool has none");
    return;
  }
  if (!disc && values.given("ring_points")) {
    d.error(values.mark("ring_points"), values.path("ring_points"),
            fmt::format("`ring_points` is a disc's; a {} tool has none", shape));
    return;
  }
  ToolShape tool;
  if (disc || ball) {
    tool.kind = disc ? ToolKind::kDisc : ToolKind::kSphere;
    tool.radius = values.number("radius");
  }
  if (disc) tool.ring_points = static_cast<int>(values.integer("ring_points"));
  robot.tool = tool;
}

std::optional<JointVector> read_joint_list(const ConfigNode& node, int n, Diagnostics& d) {
  if (!node.is_sequence() || static_cast<int>(node.size()) != n) {
    d.error(node.mark(), node.path(),
            fmt::format("expected a list of {} numbers (one per joint), found {}", n, node.describe()));
    return std::nullopt;
  }
  JointVector out(n);
  for (int i = 0; i < n; ++i) {
    auto v = read_number(node.at(static_cast<std::size_t>(i)), d);
    if (!v) return std::nullopt;
    out[i] = *v;
  }
  return out;
}

std::optional<Eigen::Vector3d> read_vec3(const ConfigNode& node, Diagnostics& d) {
  auto v = read_list(node, 3, d);
  if (!v) return std::nullopt;
  return Eigen::Vector3d((*v)[0], (*v)[1], (*v)[2]);
}

}  // namespace robot_read

void read_robot(const ConfigNode& node, const std::string& base_dir, RobotSpec& robot, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  std::vector<std::string> types;
  for (const RobotType* t : robot_types()) types.push_back(t->name);
  const RobotType* type = find_robot_type(robot.type);  // the default type, unless one is named
  if (auto t = r.require("type", join_names(types))) {
    if (auto name = read_string(*t, d)) {
      type = find_robot_type(*name);
      if (type) robot.type = *name;  // an unknown name leaves the default: every later check knows it
      if (!type) {
        d.error(t->mark(), t->path(),
                fmt::format("unknown robot type '{}'; valid types: {}", *name, join_names(types)));
        for (const auto& [k, v] : node.entries()) r.allow(k.text());  // nothing more to check
      }
    }
  }
  if (type) {
    r.declare_keys(type->keys.names());
    type->read(r, node, base_dir, robot, d);
  }
  r.finish();
}

std::vector<std::string> robot_task_axes(const RobotSpec& robot) {
  const RobotType* type = find_robot_type(robot.type);
  return type ? type->task_axes(robot) : std::vector<std::string>{};
}

void check_position_servo(const RobotSpec& robot, const Graph& graph, const ConfigNode& robot_node, Diagnostics& d) {
  const GraphNode* command = nullptr;
  bool position = false;
  for (const GraphNode& node : graph.nodes()) {
    if (node.role != NodeRole::kCommand) continue;
    if (!command || node.impl->commands_joint_positions()) command = &node;
    position = position || node.impl->commands_joint_positions();
  }
  const auto servo = robot_node.find("position_servo");
  if (position && !robot.position_servo && !servo) {
    d.error(robot_node.mark(), robot_node.child_path("position_servo"),
            fmt::format("missing: the controller's command node '{}' commands joint positions, so the arm needs its "
                        "position servo ({{bandwidth: Hz, damping_ratio, dead_time: s}})",
                        command->name));
  }
  if (!position && servo) {
    d.error(servo->mark(), servo->path(),
            fmt::format("the controller commands torque{}: a position servo takes a graph whose command node commands "
                        "joint positions (joint_position_command)",
                        command ? fmt::format(" (its command node '{}')", command->name) : std::string()));
  }
  if (position && robot.position_servo) {
    const double dead_time = robot.position_servo->dead_time;
    const double periods = dead_time / graph.control_period();
    if (std::abs(periods - std::round(periods)) > 1e-9 * std::max(1.0, periods)) {
      const auto at = servo ? servo->find("dead_time") : std::nullopt;
      d.error(at ? at->mark() : robot_node.mark(), robot_node.child_path("position_servo") + ".dead_time",
              fmt::format("{:g} s is not a multiple of the control period {:g} s", dead_time, graph.control_period()));
    }
  }
}

PositionServo::MassMatrix mass_matrix_function(const RobotSpec& robot) { return robot_type(robot).mass_matrix(robot); }

Simulation::RobotFactory robot_factory(const RobotSpec& robot) { return robot_type(robot).factory(robot); }

JointVector initial_joint_positions(const RobotModel& model, const RobotSpec& robot) {
  if (robot.initial_joint_positions) return *robot.initial_joint_positions;
  if (!robot.initial_tool_position) throw std::invalid_argument("no initial_joint_positions given");
  return model.inverse_kinematics(*robot.initial_tool_position);
}

}  // namespace mvdc::sim
