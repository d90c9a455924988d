#include "sim/runner/robot_spec.h"

#include <fmt/format.h>

namespace mvdc::sim {

namespace {

std::optional<double> read_positive(const ConfigNode& node, Diagnostics& d) {
  auto v = read_number(node, d);
  if (v && !(*v > 0.0)) {
    d.error(node.mark(), node.path(), fmt::format("must be positive, found {:g}", *v));
    return std::nullopt;
  }
  return v;
}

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

void read_planar(MappingReader& r, const ConfigNode& node, RobotSpec& robot, Diagnostics& d) {
  if (auto n = r.take("link_lengths")) {
    if (auto v = read_list(*n, 2, d)) {
      if ((v->array() > 0.0).all()) { robot.arm.l1 = (*v)[0]; robot.arm.l2 = (*v)[1]; }
      else d.error(n->mark(), n->path(), "link lengths must be positive");
    }
  }
  if (auto n = r.take("link_masses")) {
    if (auto v = read_list(*n, 2, d)) {
      if ((v->array() > 0.0).all()) { robot.arm.m1 = (*v)[0]; robot.arm.m2 = (*v)[1]; }
      else d.error(n->mark(), n->path(), "link masses must be positive");
    }
  }
  if (auto n = r.take("tip_radius")) {
    if (auto v = read_positive(*n, d)) robot.arm.tip_radius = *v;
  }
  if (auto n = r.take("gravity_compensation")) {
    if (auto v = read_bool(*n, d)) robot.arm.gravity_compensation = *v;
  }
  auto tool = r.take("initial_tool_position");
  auto joints = r.take("initial_joint_positions");
  if (tool && joints) d.error(joints->mark(), joints->path(), "give either initial_tool_position or initial_joint_positions, not both");
  if (tool) robot.initial_tool_position = read_list(*tool, 2, d);
  if (joints) {
    if (auto v = read_list(*joints, 2, d)) robot.initial_joint_positions = JointVector(*v);
  }
  if (!tool && !joints) d.error(node.mark(), node.child_path("initial_tool_position"), "missing required key (or initial_joint_positions)");
}

}  // namespace

void read_robot(const ConfigNode& node, const std::string& base_dir, RobotSpec& robot, Diagnostics& d) {
  (void)base_dir;
  MappingReader r(node, d);
  if (!r.ok()) return;
  const std::vector<std::string> types{"planar_2link"};
  if (auto t = r.require("type", join_names(types))) {
    if (auto name = read_string(*t, d)) {
      robot.type = *name;
      if (std::find(types.begin(), types.end(), *name) == types.end()) {
        d.error(t->mark(), t->path(), fmt::format("unknown robot type '{}'; valid types: {}", *name, join_names(types)));
        for (const auto& [k, v] : node.entries()) r.allow(k.text());  // nothing more to check
      }
    }
  }
  if (robot.type == "planar_2link") read_planar(r, node, robot, d);
  r.finish();
}

std::vector<std::string> robot_task_axes(const RobotSpec& robot) {
  if (robot.type == "planar_2link") return {"x", "z"};
  return {};
}

Simulation::RobotFactory robot_factory(const RobotSpec& robot) {
  const PlanarArmParams arm = robot.arm;
  return [arm](World& world) -> std::unique_ptr<RobotModel> { return std::make_unique<PlanarArm>(world, arm); };
}

JointVector initial_joint_positions(const RobotModel& model, const RobotSpec& robot) {
  if (robot.initial_joint_positions) return *robot.initial_joint_positions;
  return model.inverse_kinematics(*robot.initial_tool_position);
}

}  // namespace mvdc::sim
