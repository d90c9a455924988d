#include "sim/runner/scenario_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include <Eigen/Geometry>

#include "layers/trajectory.h"
#include "sim/point_inside.h"

namespace mvdc::sim {

namespace {

// A normal component below this pushes nothing (rounding of a rotation about a world axis is ~1e-16).
constexpr double kFacing = 1e-9;
// Dry friction coefficients beyond this are taken for a slip of units (rubber on concrete is ~1).
constexpr double kMaxPlausibleFriction = 2.0;
// rad: a rotated task frame's pressing axis within this of a face normal lines up with that face.
constexpr double kFaceAlignment = 1.0 * M_PI / 180.0;

// The node at `keys` under `root`, if every key exists. (Never assign one ConfigNode to another
// here: a YAML::Node assignment writes into the tree it refers to.)
std::optional<ConfigNode> find_path(const ConfigNode& root, const char* const* key, const char* const* end) {
  if (key == end) return root;
  if (!root.is_map()) return std::nullopt;
  const std::optional<ConfigNode> child = root.find(*key);
  if (!child) return std::nullopt;
  return find_path(*child, key + 1, end);
}
std::optional<ConfigNode> find_path(const ConfigNode& root, std::initializer_list<const char*> keys) {
  return find_path(root, keys.begin(), keys.end());
}

// A located report: the node at `keys` if it exists, else `fallback`.
struct Where {
  SourceMark mark;
  std::string path;
};
Where where(const ConfigNode& root, std::initializer_list<const char*> keys, const std::string& fallback_path) {
  if (auto n = find_path(root, keys)) return {n->mark(), n->path()};
  return {root.mark(), fallback_path};
}

// World axis index of a task axis name (x, y, z), or -1 for any other axis.
int world_axis(const std::string& name) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "z") return 2;
  return -1;
}

int robot_joints(const RobotSpec& robot) {
  if (robot.type == "planar_2link") return 2;
  if (robot.type == "urdf" && robot.urdf.chain) return robot.urdf.chain->dof();
  return -1;
}

// The tool point at t = 0 in the world frame, m (nullopt when it cannot be computed).
std::optional<Eigen::Vector3d> initial_tool_point(const RobotSpec& robot) {
  if (robot.type == "planar_2link") {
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
  if (robot.type == "urdf" && robot.urdf.chain && robot.initial_joint_positions) {
    return Eigen::Vector3d(robot.urdf.chain->tool_link_pose(*robot.initial_joint_positions) * robot.urdf.tool_offset +
                           robot.urdf.base_position);
  }
  return std::nullopt;
}

// The object's own frame: p_world = center + frame * p_local (a cylinder's axis is its local z,
// as in Environment::add_cylinder).
Eigen::Matrix3d object_frame(const ObjectSpec& o) {
  if (o.kind == ObjectSpec::Kind::kBox) return o.rotation;
  if (o.kind == ObjectSpec::Kind::kCylinder)
    return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), o.axis).toRotationMatrix();
  return Eigen::Matrix3d::Identity();
}

// Depth (m) and outward normal (world) of the point p under the object's nearest surface; nullopt outside.
std::optional<PointInside> inside(const ObjectSpec& o, const Eigen::Vector3d& p) {
  if (o.kind == ObjectSpec::Kind::kPlane) return inside_half_space(p, o.normal, o.offset);
  const Eigen::Matrix3d frame = object_frame(o);
  const Eigen::Vector3d local = frame.transpose() * (p - o.center);
  std::optional<PointInside> in;
  switch (o.kind) {
    case ObjectSpec::Kind::kBox: in = inside_box(local, o.half_extents); break;
    case ObjectSpec::Kind::kSphere: in = inside_sphere(local, o.radius); break;
    case ObjectSpec::Kind::kCylinder: in = inside_cylinder(local, o.radius, 0.5 * o.length); break;
    case ObjectSpec::Kind::kPlane: break;
  }
  if (in) in->normal = frame * in->normal;
  return in;
}

// How deep the point p lies inside the object, m (0 on the surface, -inf outside).
double depth_inside(const ObjectSpec& o, const Eigen::Vector3d& p) {
  const std::optional<PointInside> in = inside(o, p);
  return in ? in->depth : -std::numeric_limits<double>::infinity();
}

