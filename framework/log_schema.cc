#include "framework/log_schema.h"

#include <array>
#include <stdexcept>

namespace mvdc::log_schema {

namespace {

constexpr std::array<std::string_view, 6> kWrenchParts = {"fx", "fy", "fz", "tx", "ty", "tz"};
constexpr std::array<std::string_view, 4> kQuaternion = {"w", "x", "y", "z"};
constexpr std::array<std::string_view, 3> kXyz = {"x", "y", "z"};
constexpr std::array<std::string_view, 3> kRotationAxes = {"rx", "ry", "rz"};
constexpr std::string_view kRotated = "a graph with a rotated `task_frame`";

}  // namespace

// clang-format off
const Family kT{"t", Index::kSingle, {}, "s", "", "the control instant"};
const Family kEe{"ee", Index::kAxis, {}, "m", "",
    "tool position at `t`, what the controller read"};
const Family kEeVelocity{"ee_velocity", Index::kAxis, {}, "m/s", "",
    "tool velocity at `t`, what the controller read"};
const Family kFExt{"f_ext", Index::kAxis, {}, "N", "",
    "**true** contact force of the environment on the tool, during the physics step that ended at `t`"};
const Family kFExtMoment{"f_ext", Index::kComponent, kRotationAxes, "N·m", "a disc or sphere tool (`robot.tool`)",
    "the **true** contact moment about the tool point during the same physics step, about the task frame's x, y, z "
    "axes (the world's without a rotated `task_frame`)"};
const Family kFSensed{"f_sensed", Index::kAxis, {}, "N", "",
    "the force sensor's output the controller read at `t` (delayed, filtered, noisy); for a graph with a "
    "`sensor:` section, the force the controller derived from the wrist sensor's reading (`Controller::force()`: "
    "conditioned, world frame, graph axes)"};
const Family kFFriction{"f_friction", Index::kAxis, {}, "N", "an object with `friction` > 0",
    "the **true** friction force — the part of `f_ext` tangential to the contact surfaces — during the same "
    "physics step, on the graph's axes in the task frame like `f_ext` (0 out of contact and on frictionless "
    "objects). An `expect:` window may read them in every case: a case whose objects are all frictionless "
    "(`friction: 0`, the baseline of a friction sweep) reads 0 there"};
const Family kEeWorld{"ee_world", Index::kAxis, {}, "m", kRotated,
    "the tool position in the world frame (the columns above are then in the task frame)"};
const Family kFExtWorld{"f_ext_world", Index::kAxis, {}, "N", kRotated,
    "the true contact force in the world frame"};
const Family kWrench{"wrench", Index::kComponent, kWrenchParts, "N, N·m", "`sensors.wrist`",
    "its raw reading the controller read at `t` (`SensorSignals::wrench`), sensor frame: bias, drift, noise and "
    "the tool's weight included"};
const Family kNodePosition{"<node>.<axis>", Index::kGraph, {}, "m", "",
    "each target's and virtual object's position after this step"};
const Family kForceValue{"<node>.<force>.<axis>", Index::kGraph, {}, "N", "",
    "each virtual force's value in this step"};
const Family kObservable{"<node>.<force>.<value>", Index::kGraph, {}, "", "",
    "each virtual force's observable state after this step, e.g. "
    "`force_control.force_error_integral.integral.z` (N) and `.active.z` (0/1)"};
const Family kFCmd{"f_cmd", Index::kAxis, {}, "N", "", "the commanded task force"};
const Family kTau{"tau", Index::kJoint, {}, "N·m", "",
    "the commanded joint torque (on top of gravity compensation), held over the next period (0 for a position "
    "graph: its arm's servo makes the torque)"};
const Family kQCmd{"q_cmd", Index::kJoint, {}, "rad",
    "a position graph (a `joint_position_command` on an arm with `robot.position_servo`, docs/robots.md)",
    "the joint position command of this step, `ControlOutput::joint_position`, before the servo's dead time"};
const Family kDqCmd{"dq_cmd", Index::kJoint, {}, "rad/s", "a position graph",
    "the joint velocity command of this step, `ControlOutput::joint_velocity`, before the servo's dead time"};
const Family kProximity{"proximity", Index::kChannel, {}, "m", "`sensors.proximity`",
    "each proximity channel's distance (`inf` beyond range)"};
const Family kContact{"contact", Index::kSingle, {}, "0/1", "", "1 while the tool touches an object"};
const Family kFaults{"faults", Index::kSingle, {}, "bits", "",
    "the step's `ControlOutput::faults` bits (docs/realtime-api.md): 1 bad period, 2 bad robot state, 4 bad force "
    "signal, 8 non-finite state, 16 non-finite command, 32 stale force, 64 bad proximity, 128 a plugin threw, 256 "
    "a phase outlasted its `timeout:` (docs/tasks.md, Phases), 512 a command the robot does not deliver (the tool "
    "and its reference at rest with a commanded force 1000 N beyond the sensed one for 100 steps, e.g. a target "
    "beyond the arm's reach; zero torque from then on), 1024 force feedback of the wrong sign (zero torque from "
    "then on), 2048 the contact force above `safety.max_contact_force` (its hold or retract from then on), 4096 a "
    "singular pose (the manipulability below `safety.min_manipulability`; zero task force and torque from then on, "
    "docs/reliability.md \"Singular poses\")"};
const Family kLimits{"limits", Index::kSingle, {}, "bits", "",
    "the step's `ControlOutput::limits` bits: which `safety:` limits acted — 1 torque saturated, 2 torque rate "
    "limited, 4 a virtual speed clamped, 8 a virtual object pulled back to `max_offset` (docs/reliability.md); a "
    "position command's own: 16 a joint position clamped at `joint_lower`/`joint_upper`, 32 the joint velocity "
    "scaled to `max_joint_speed`; 64 a run-time input value refused since the last step (`Controller::set_input`)"};
const Family kPhase{"phase", Index::kSingle, {}, "", "a graph with `phases:`",
    "the index of the current phase after the step (`Controller::phase()`, docs/tasks.md, Phases)"};
const Family kManipulability{"manipulability", Index::kSingle, {}, "m^n for n translational axes",
    "`outputs.manipulability: true`",
    "sqrt(det(J J^T)) of the task Jacobian after the step (`Controller::manipulability()`, docs/reliability.md "
    "\"Singular poses\")"};

const Family kQ{"q", Index::kJoint, {}, "rad", "", "joint positions, j = 1 … joints", Table::kRobotState};
const Family kDq{"dq", Index::kJoint, {}, "rad/s", "", "joint velocities", Table::kRobotState};
const Family kJ{"J", Index::kAxisJoint, {}, "", "",
    "the task Jacobian the controller was given, world frame, one row per graph axis", Table::kRobotState};
const Family kEeVelocityWorld{"ee_velocity_world", Index::kAxis, {}, "m/s", kRotated,
    "the tool velocity in the world (with `ee_world.*`, the world's robot state: `ee.*`, `ee_velocity.*`, "
    "`f_sensed.*` are then in the task frame)", Table::kRobotState};
const Family kFSensedWorld{"f_sensed_world", Index::kAxis, {}, "N", kRotated, "the sensed force in the world",
    Table::kRobotState};
const Family kOrientation{"orientation", Index::kComponent, kQuaternion, "",
    "a URDF arm (it reports its tool orientation)",
    "the tool frame in the world as a unit quaternion", Table::kRobotState};
const Family kAngularVelocity{"angular_velocity", Index::kComponent, kXyz, "rad/s", "a URDF arm",
    "the tool's angular velocity, world frame", Table::kRobotState};
const Family kJAngular{"J_angular", Index::kComponentJoint, kXyz, "", "a URDF arm",
    "the angular Jacobian, world frame", Table::kRobotState};
const Family kForceSample{"force_sample", Index::kSingle, {}, "", "",
    "the force sample counter the controller read (`safety.max_force_age`)", Table::kRobotState};
// clang-format on

std::span<const Family* const> families() {
  static const Family* const kAll[] = {&kT,
                                       &kEe,
                                       &kEeVelocity,
                                       &kFExt,
                                       &kFExtMoment,
                                       &kFSensed,
                                       &kFFriction,
                                       &kEeWorld,
                                       &kFExtWorld,
                                       &kWrench,
                                       &kNodePosition,
                                       &kForceValue,
                                       &kObservable,
                                       &kFCmd,
                                       &kTau,
                                       &kQCmd,
                                       &kDqCmd,
                                       &kProximity,
                                       &kContact,
                                       &kFaults,
                                       &kLimits,
                                       &kPhase,
                                       &kManipulability,
                                       &kQ,
                                       &kDq,
                                       &kJ,
                                       &kEeVelocityWorld,
                                       &kFSensedWorld,
                                       &kOrientation,
                                       &kAngularVelocity,
                                       &kJAngular,
                                       &kForceSample};
  return kAll;
}

std::string prefix(const Family& f) { return std::string(f.name) + "."; }

std::string component(const Family& f, std::size_t c) {
  std::string name = prefix(f) + std::string(f.components[c]);
  if (f.index == Index::kComponentJoint) name += ".";
  return name;
}

void append(std::vector<std::string>& out, const Family& f, const Shape& shape) {
  const auto joints = [&](const std::string& p) {
    for (int j = 1; j <= shape.joints; ++j) out.push_back(p + std::to_string(j));
  };
  switch (f.index) {
    case Index::kSingle: out.emplace_back(f.name); break;
    case Index::kAxis:
      for (const std::string& a : *shape.axes) out.push_back(prefix(f) + a);
      break;
    case Index::kJoint: joints(prefix(f)); break;
    case Index::kAxisJoint:
      for (const std::string& a : *shape.axes) joints(prefix(f) + a + ".");
      break;
    case Index::kComponent:
      for (std::size_t c = 0; c < f.components.size(); ++c) out.push_back(component(f, c));
      break;
    case Index::kComponentJoint:
      for (std::size_t c = 0; c < f.components.size(); ++c) joints(component(f, c));
      break;
    case Index::kChannel:
      for (int i = 0; i < shape.channels; ++i) out.push_back(prefix(f) + std::to_string(i));
      break;
    case Index::kGraph: break;
  }
}

std::vector<std::string> names(const Family& f, const Shape& shape) {
  std::vector<std::string> out;
  append(out, f, shape);
  return out;
}

namespace {

// The column pattern as the docs show it: `q.<j>`, `wrench.<fx|fy|…>`.
std::string pattern(const Family& f) {
  std::string parts;
  for (std::string_view c : f.components) parts += (parts.empty() ? "" : "\\|") + std::string(c);
  switch (f.index) {
    case Index::kSingle:
    case Index::kGraph: return "`" + std::string(f.name) + "`";
    case Index::kAxis: return "`" + prefix(f) + "<axis>`";
    case Index::kJoint: return "`" + prefix(f) + "<j>`";
    case Index::kAxisJoint: return "`" + prefix(f) + "<axis>.<j>`";
    case Index::kComponent: return "`" + prefix(f) + "<" + parts + ">`";
    case Index::kComponentJoint: return "`" + prefix(f) + "<" + parts + ">.<j>`";
    case Index::kChannel: return "`" + prefix(f) + "<i>`";
  }
  return {};
}

}  // namespace

std::string columns_markdown(Table table) {
  std::string out = "| column | unit | present | meaning |\n|---|---|---|---|\n";
  for (const Family* f : families()) {
    if (f->table != table) continue;
    out += "| " + pattern(*f) + " | " + (f->unit.empty() ? "" : std::string(f->unit)) + " | " +
           (f->when.empty() ? "always" : "only with " + std::string(f->when)) + " | " + std::string(f->description) +
           " |\n";
  }
  return out;
}

std::string with_generated_block(std::string page, std::string_view begin, const std::string& table) {
  constexpr std::string_view kEnd = "<!-- end generated -->\n";
  const std::size_t b = page.find(begin);
  if (b == std::string::npos) throw std::invalid_argument("no line " + std::string(begin));
  const std::size_t from = b + begin.size();
  const std::size_t e = page.find(kEnd, from);
  if (e == std::string::npos)
    throw std::invalid_argument("no line " + std::string(kEnd) + " after " + std::string(begin));
  return page.replace(from, e - from, table);
}

std::string with_generated_tables(std::string_view page) {
  std::string out =
      with_generated_block(std::string(page), "<!-- generated: trace columns -->\n", columns_markdown(Table::kTrace));
  return with_generated_block(std::move(out), "<!-- generated: robot state columns -->\n",
                              columns_markdown(Table::kRobotState));
}

}  // namespace mvdc::log_schema
