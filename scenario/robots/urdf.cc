// `type: urdf`: a serial chain from a URDF file (sim/urdf_arm.h, docs/robots.md).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include <fmt/format.h>

#include "scenario/config_path.h"
#include "scenario/robots/robot_read.h"
#include "scenario/robots/robot_type.h"
#include "scenario/robots/urdf.h"
#include "scenario/scenario.h"
#include "scenario/scenario_keys.h"
#include "scenario/source_points.h"

namespace mvdc::sim {

namespace {

using robot_read::read_joint_list;
using robot_read::read_position_servo;
using robot_read::read_tool;
using robot_read::read_vec3;

constexpr double kMaxPlausibleToolOffset = 1.0;  ///< m: beyond this, taken for mm written as m

// `joint_friction:` true (the Panda's) or per-joint {phi1, phi2, phi3} for a chain of dof joints (-1: unknown).
void read_joint_friction(MappingReader& r, int dof, UrdfArmParams& arm, Diagnostics& d) {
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
}

// `type: urdf` (docs/robots.md).
void read(MappingReader& r, const ConfigNode& node, const std::string& base_dir, RobotSpec& robot, Diagnostics& d) {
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
  read_tool(r, robot, d);
  const int dof = arm.chain ? arm.chain->dof() : -1;
  read_joint_friction(r, dof, arm, d);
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

int joints(const RobotSpec& robot) { return robot.urdf.chain ? robot.urdf.chain->dof() : -1; }

std::vector<std::string> task_axes(const RobotSpec& robot) {
  if (robot.urdf.chain) return robot.urdf.task_axes;
  return {};
}

std::optional<Eigen::Vector3d> initial_tool_point(const RobotSpec& robot) {
  if (robot.urdf.chain && robot.initial_joint_positions) {
    return Eigen::Vector3d(robot.urdf.chain->tool_link_pose(*robot.initial_joint_positions) * robot.urdf.tool_offset +
                           robot.urdf.base_position);
  }
  return std::nullopt;
}

// The farthest the tool point can be from the first joint's origin, m: the lengths between
// consecutive joint origins and from the last one to the tool point (a revolute joint keeps them),
// plus each prismatic joint's longest travel; nullopt with a prismatic joint without limits.
std::optional<double> reach_bound(const UrdfArmParams& arm) {
  const auto& joints = arm.chain->joints();
  double reach = (arm.chain->tool_link_in_last() * arm.tool_offset).norm();
  for (std::size_t k = 0; k < joints.size(); ++k) {
    if (k > 0) reach += joints[k].origin.translation().norm();
    if (!joints[k].prismatic) continue;
    if (joints[k].continuous || !(joints[k].upper >= joints[k].lower)) return std::nullopt;
    reach += std::max(std::abs(joints[k].lower), std::abs(joints[k].upper));
  }
  return reach;
}

// Every point of the arm's targets and trajectories within that bound of its first joint (on the
// graph's axes: a point beyond it there is beyond it in space). A bound, not the inverse
// kinematics: a point inside it may still be out of reach.
void check(const ScenarioCase& c, const ConfigNode& root, const ConfigNode& graph_root, Diagnostics& d) {
  const UrdfArmParams& arm = c.robot.urdf;
  if (arm.tool_offset.norm() > kMaxPlausibleToolOffset) {
    const Where w = where(root, {"robot", "tool_offset"}, "robot.tool_offset");
    d.warning(
        w.mark, w.path,
        fmt::format("the tool point {:g} m from its link: farther than any tool reaches (in mm? lengths are in m)",
                    arm.tool_offset.norm()));
  }
  if (!arm.chain || arm.chain->dof() == 0) return;
  const std::optional<double> reach = reach_bound(arm);
  if (!reach) return;
  const Eigen::Vector3d first = arm.base_position + arm.chain->joints().front().origin.translation();
  const std::vector<std::string>& axes = arm.task_axes;
  for (const SourcePoint& point : source_points(c, graph_root)) {
    if (point.world.size() != static_cast<Eigen::Index>(axes.size())) continue;
    double distance = 0.0;
    std::vector<std::string> names, values, origin;
    for (std::size_t a = 0; a < axes.size(); ++a) {
      const int w = axes[a] == "x" ? 0 : (axes[a] == "y" ? 1 : 2);
      const double v = point.world[static_cast<Eigen::Index>(a)];
      distance = std::hypot(distance, v - first[w]);
      names.push_back(axes[a]);
      values.push_back(fmt::format("{:g}", v));
      origin.push_back(fmt::format("{:g}", first[w]));
    }
    if (distance <= *reach) continue;
    const bool one = axes.size() == 1;
    report_unreachable(
        point,
        fmt::format("{}{}{} = {}{}{} m is out of reach: it is {:g} m from the first joint at {}{}{}, "
                    "the arm reaches at most {:g} m",
                    one ? "" : "(", join_names(names), one ? "" : ")", one ? "" : "(", fmt::join(values, ", "),
                    one ? "" : ")", distance, one ? "" : "(", fmt::join(origin, ", "), one ? "" : ")", *reach),
        d);
  }
}

PositionServo::MassMatrix mass_matrix(const RobotSpec& robot) {
  const std::shared_ptr<const UrdfChain> chain = robot.urdf.chain;
  // the servo's own scratch space: a step allocates nothing
  auto ws = std::make_shared<UrdfChainWorkspace>(chain->workspace());
  return [chain, ws](const JointVector& q) -> JointMatrix { return chain->mass_matrix(q, *ws); };
}

Simulation::RobotFactory factory(const RobotSpec& robot) {
  const UrdfArmParams params = robot.urdf;
  return [params](World& world) -> std::unique_ptr<RobotModel> { return std::make_unique<UrdfArm>(world, params); };
}

}  // namespace

const RobotType& UrdfRobot::type() {
  static const RobotType type{keys().name, scenario_keys::robot(keys().name),
                              read,        joints,
                              task_axes,   initial_tool_point,
                              check,       mass_matrix,
                              factory,     true,
                              false};
  return type;
}

}  // namespace mvdc::sim