// The parameter interval [t0, t1] where lo <= p + t d <= hi along one coordinate (t0 > t1: none).
std::pair<double, double> slab(double p, double d, double lo, double hi) {
  const double inf = std::numeric_limits<double>::infinity();
  if (d == 0.0) return p < lo || p > hi ? std::pair(inf, -inf) : std::pair(-inf, inf);
  double t0 = (lo - p) / d, t1 = (hi - p) / d;
  if (t0 > t1) std::swap(t0, t1);
  return {t0, t1};
}

// The parameter interval where |q + t e|^2 <= r^2, for 2-vectors q and e (t0 > t1: none).
std::pair<double, double> disc(const Eigen::Vector2d& q, const Eigen::Vector2d& e, double r) {
  const double inf = std::numeric_limits<double>::infinity();
  const double a = e.squaredNorm(), b = q.dot(e), c = q.squaredNorm() - r * r;
  if (a == 0.0) return c <= 0.0 ? std::pair(-inf, inf) : std::pair(inf, -inf);
  const double disc2 = b * b - a * c;
  if (disc2 < 0.0) return {inf, -inf};
  const double root = std::sqrt(disc2);
  return {(-b - root) / a, (-b + root) / a};
}

// Whether the ray p + t d (t >= 0, any length) meets the object.
bool ray_meets(const ObjectSpec& o, const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  if (depth_inside(o, p) >= 0.0) return true;
  if (o.kind == ObjectSpec::Kind::kPlane) return o.normal.dot(d) < 0.0;
  const Eigen::Matrix3d frame = object_frame(o);
  const Eigen::Vector3d q = frame.transpose() * (p - o.center), e = frame.transpose() * d;
  double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
  auto clip = [&](std::pair<double, double> range) {
    t_near = std::max(t_near, range.first);
    t_far = std::min(t_far, range.second);
  };
  switch (o.kind) {
    case ObjectSpec::Kind::kBox:
      for (int a = 0; a < 3; ++a) clip(slab(q[a], e[a], -o.half_extents[a], o.half_extents[a]));
      break;
    case ObjectSpec::Kind::kSphere: {
      const double a = e.squaredNorm(), b = q.dot(e), c = q.squaredNorm() - o.radius * o.radius;
      const double disc2 = b * b - a * c;
      if (disc2 < 0.0) return false;
      clip({(-b - std::sqrt(disc2)) / a, (-b + std::sqrt(disc2)) / a});
      break;
    }
    case ObjectSpec::Kind::kCylinder:
      clip(slab(q.z(), e.z(), -0.5 * o.length, 0.5 * o.length));
      clip(disc(q.head<2>(), e.head<2>(), o.radius));
      break;
    case ObjectSpec::Kind::kPlane: break;
  }
  return t_near <= t_far;
}

// Whether some direction n in the arc of unit 2-vectors u with q.u > r (the outward normals of a
// circle of radius r about the origin that face the point q, |q| > r) has n.e > 0.
bool arc_faces(const Eigen::Vector2d& q, double r, const Eigen::Vector2d& e) {
  if (!(e.norm() > kFacing)) return false;
  const double sin_half = std::sqrt(std::max(0.0, 1.0 - (r * r) / q.squaredNorm()));  // sine of the arc's half angle
  return q.normalized().dot(e.normalized()) > -sin_half + kFacing;
}

// Whether the object can push the tool along world axis `axis` with sign `sign` (+1 / -1): the
// contact force on the tool is along the outward normal of the surface it touches, so a plane
// pushes along its normal, a box along the normal of a face the tool starts in front of, a sphere
// or a cylinder along a normal of the part of its surface the tool starts in front of.
bool can_push(const ObjectSpec& o, const Eigen::Vector3d& tool, int axis, double sign) {
  const Eigen::Vector3d push = sign * Eigen::Vector3d::Unit(axis);  // world
  if (o.kind == ObjectSpec::Kind::kPlane) return o.normal.dot(push) > kFacing;
  const Eigen::Matrix3d frame = object_frame(o);
  const Eigen::Vector3d q = frame.transpose() * (tool - o.center), e = frame.transpose() * push;  // own frame
  if (const std::optional<PointInside> in = inside(o, tool); in && in->depth > 0.0) {
    // pushed out (warned on its own)
    return o.kind == ObjectSpec::Kind::kCylinder ? in->normal.dot(push) > kFacing : q.dot(e) > 0.0;
  }
  switch (o.kind) {
    case ObjectSpec::Kind::kBox:
      for (int a = 0; a < 3; ++a) {
        if (q[a] >= o.half_extents[a] && e[a] > kFacing) return true;
        if (q[a] <= -o.half_extents[a] && e[a] < -kFacing) return true;
      }
      return false;
    case ObjectSpec::Kind::kSphere: {
      const double m = q.norm();
      const double sin_half = std::sqrt(std::max(0.0, 1.0 - (o.radius * o.radius) / (m * m)));
      return m > 0.0 && q.dot(e) / m > -sin_half + kFacing;
    }
    case ObjectSpec::Kind::kCylinder: {
      const double h = 0.5 * o.length;
      if (q.z() >= h && e.z() > kFacing) return true;
      if (q.z() <= -h && e.z() < -kFacing) return true;
      return q.head<2>().norm() >= o.radius && arc_faces(q.head<2>(), o.radius, e.head<2>());
    }
    case ObjectSpec::Kind::kPlane: break;
  }
  return false;
}

