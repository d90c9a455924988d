#include "scenario/scenario_checks.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <utility>

#include <fmt/format.h>

#include <Eigen/Geometry>

#include "framework/linear_model.h"
#include "scenario/config_path.h"
#include "scenario/robots/robot_type.h"
#include "scenario/shapes/shape_type.h"
#include "sim/point_inside.h"

namespace mvdc::sim {

namespace {

// Dry friction coefficients beyond this are taken for a slip of units (rubber on concrete is ~1).
constexpr double kMaxPlausibleFriction = 2.0;
// m: a tool radius beyond this is taken for mm written as m (a large polishing pad is 0.1 m).
constexpr double kMaxPlausibleToolRadius = 0.25;
// rad: a rotated task frame's pressing axis within this of a face normal lines up with that face.
constexpr double kFaceAlignment = 1.0 * M_PI / 180.0;

// World axis index of a task axis name (x, y, z), or -1 for any other axis.
int world_axis(const std::string& name) {
  if (name == "x") return 0;
  if (name == "y") return 1;
  if (name == "z") return 2;
  return -1;
}

int robot_joints(const RobotSpec& robot) {
  const RobotType* type = find_robot_type(robot.type);
  return type ? type->joints(robot) : -1;
}

// The tool point at t = 0 in the world frame, m (nullopt when it cannot be computed).
std::optional<Eigen::Vector3d> initial_tool_point(const RobotSpec& robot) {
  const RobotType* type = find_robot_type(robot.type);
  return type ? type->initial_tool_point(robot) : std::nullopt;
}

// How deep the point p lies inside the object, m (0 on the surface, -inf outside).
double depth_inside(const ObjectSpec& o, const Eigen::Vector3d& p) {
  const std::optional<PointInside> in = object_inside(o, p);
  return in ? in->depth : -std::numeric_limits<double>::infinity();
}

// Whether the ray p + t d (t >= 0, any length) meets the object.
bool ray_meets(const ObjectSpec& o, const Eigen::Vector3d& p, const Eigen::Vector3d& d) {
  if (depth_inside(o, p) >= 0.0) return true;
  const ShapeType& type = shape_type(o);
  if (!type.placed) return type.ray_meets(o, p, d);
  const Eigen::Matrix3d frame = type.frame(o);
  return type.ray_meets(o, frame.transpose() * (p - type.origin(o)), frame.transpose() * d);
}

// Whether the object can push the tool along world axis `axis` with sign `sign` (+1 / -1): the
// contact force on the tool is along the outward normal of the surface it touches (each shape's
// can_push says which).
bool can_push(const ObjectSpec& o, const Eigen::Vector3d& tool, int axis, double sign) {
  const ShapeType& type = shape_type(o);
  PushQuery query{tool, sign * Eigen::Vector3d::Unit(axis), sign * Eigen::Vector3d::Unit(axis), object_inside(o, tool)};
  if (type.placed) {
    const Eigen::Matrix3d frame = type.frame(o);
    query.q = frame.transpose() * (tool - type.origin(o));
    query.e = frame.transpose() * query.push;
  }
  return type.can_push(o, query);
}

std::string vec3(const Eigen::Vector3d& v) { return fmt::format("({:g}, {:g}, {:g})", v.x(), v.y(), v.z()); }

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
  // the robot type's own checks (the initial pose, the reach of trajectories)
  const RobotType* type = find_robot_type(c.robot.type);
  if (type) type->check(c, root, graph_root, d);
  // a graph that turns or holds the tool orientation on a robot that reports none
  if (type && !type->orientation) {
    for (const GraphNode& node : c.graph->nodes()) {
      const bool turns = node.impl->turns_tool();
      if (!turns && !node.impl->follows_orientation()) continue;
      const std::optional<ConfigNode> yaml =
          find_path(graph_root, {"nodes", node.name.c_str(), turns ? "waypoints" : "orientation_stiffness"});
      d.error(yaml ? yaml->mark() : node.mark, yaml ? yaml->path() : "nodes." + node.name,
              fmt::format("{} the tool orientation, but a {} robot reports none (a URDF arm does)",
                          turns ? "the waypoints turn" : "the node holds", c.robot.type));
    }
  }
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
    const std::optional<double> alignment = shape_type(o).face_alignment(o, pressing);
    if (!alignment) return;
    best = std::max(best, *alignment);
  }
  if (best >= cos_tolerance) return;
  const std::optional<ConfigNode> yaml = find_path(graph_root, {"task_frame"});
  d.warning(yaml ? yaml->mark() : frame.mark, yaml ? yaml->path() : std::string("task_frame"),
            fmt::format("task {} {} lines up with no face of the objects (the nearest is {:.3g} deg off): the "
                        "force is regulated askew to every surface (an angle in radians? rotation_angle is in deg)",
                        axis_name, vec3(pressing), std::acos(std::min(1.0, best)) * 180.0 / M_PI));
}

// The tool starts inside an object that is present at t = 0 (a ball tool: its ball, the objects
// grown by its radius as the contact meets them).
void check_tool_inside(const ScenarioCase& c, const ConfigNode& root, const Eigen::Vector3d& tool, Diagnostics& d) {
  const Where robot_pose = c.robot.initial_tool_position
                               ? where(root, {"robot", "initial_tool_position"}, "robot.initial_tool_position")
                               : where(root, {"robot", "initial_joint_positions"}, "robot.initial_joint_positions");
  const bool ball = c.robot.tool.kind == ToolKind::kSphere;
  for (const ObjectSpec& o : objects_for_tool(c.objects, c.robot.tool)) {
    const double depth = depth_inside(o, tool);
    if (!o.present || depth <= 0.0) continue;
    d.warning(robot_pose.mark, robot_pose.path,
              fmt::format("the tool{} starts {:g} m inside object '{}' (tool point {} m): a contact force of {:g} N "
                          "at t = 0",
                          ball ? fmt::format(" (a ball of radius {:g} m)", c.robot.tool.radius) : "", depth, o.name,
                          vec3(tool), o.contact.stiffness * depth));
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
// any dry contact (a percentage), a tool wider than any pad (mm written as m; the robot types check
// their own lengths).
void check_unit_slips(const ScenarioCase& c, const ConfigNode& root, Diagnostics& d) {
  if (c.robot.tool.radius > kMaxPlausibleToolRadius) {
    const Where w = where(root, {"robot", "tool", "radius"}, "robot.tool.radius");
    d.warning(w.mark, w.path,
              fmt::format("a tool {:g} m across (the radius is {:g} m): wider than any pad or ball tip (in mm? lengths "
                          "are in m)",
                          2.0 * c.robot.tool.radius, c.robot.tool.radius));
  }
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

// A command node that is a task impedance (its linear model says so: the built-in impedance or a
// plugin's) with zero stiffness on an axis does not pull the tool toward its reference there.
void check_zero_stiffness(const ScenarioCase& c, const GraphNode& node, Diagnostics& d) {
  if (node.role != NodeRole::kCommand || !node.params.has("stiffness")) return;
  const std::optional<NodeLinearModel> model = node.impl->linear_model();
  if (!model || model->kind != NodeLinearModel::Kind::kTaskImpedance) return;
  const AxisMatrix& k = model->stiffness;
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
