// `type: planar_2link`: the paper's two-link arm in the x-z plane (sim/planar_arm.h); task axes [x, z].
#include <stdexcept>

#include <fmt/format.h>

#include "scenario/config_path.h"
#include "scenario/robots/planar_2link.h"
#include "scenario/robots/robot_read.h"
#include "scenario/robots/robot_type.h"
#include "scenario/scenario.h"
#include "scenario/scenario_keys.h"
#include "scenario/source_points.h"

namespace mvdc::sim {

namespace {

using robot_read::read_list;
using robot_read::read_position_servo;

constexpr double kMaxPlausibleLinkLength = 5.0;  ///< m: beyond this, taken for mm written as m

void read(MappingReader& r, const ConfigNode& node, const std::string&, RobotSpec& robot, Diagnostics& d) {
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
  if (auto n = r.take("tool")) {
    d.error(n->mark(), n->path(),
            "the planar arm reports no tool orientation, so its tool is a point; a disc needs a `type: urdf` arm");
  }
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

int joints(const RobotSpec&) { return 2; }

std::vector<std::string> task_axes(const RobotSpec&) { return {"x", "z"}; }

std::optional<Eigen::Vector3d> initial_tool_point(const RobotSpec& robot) {
  Eigen::Vector2d xz;
  if (robot.initial_tool_position)
    xz = Eigen::Vector2d((*robot.initial_tool_position)[0], (*robot.initial_tool_position)[1]);
  else if (robot.initial_joint_positions) {
    const JointVector& q = *robot.initial_joint_positions;
    xz = PlanarArm::forward_kinematics(robot.arm, Eigen::Vector2d(q[0], q[1]));
  } else {
    return std::nullopt;
  }
  return Eigen::Vector3d(xz[0], robot.arm.base_position.y(), xz[1]);
}

// Every point of the arm's targets and trajectories within its reach, by its inverse kinematics.
void check_reach(const ScenarioCase& c, const ConfigNode& graph_root, Diagnostics& d) {
  for (const SourcePoint& point : source_points(c, graph_root)) {
    try {
      PlanarArm::inverse_kinematics(c.robot.arm, Eigen::Vector2d(point.world[0], point.world[1]), Elbow::kDown);
    } catch (const std::invalid_argument& e) {
      report_unreachable(point, e.what(), d);
    }
  }
}

// The initial pose, with the arm's own inverse kinematics; a trajectory's start and waypoints
// likewise: an arm driven toward a point it cannot reach runs to full stretch, with an ever larger command.
void check(const ScenarioCase& c, const ConfigNode& root, const ConfigNode& graph_root, Diagnostics& d) {
  // a link beyond any arm's: mm written as m
  for (const double length : {c.robot.arm.l1, c.robot.arm.l2}) {
    if (!(length > kMaxPlausibleLinkLength)) continue;
    const Where w = where(root, {"robot", "link_lengths"}, "robot.link_lengths");
    d.warning(w.mark, w.path,
              fmt::format("a link {:g} m long: longer than any arm's (in mm? lengths are in m)", length));
    break;
  }
  if (c.robot.initial_tool_position) {
    const AxisVector& x = *c.robot.initial_tool_position;
    try {
      PlanarArm::inverse_kinematics(c.robot.arm, Eigen::Vector2d(x[0], x[1]), Elbow::kDown);
    } catch (const std::invalid_argument& e) {
      const Where w = where(root, {"robot", "initial_tool_position"}, "robot.initial_tool_position");
      d.error(w.mark, w.path, e.what());
    }
  }
  if (c.graph->axis_names() == std::vector<std::string>{"x", "z"}) check_reach(c, graph_root, d);
}

PositionServo::MassMatrix mass_matrix(const RobotSpec& robot) {
  const PlanarArmParams arm = robot.arm;
  return [arm](const JointVector& q) -> JointMatrix { return PlanarArm::mass_matrix(arm, q[1]); };
}

Simulation::RobotFactory factory(const RobotSpec& robot) {
  const PlanarArmParams arm = robot.arm;
  return [arm](World& world) -> std::unique_ptr<RobotModel> { return std::make_unique<PlanarArm>(world, arm); };
}

}  // namespace

const RobotType& Planar2LinkRobot::type() {
  static const RobotType type{keys().name, scenario_keys::robot(keys().name),
                              read,        joints,
                              task_axes,   initial_tool_point,
                              check,       mass_matrix,
                              factory,     false,
                              true};
  return type;
}

}  // namespace mvdc::sim