std::string vec3(const Eigen::Vector3d& v) { return fmt::format("({:g}, {:g}, {:g})", v.x(), v.y(), v.z()); }

// Every point of the planar arm's trajectories (node axes, the graph's task frame) within the
// arm's reach, by its inverse kinematics; each error at the point's position in the file.
void check_trajectory_reach(const ScenarioCase& c, const ConfigNode& graph_root, Diagnostics& d) {
  const Graph& graph = *c.graph;
  for (const GraphNode& node : graph.nodes()) {
    const auto* trajectory = dynamic_cast<const Trajectory*>(node.impl.get());
    if (!trajectory || node.axes() != graph.axes()) continue;
    const std::optional<ConfigNode> yaml = find_path(graph_root, {"nodes", node.name.c_str()});
    if (!yaml) continue;
    auto check = [&](const AxisVector& on_node_axes, const SourceMark& mark, const std::string& path) {
      AxisVector task(graph.axes());
      for (int a = 0; a < node.axes(); ++a) task[node.axis_index[static_cast<std::size_t>(a)]] = on_node_axes[a];
      const AxisVector world = graph.task_frame().to_world(task);
      try {
        PlanarArm::inverse_kinematics(c.robot.arm, Eigen::Vector2d(world[0], world[1]), Elbow::kDown);
      } catch (const std::invalid_argument& e) {
        d.error(mark, path, e.what());
      }
    };
    if (node.params.has("start"))
      check(node.params.vector("start"), node.params.mark("start"), node.params.path("start"));
    const std::optional<ConfigNode> list = yaml->find("waypoints");
    if (!list || !list->is_sequence()) continue;
    const auto& waypoints = trajectory->waypoints();
    for (std::size_t k = 0; k < waypoints.size() && k < list->size(); ++k) {
      const std::optional<ConfigNode> position = list->at(k).find("position");
      if (position) check(waypoints[k].position, position->mark(), position->path());
    }
  }
}

