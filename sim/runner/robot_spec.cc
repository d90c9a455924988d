#include "sim/runner/robot_spec.h"

#include <filesystem>

#include <fmt/format.h>

#include "sim/runner/scenario_keys.h"

namespace mvdc::sim {

namespace {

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

// `position_servo: {bandwidth, damping_ratio, dead_time}` (sim/position_servo.h).
void read_position_servo(MappingReader& robot_reader, RobotSpec& robot, Diagnostics& d) {
  auto node = robot_reader.take("position_servo");
  if (!node) return;
  MappingReader r(*node, d);
  if (!r.ok()) return;
  const KeySection& keys = scenario_keys::position_servo();
  r.declare_keys(keys.names());
  const std::size_t errors = d.size();
  const ParamValues values = read_params(keys.keys, r, 0, d);
  r.finish();
  if (d.size() != errors) return;
  PositionServoParams servo;
  servo.bandwidth = values.number("bandwidth");
  servo.damping_ratio = values.number("damping_ratio");
  servo.dead_time = values.number("dead_time");
  robot.position_servo = servo;
}

void read_planar(MappingReader& r, const ConfigNode& node, RobotSpec& robot, Diagnostics& d) {
  if (auto n = r.take("link_lengths")) {
    if (auto v = read_list(*n, 2, d)) {
      if ((v->array() > 0.0).all()) {
        robot.arm.l1 = (*v)[0];
        robot.arm.l2 = (*v)[1];
      } else d.error(n->mark(), n->path(), "link lengths must be positive");
    }
  }
  if (auto n = r.take("link_masses")) {
    if (auto v = read_list(*n, 2, d)) {
      if ((v->array() > 0.0).all()) {
        robot.arm.m1 = (*v)[0];
        robot.arm.m2 = (*v)[1];
      } else d.error(n->mark(), n->path(), "link masses must be positive");
    }
  }
  if (auto n = r.take("tip_radius")) {
    if (auto v = read_positive(*n, d)) robot.arm.tip_radius = *v;
  }
  if (auto n = r.take("gravity_compensation")) {
    if (auto v = read_bool(*n, d)) robot.arm.gravity_compensation = *v;
  }
  read_position_servo(r, robot, d);
  auto tool = r.take("initial_tool_position");
  auto joints = r.take("initial_joint_positions");
  if (tool && joints)
    d.error(joints->mark(), joints->path(), "give either initial_tool_position or initial_joint_positions, not both");
  if (tool) robot.initial_tool_position = read_list(*tool, 2, d);
  if (joints) {
    if (auto v = read_list(*joints, 2, d)) robot.initial_joint_positions = JointVector(*v);
  }
  if (!tool && !joints)
    d.error(node.mark(), node.child_path("initial_tool_position"), "missing required key (or initial_joint_positions)");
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

// `type: urdf` (docs/robots.md).
void read_urdf(MappingReader& r, const ConfigNode& node, const std::string& base_dir, RobotSpec& robot,
               Diagnostics& d) {
  namespace fs = std::filesystem;
  UrdfArmParams& arm = robot.urdf;
  auto file = r.require("urdf", "the URDF file, relative to the scenario's folder");
  auto tool = r.require("tool_link", "the link that carries the tool point");
  auto base = r.take("base_link");
  std::optional<std::string> file_name, tool_name, base_name;
  if (file) file_name = read_string(*file, d);
  if (tool) tool_name = read_string(*tool, d);
  if (base) base_name = read_string(*base, d);
  if (file_name && tool_name && (!base || base_name)) {
    fs::path p(*file_name);
    if (p.is_relative()) p = fs::path(base_dir) / p;
    robot.urdf_path = p.lexically_normal().string();
    try {
      arm.chain = UrdfChain::load(robot.urdf_path, *tool_name, base_name.value_or(std::string()));
    } catch (const UrdfError& e) {
      const ConfigNode& at = e.kind() == UrdfError::Kind::kToolLink   ? *tool
                             : e.kind() == UrdfError::Kind::kBaseLink ? *base
                                                                      : *file;
      d.error(at.mark(), at.path(), e.what());
    }
  }
  if (auto n = r.take("tool_offset")) {
    if (auto v = read_vec3(*n, d)) arm.tool_offset = *v;
  }
  if (auto n = r.take("base_position")) {
    if (auto v = read_vec3(*n, d)) arm.base_position = *v;
  }
  if (auto n = r.take("tip_radius")) {
    if (auto v = read_positive(*n, d)) arm.tip_radius = *v;
  }
  if (auto n = r.take("task_axes")) {
    if (auto axes = read_string_list(*n, d)) {
      bool ok = !axes->empty() && axes->size() <= 3;
      for (std::size_t i = 0; i < axes->size() && ok; ++i) {
        const std::string& a = (*axes)[i];
        if (a != "x" && a != "y" && a != "z") ok = false;
        for (std::size_t k = 0; k < i; ++k)
          if ((*axes)[k] == a) ok = false;
      }
      if (ok) arm.task_axes = *axes;
      else
        d.error(n->mark(), n->path(),
                fmt::format("expected world axes, each of x, y, z at most once (e.g. [x, z] or [x, y, z]), found [{}]",
                            join_names(*axes)));
    }
  }
  if (auto n = r.take("gravity_compensation")) {
    if (auto v = read_bool(*n, d)) arm.gravity_compensation = *v;
  }
  if (auto n = r.take("torque_limits")) {
    if (auto v = read_bool(*n, d)) arm.torque_limits = *v;
  }
  if (auto n = r.take("joint_limits")) {
    if (auto v = read_bool(*n, d)) arm.joint_limits = *v;
  }
  read_position_servo(r, robot, d);
  const int dof = arm.chain ? arm.chain->dof() : -1;
  if (auto n = r.take("joint_friction")) {
    if (n->is_map()) {
      // per-joint Gaz et al. parameters: {phi1: [...], phi2: [...], phi3: [...]}
      MappingReader f(*n, d);
      if (f.ok()) f.declare_keys(scenario_keys::joint_friction().names());
      JointFriction friction;
      bool ok = f.ok();
      for (auto [key, target] : {std::pair<const char*, JointVector*>{"phi1", &friction.phi1},
                                 {"phi2", &friction.phi2},
                                 {"phi3", &friction.phi3}}) {
        auto list = f.require(key, "one number per joint");
        if (!list) {
          ok = false;
          continue;
        }
        if (dof < 0) continue;
        if (auto v = read_joint_list(*list, dof, d)) *target = *v;
        else ok = false;
      }
      f.finish();
      if (ok && dof > 0) arm.friction = friction;
    } else if (auto v = read_bool(*n, d)) {
      if (*v && dof >= 0 && dof != 7) {
        d.error(
            n->mark(), n->path(),
            fmt::format(
                "joint_friction: true is the Panda's model (Gaz et al.) for 7 joints, the arm has {}; give {{phi1, phi2, phi3}} lists instead",
                dof));
      } else if (*v) {
        arm.friction = JointFriction::panda();
      }
    }
  }
  if (auto n = r.take("initial_tool_position")) {
    d.error(n->mark(), n->path(), "a urdf robot has no inverse kinematics: give initial_joint_positions");
  }
  if (auto n = r.require("initial_joint_positions", "one angle (rad) or position (m) per joint")) {
    if (dof > 0) {
      if (auto v = read_joint_list(*n, dof, d)) {
        robot.initial_joint_positions = *v;
        for (int j = 0; j < dof; ++j) {
          const UrdfJoint& uj = arm.chain->joints()[static_cast<std::size_t>(j)];
          if (uj.continuous || !(uj.upper > uj.lower)) continue;
          if ((*v)[j] < uj.lower || (*v)[j] > uj.upper) {
            d.error(n->at(static_cast<std::size_t>(j)).mark(), fmt::format("{}[{}]", n->path(), j),
                    fmt::format("{:g} is outside the limits [{:g}, {:g}] of joint '{}'", (*v)[j], uj.lower, uj.upper,
                                uj.name));
          }
        }
      }
    }
  }
  (void)node;
}

}  // namespace

void read_robot(const ConfigNode& node, const std::string& base_dir, RobotSpec& robot, Diagnostics& d) {
  MappingReader r(node, d);
  if (!r.ok()) return;
  const std::vector<std::string> types{"planar_2link", "urdf"};
  if (auto t = r.require("type", join_names(types))) {
    if (auto name = read_string(*t, d)) {
      robot.type = *name;
      if (std::find(types.begin(), types.end(), *name) == types.end()) {
        d.error(t->mark(), t->path(),
                fmt::format("unknown robot type '{}'; valid types: {}", *name, join_names(types)));
        for (const auto& [k, v] : node.entries()) r.allow(k.text());  // nothing more to check
      }
    }
  }
  if (robot.type == "planar_2link") {
    r.declare_keys(scenario_keys::robot_planar().names());
    read_planar(r, node, robot, d);
  }
  if (robot.type == "urdf") {
    r.declare_keys(scenario_keys::robot_urdf().names());
    read_urdf(r, node, base_dir, robot, d);
  }
  r.finish();
}

std::vector<std::string> robot_task_axes(const RobotSpec& robot) {
  if (robot.type == "planar_2link") return {"x", "z"};
  if (robot.type == "urdf" && robot.urdf.chain) return robot.urdf.task_axes;
  return {};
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

PositionServo::MassMatrix mass_matrix_function(const RobotSpec& robot) {
  if (robot.type == "urdf") {
    const std::shared_ptr<const UrdfChain> chain = robot.urdf.chain;
    // the servo's own scratch space: a step allocates nothing
    auto ws = std::make_shared<UrdfChainWorkspace>(chain->workspace());
    return [chain, ws](const JointVector& q) -> JointMatrix { return chain->mass_matrix(q, *ws); };
  }
  const PlanarArmParams arm = robot.arm;
  return [arm](const JointVector& q) -> JointMatrix { return PlanarArm::mass_matrix(arm, q[1]); };
}

Simulation::RobotFactory robot_factory(const RobotSpec& robot) {
  if (robot.type == "urdf") {
    const UrdfArmParams params = robot.urdf;
    return [params](World& world) -> std::unique_ptr<RobotModel> { return std::make_unique<UrdfArm>(world, params); };
  }
  const PlanarArmParams arm = robot.arm;
  return [arm](World& world) -> std::unique_ptr<RobotModel> { return std::make_unique<PlanarArm>(world, arm); };
}

JointVector initial_joint_positions(const RobotModel& model, const RobotSpec& robot) {
  if (robot.initial_joint_positions) return *robot.initial_joint_positions;
  if (!robot.initial_tool_position) throw std::invalid_argument("no initial_joint_positions given");
  return model.inverse_kinematics(*robot.initial_tool_position);
}

}  // namespace mvdc::sim