void check_errors(const ScenarioCase& c, const ConfigNode& root, const ConfigNode& graph_root, Diagnostics& d) {
  // the run's length: every step is kept for the metrics
  const double steps = c.duration / c.control_period;
  if (steps > static_cast<double>(kMaxRunSteps)) {
    const Where w = where(root, {"duration"}, "duration");
    d.error(w.mark, w.path,
            fmt::format("{:g} s is {:.4g} control steps of {:g} s; a run has at most {} steps (the metrics keep every "
                        "step in memory): shorten the run or lengthen the control period",
                        c.duration, steps, c.control_period, kMaxRunSteps));
  }
  // the dead times of the simulated sensors and servo: each keeps a sample per period of its delay
  auto check_delay = [&](double dead_time, std::initializer_list<const char*> keys, const std::string& path) {
    const double periods = std::round(dead_time / c.control_period);
    if (!(periods > static_cast<double>(kMaxDelayPeriods))) return;
    const Where w = where(root, keys, path);
    d.error(w.mark, w.path,
            fmt::format("{:g} s is {:.4g} control periods of {:g} s; a dead time is at most {} periods (one sample is "
                        "kept per period of delay)",
                        dead_time, periods, c.control_period, kMaxDelayPeriods));
  };
  check_delay(c.force_sensor.dead_time, {"sensors", "force", "dead_time"}, "sensors.force.dead_time");
  if (c.wrist) check_delay(c.wrist->dead_time, {"sensors", "wrist", "dead_time"}, "sensors.wrist.dead_time");
  if (c.robot.position_servo)
    check_delay(c.robot.position_servo->dead_time, {"robot", "position_servo", "dead_time"},
                "robot.position_servo.dead_time");
  // the initial pose, with the robot's own inverse kinematics
  if (c.robot.type == "planar_2link" && c.robot.initial_tool_position) {
    const AxisVector& x = *c.robot.initial_tool_position;
    try {
      PlanarArm::inverse_kinematics(c.robot.arm, Eigen::Vector2d(x[0], x[1]), Elbow::kDown);
    } catch (const std::invalid_argument& e) {
      const Where w = where(root, {"robot", "initial_tool_position"}, "robot.initial_tool_position");
      d.error(w.mark, w.path, e.what());
    }
  }
  // a trajectory's start and waypoints, like the initial pose: an arm driven toward a point it
  // cannot reach runs to full stretch, with an ever larger command
  if (c.robot.type == "planar_2link" && c.graph->axis_names() == std::vector<std::string>{"x", "z"})
    check_trajectory_reach(c, graph_root, d);
  // joint counts: the controller's fixed-capacity vectors, and the graph's per-joint limits
  const int joints = robot_joints(c.robot);
  if (joints > kMaxJoints) {
    const Where w = where(root, {"robot", "urdf"}, "robot.urdf");
    d.error(w.mark, w.path,
            fmt::format("the chain has {} joints; the controller handles at most {}", joints, kMaxJoints));
  }
  const auto& max_torque = c.graph->safety().max_torque;
  if (joints > 0 && max_torque.size() > 1 && static_cast<int>(max_torque.size()) != joints) {
    const Where w = where(graph_root, {"safety", "max_torque"}, "safety.max_torque");
    d.error(w.mark, w.path,
            fmt::format("{} values for a robot with {} joints (give one per joint, or one for all)", max_torque.size(),
                        joints));
  }
}

// A rotated task frame whose pressing (metrics) axis lines up with no flat face of the scenario's
// objects: a plane's normal or a box's face normals, within kFaceAlignment. Round objects have a
// normal in every direction and are not judged.
void check_task_frame_faces(const ScenarioCase& c, const ConfigNode& graph_root, Diagnostics& d) {
  const Graph& graph = *c.graph;
  const TaskFrame& frame = graph.task_frame();
  const int metrics_axis = c.metrics.axis >= 0 ? c.metrics.axis : graph.axes() - 1;
  if (!frame.rotated || metrics_axis < 0 || c.objects.empty()) return;
  const std::string& axis_name = graph.axis_names()[static_cast<std::size_t>(metrics_axis)];
  const int axis = world_axis(axis_name);
  if (axis < 0) return;
  const Eigen::Vector3d pressing = frame.rotation.col(axis);  // world
  const double cos_tolerance = std::cos(kFaceAlignment);
  double best = 0.0;  // the largest |cos| of the angle between the axis and a face normal
  for (const ObjectSpec& o : c.objects) {
    switch (o.kind) {
      case ObjectSpec::Kind::kPlane: best = std::max(best, std::abs(o.normal.dot(pressing))); break;
      case ObjectSpec::Kind::kBox:
        for (int k = 0; k < 3; ++k) best = std::max(best, std::abs(o.rotation.col(k).dot(pressing)));
        break;
      case ObjectSpec::Kind::kSphere:
      case ObjectSpec::Kind::kCylinder: return;
    }
  }
  if (best >= cos_tolerance) return;
  const std::optional<ConfigNode> yaml = find_path(graph_root, {"task_frame"});
  d.warning(yaml ? yaml->mark() : frame.mark, yaml ? yaml->path() : std::string("task_frame"),
            fmt::format("task {} {} lines up with no face of the objects (the nearest is {:.3g} deg off): the "
                        "force is regulated askew to every surface (an angle in radians? rotation_angle is in deg)",
                        axis_name, vec3(pressing), std::acos(std::min(1.0, best)) * 180.0 / M_PI));
}

// The tool starts inside an object that is present at t = 0.
void check_tool_inside(const ScenarioCase& c, const ConfigNode& root, const Eigen::Vector3d& tool, Diagnostics& d) {
  const Where robot_pose = c.robot.initial_tool_position
                               ? where(root, {"robot", "initial_tool_position"}, "robot.initial_tool_position")
                               : where(root, {"robot", "initial_joint_positions"}, "robot.initial_joint_positions");
  for (const ObjectSpec& o : c.objects) {
    const double depth = depth_inside(o, tool);
    if (!o.present || depth <= 0.0) continue;
    d.warning(
        robot_pose.mark, robot_pose.path,
        fmt::format("the tool starts {:g} m inside object '{}' (tool point {} m): a contact force of {:g} N at t = 0",
                    depth, o.name, vec3(tool), o.contact.stiffness * depth));
  }
}

// Proximity sensors that look away from every object.
void check_proximity_rays(const ScenarioCase& c, const ConfigNode& root, const Eigen::Vector3d& tool, Diagnostics& d) {
  const auto list = find_path(root, {"sensors", "proximity"});
  for (std::size_t i = 0; i < c.proximity.size(); ++i) {
    const ProximitySpec& p = c.proximity[i];
    bool meets = false;
    for (const ObjectSpec& o : c.objects) meets = meets || ray_meets(o, tool, p.direction);
    if (meets) continue;
    const std::optional<ConfigNode> direction =
        list && list->is_sequence() && i < list->size() ? list->at(i).find("direction") : std::nullopt;
    const SourceMark mark = direction ? direction->mark() : root.mark();
    const std::string path = direction ? direction->path() : fmt::format("sensors.proximity[{}].direction", i);
    d.warning(mark, path,
              fmt::format("the ray {} from the tool's start {} m meets no object: proximity.{} never reads a distance",
                          vec3(p.direction), vec3(tool), i));
  }
}

// Events that never happen (the last control instant is (steps - 1) * period).
void check_late_events(const ScenarioCase& c, const ConfigNode& root, Diagnostics& d) {
  const auto events = find_path(root, {"events"});
  if (!events || !events->is_sequence()) return;
  const double last = (std::round(c.duration / c.control_period) - 1.0) * c.control_period;
  for (std::size_t i = 0; i < events->size(); ++i) {
    const auto time = events->at(i).find("time");
    Diagnostics ignored;
    const auto t = time ? read_number(*time, ignored) : std::nullopt;
    if (!t || *t <= last + 1e-9) continue;
    d.warning(
        time->mark(), time->path(),
        fmt::format("{:g} s is after the end of the run (duration {:g} s): the event never happens", *t, c.duration));
  }
}

// metrics.loss_after beside a scheduled loss: the removal ends the judged window, loss_after is not used.
void check_loss_after_unused(const ScenarioCase& c, const ConfigNode& root, Diagnostics& d) {
  if (!(c.metrics.loss_after >= 0.0)) return;
  for (const EventSpec& e : c.events) {
    if (e.action != EventSpec::Action::kRemove || !c.objects[static_cast<std::size_t>(e.object_index)].present)
      continue;
    const Where w = where(root, {"metrics", "loss_after"}, "metrics.loss_after");
    d.warning(w.mark, w.path,
              fmt::format("not used: the removal of '{}' at {:g} s is the case's contact loss (a scheduled removal "
                          "comes first); drop loss_after or the event",
                          e.object, e.time));
    break;
  }
}

// Plausible unit slips: a dead time beyond the run (ms written as s), a friction coefficient beyond
// any dry contact (a percentage).
void check_unit_slips(const ScenarioCase& c, const ConfigNode& root, Diagnostics& d) {
  const auto dead_time_beyond_run = [&](double dead_time, std::initializer_list<const char*> keys,
                                        const std::string& path) {
    if (!(dead_time >= c.duration)) return;
    const Where w = where(root, keys, path);
    d.warning(w.mark, w.path,
              fmt::format("{:g} s is not shorter than the run ({:g} s): the controller never reads a contact force "
                          "(a dead time in ms?)",
                          dead_time, c.duration));
  };
  dead_time_beyond_run(c.force_sensor.dead_time, {"sensors", "force", "dead_time"}, "sensors.force.dead_time");
  if (c.wrist) dead_time_beyond_run(c.wrist->dead_time, {"sensors", "wrist", "dead_time"}, "sensors.wrist.dead_time");
  for (const ObjectSpec& o : c.objects) {
    for (const char* key : {"friction", "static_friction"}) {
      const double mu = std::string_view(key) == "friction" ? o.contact.friction : o.contact.static_friction;
      if (!(mu > kMaxPlausibleFriction)) continue;
      const Where w = where(root, {"environment", "objects", o.name.c_str(), key},
                            fmt::format("environment.objects.{}.{}", o.name, key));
      d.warning(w.mark, w.path,
                fmt::format("a coefficient of {:g} is beyond any dry contact (rubber on concrete is about 1): the "
                            "tangential force can reach {:g} times the normal force (a percentage?)",
                            mu, mu));
      break;  // once per object
    }
  }
}

// An impedance with zero stiffness on an axis does not pull the tool toward its reference there.
void check_zero_stiffness(const ScenarioCase& c, const GraphNode& node, Diagnostics& d) {
  if (node.type != "impedance" || !node.params.has("stiffness")) return;
  const AxisMatrix& k = node.params.matrix("stiffness");
  std::vector<std::string> zero;
  for (int a = 0; a < k.rows(); ++a)
    if (k(a, a) == 0.0) zero.push_back(node.axis_names[static_cast<std::size_t>(a)]);
  if (zero.empty()) return;
  d.warning(
      node.params.mark("stiffness"), node.params.path("stiffness"),
      fmt::format("zero on axis {}: the impedance does not pull the tool toward '{}' there", join_names(zero),
                  node.reference >= 0 ? c.graph->nodes()[static_cast<std::size_t>(node.reference)].name : node.name));
}

// A proximity force on a channel no sensor fills never acts.
void check_proximity_channel(const ScenarioCase& c, const GraphForce& force, Diagnostics& d) {
  if (force.type != "proximity" || !force.params.has("channel")) return;
  const long channel = force.params.integer("channel");
  if (channel < static_cast<long>(c.proximity.size())) return;
  d.warning(force.params.mark("channel"), force.params.path("channel"),
            fmt::format("no proximity sensor fills channel {} ({} configured under sensors.proximity): the force "
                        "never acts",
                        channel, c.proximity.size()));
}

// A desired force on a world axis that no object can push back from the tool's start.
void check_force_reachable(const ScenarioCase& c, const GraphNode& node, const GraphForce& force,
                           const Eigen::Vector3d& tool, Diagnostics& d) {
  const auto regulation = force.impl->regulation();
  if (!regulation) return;
  const AxisVector& fd = regulation->desired_force;
  for (int a = 0; a < fd.size(); ++a) {
    const std::string& axis_name = node.axis_names[static_cast<std::size_t>(a)];
    const int axis = world_axis(axis_name);
    if (fd[a] == 0.0 || axis < 0) continue;
    const double sign = fd[a] > 0.0 ? 1.0 : -1.0;
    bool reachable = false;
    for (const ObjectSpec& o : c.objects) reachable = reachable || can_push(o, tool, axis, sign);
    if (reachable) continue;
    d.warning(force.params.mark(regulation->parameter), force.params.path(regulation->parameter),
              fmt::format("{:g} N on {} cannot be reached: no object can push the tool toward {}{} from its start {} m "
                          "(the force on the tool is along the outward normal of the surface it touches)",
                          fd[a], axis_name, sign > 0.0 ? "+" : "-", axis_name, vec3(tool)));
  }
}

void check_warnings(const ScenarioCase& c, const ConfigNode& root, const ConfigNode& graph_root, Diagnostics& d) {
  const std::optional<Eigen::Vector3d> tool = initial_tool_point(c.robot);
  if (tool) check_tool_inside(c, root, *tool, d);
  if (tool) check_proximity_rays(c, root, *tool, d);
  check_late_events(c, root, d);
  check_loss_after_unused(c, root, d);
  check_unit_slips(c, root, d);
  check_task_frame_faces(c, graph_root, d);
  // the graph against the scenario: proximity channels, impedance stiffness, desired forces
  for (const GraphNode& node : c.graph->nodes()) {
    check_zero_stiffness(c, node, d);
    for (const GraphForce& force : node.forces) {
      check_proximity_channel(c, force, d);
      if (tool) check_force_reachable(c, node, force, *tool, d);
    }
  }
}

}  // namespace

void check_scenario_case(const ScenarioCase& c, const ConfigNode& root, const ConfigNode& graph_root, Diagnostics& d) {
  if (!c.graph || !(c.duration > 0.0) || !(c.control_period > 0.0)) return;
  const std::size_t errors = d.size();
  check_errors(c, root, graph_root, d);
  if (d.size() == errors) check_warnings(c, root, graph_root, d);
}

}  // namespace mvdc::sim
