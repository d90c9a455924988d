#include "framework/graph_keys.h"

#include "framework/task_frame.h"

namespace mvdc {

const KeySection& graph_top_level_keys() {
  static const KeySection section{
      "",
      "The top level of a graph file (also the value of a scenario's inline `controller:`).",
      {
          required(custom_param("axes", "list of names", "",
                                "the task axes, e.g. `[x, z]`, in the order of every per-axis value")),
          with_default(positive(number_param("control_period", "s",
                                             "the period of `Controller::step`; dead times are multiples of it")),
                       0.001),
          custom_param("plugins", "list of names or paths", "",
                       "shared libraries adding types: a name (`NAME.so` in `MVDC_PLUGIN_PATH` or the installed "
                       "plugin directory) or a path (relative to the file) in a trusted directory (plugins.md)"),
          required(custom_param("nodes", "mapping", "", "node name -> node (names: letters, digits, `_`)")),
          text_param("description", "free text"),
          custom_param("safety", "mapping", "", "limits enforced inside every control step (below)"),
          custom_param("task_frame", "mapping", "",
                       "a fixed rotation of the task axes against the world (below); absent: world axes"),
          custom_param("sensor", "mapping", "",
                       "wrist force/torque sensor conditioning (below): the graph's force is derived from "
                       "`SensorSignals::wrench` and the tool orientation; absent: `SensorSignals::force` is used"),
          custom_param("phases", "list of mappings", "",
                       "the task as a sequence of phases ended by conditions (below; docs/tasks.md, Phases); "
                       "absent: no phases"),
      }};
  return section;
}

const KeySection& safety_keys() {
  static const KeySection section{
      "safety",
      "Limits enforced inside every control step; docs/reliability.md says what each does when it acts. "
      "An absent key is no limit.",
      {
          custom_param("max_torque", "number or list (one per joint)", "N*m",
                       "joint torque limit, one value for every joint or one per joint (each positive)"),
          positive(
              number_param("max_torque_rate", "N*m/s", "the most a joint torque may change per second (Panda: 1000)")),
          positive(number_param("max_virtual_speed", "m/s", "the most speed of each virtual object")),
          positive(number_param("max_offset", "m", "the most distance of each virtual object from the tool")),
          positive(number_param("max_force", "N", "a sensed force component beyond this is invalid")),
          positive(integer_param("max_force_age", "control periods without a new force sample before it is stale")),
          custom_param("max_contact_force", "mapping", "",
                       "a cap on the sensed contact force with its reaction (below); absent: none"),
          with_default(non_negative(number_param("wrong_sign_window", "s",
                                                 "how long the force must keep growing while the tool moves along it "
                                                 "before kFaultWrongForceSign trips (docs/reliability.md); 0: off")),
                       0.1),
          positive(
              number_param("min_manipulability", "m^n",
                           "sqrt(det(J J^T)) of the task Jacobian (n translational axes) below which the pose is "
                           "singular: kFaultSingularPose, zero task force and torque until reset (Panda on x, y, z: "
                           "0.005)")),
      }};
  return section;
}

const KeySection& contact_force_cap_keys() {
  static const KeySection section{
      "safety.max_contact_force",
      "A cap on the sensed contact force: the force the controller uses (after `sensor:` conditioning, task "
      "frame). Give `norm` or `limit`. The step whose force first exceeds it reports `kFaultContactForceCap` and "
      "starts the reaction in that same step, until `Controller::reset()`: the virtual objects freeze and the "
      "command nodes follow, at rest, the tool's position at the trip (`hold`), or a reference that moves from "
      "there along the trip step's force on x, y, z (away from the surface) by `distance` at `speed` and then "
      "holds (`retract`; docs/reliability.md, Contact force cap).",
      {
          positive(number_param("norm", "N", "the cap on the norm of the force over the graph's x, y, z")),
          positive(
              axis_vector_param("limit", "N, N*m", "the cap on the magnitude of each component, one per graph axis")),
          required(choice_param("reaction", {"hold", "retract"}, "what the controller does once the cap trips")),
          positive(number_param("distance", "m", "retract: how far the reference moves along the force")),
          positive(number_param("speed", "m/s", "retract: how fast the reference moves")),
      }};
  return section;
}

const KeySection& task_frame_keys() {
  static const KeySection section{
      "task_frame",
      "The task frame: the graph's axes rotated against the world (base) frame by a fixed rotation R "
      "(the task frame in the world). Every task quantity of the graph is then in the task frame: the "
      "tool position, velocity and Jacobian rows, the task inertia, the sensed force, every position "
      "written in the graph (a target's), the virtual objects; the commanded task force is rotated back "
      "to the world. R must map the graph's axes onto themselves (a graph on [x, z] can only be rotated "
      "about y); rotational axes rx, ry, rz rotate with the same R. Give `rotation_axis` with "
      "`rotation_angle`, or `rpy` (docs/tasks.md, Task frames).",
      rotation_params("world", "R")};
  return section;
}

const KeySection& sensor_keys() {
  static const KeySection section{
      "sensor",
      "Wrist force/torque sensor conditioning (docs/realtime-api.md, Wrist force/torque sensors). With it, "
      "every step derives the graph's force (world frame, graph axes: what `SensorSignals::force` means "
      "without it) from the raw reading `SensorSignals::wrench` (sensor frame) and the tool orientation "
      "`RobotState::orientation`, which the robot must report. In order: w = sign * reading - bias - tool "
      "wrench (its weight m R_ws^T g at its centre of mass, the moment c x f about the sensor origin); the "
      "moments moved to `tool_point`; `low_pass`; `deadband`; rotated to the world by R_ws = R_wt R_ts; the "
      "graph's axes taken (x, y, z of the force, rx, ry, rz of the moment). While a tare runs the virtual "
      "objects hold. Everything downstream (task frame, `safety.max_force`, the virtual forces) is unchanged.",
      {
          with_default(choice_param("sign", {"environment_on_tool", "tool_on_environment"},
                                    "what the reading is: the force of the environment on the tool, or of the "
                                    "tool on the environment (then the reading is negated first)"),
                       std::string("environment_on_tool")),
          custom_param("frame", "mapping", "",
                       "the sensor frame in the tool frame, R_ts (below); absent: the tool frame"),
          with_default(fixed_list_param("bias", 6, "N, N*m",
                                        "a known bias of the sign-corrected reading, sensor frame (fx, fy, fz, tx, "
                                        "ty, tz); a tare replaces it"),
                       0.0),
          custom_param("tare", "mapping", "",
                       "zeroing: the bias is measured at reset and on Controller::tare() (below); absent: no tare"),
          custom_param("tool", "mapping", "",
                       "the tool between the sensor and the contact, whose weight is removed (below); absent: none"),
          with_default_text(fixed_list_param("gravity", 3, "m/s^2", "the gravity vector, world frame"),
                            "[0, 0, -9.81]"),
          with_default(fixed_list_param("tool_point", 3, "m",
                                        "the point the moments are taken about, sensor frame (default: the sensor "
                                        "origin)"),
                       0.0),
          custom_param("low_pass", "mapping", "",
                       "a first-order low-pass on the compensated wrench (below); absent: none"),
          custom_param("deadband", "mapping", "", "a deadband on each component (below); absent: none"),
      }};
  return section;
}

const KeySection& waypoint_orientation_keys() {
  static const KeySection section{
      "nodes.<trajectory>.waypoints[k].orientation",
      "The tool orientation a trajectory's waypoint reaches: the tool frame (the frame of the trace's "
      "`orientation.*` columns) in the task frame (the world without `task_frame:`), as the rotation R whose "
      "columns are the tool's x, y, z. A waypoint without one keeps the orientation before it (the tool's at "
      "the reset for the first); each segment turns along the shortest rotation between its ends, with the "
      "segment's interpolation. The impedance node that follows the trajectory must hold the orientation "
      "(`orientation_stiffness` > 0); it then follows this orientation instead of the one at reset. Give "
      "`rotation_axis` with `rotation_angle`, or `rpy` (docs/conventions.md, Rotations).",
      rotation_params("task-frame", "R")};
  return section;
}

const KeySection& sensor_frame_keys() {
  static const KeySection section{
      "sensor.frame",
      "The sensor frame in the tool frame (the frame of `RobotState::orientation`): a fixed rotation R_ts "
      "whose columns are the sensor's x, y, z in tool coordinates. Give `rotation_axis` with "
      "`rotation_angle`, or `rpy`.",
      rotation_params("tool", "R_ts")};
  return section;
}

const KeySection& sensor_tare_keys() {
  static const KeySection section{
      "sensor.tare",
      "A tare replaces the bias by the mean of `samples` readings (after the sign and the tool "
      "compensation, sensor frame), one per step, over the first steps after `Controller::reset()` and "
      "after `Controller::tare()`; meanwhile the virtual objects hold and `Controller::taring()` is true. "
      "Tare in the air, at rest, never in contact.",
      {
          required(positive(integer_param("samples", "readings averaged (one per step)"))),
      }};
  return section;
}

const KeySection& sensor_tool_keys() {
  static const KeySection section{
      "sensor.tool",
      "The tool mounted on the sensor: its weight m g, with g turned into the sensor frame by the tool "
      "orientation, acts at its centre of mass and is removed from the reading (force and moment).",
      {
          required(non_negative(number_param("mass", "kg", "the tool's mass"))),
          required(fixed_list_param("center_of_mass", 3, "m", "the tool's centre of mass, sensor frame")),
      }};
  return section;
}

const KeySection& sensor_low_pass_keys() {
  static const KeySection section{
      "sensor.low_pass",
      "A first-order low-pass on the compensated wrench, exactly discretised: y += alpha (w - y) per "
      "control period, alpha = 1 - exp(-period / tau), tau = 1 / (2 pi cutoff_frequency); it starts at 0 "
      "at reset and after a tare.",
      {
          required(positive(number_param("cutoff_frequency", "Hz",
                                         "the -3 dB frequency, below the Nyquist frequency 1 / (2 control_period)"))),
      }};
  return section;
}

const KeySection& sensor_deadband_keys() {
  static const KeySection section{
      "sensor.deadband",
      "A deadband on each component of the filtered wrench, sensor frame: a component whose magnitude is "
      "at most the band reads 0, a larger one is moved toward 0 by the band (no step at its edge).",
      {
          with_default(non_negative(number_param("force", "N", "the band of fx, fy, fz")), 0.0),
          with_default(non_negative(number_param("moment", "N*m", "the band of tx, ty, tz")), 0.0),
      }};
  return section;
}

const KeySection& phase_keys() {
  static const KeySection section{
      "phases[i]",
      "One phase of the task (docs/tasks.md, Phases). The first phase is entered at `Controller::reset()`. On "
      "entry the phase hands its `set:` values to `Controller::set_input`; then, every control step, its "
      "`until:` condition is evaluated over the controller's own signals after the step: `phase_time` (s in "
      "the phase), `moved` (m, the tool's distance from where it was on entry, over x, y, z), `force_norm` "
      "(N, the force over x, y, z), `proximity` (m, the smallest reading; inf without one), `manipulability` (m^n, sqrt(det(J J^T)) of the task Jacobian), per graph axis A "
      "`force.A` (the force the controller used, task frame), `x.A` and `dx.A` (the tool, task frame), and "
      "per virtual node N `N.x.A` and `N.dx.A`; with trajectories, per trajectory T `T.done` (1 once it holds at its "
      "last waypoint or its goal, else 0) and `trajectory_done` (1 when every trajectory is done). When it has held for `for:` seconds the phase `next:` is "
      "entered. A fault of the step (any but a bad proximity reading, and a bad robot state, which returns "
      "zero torque before the phases) or the `timeout:` (reported as `kFaultPhaseTimeout`) enters `on_fault:`.",
      {
          required(
              custom_param("name", "text", "", "the phase's name (the trace's `phase` column counts phases from 0)")),
          custom_param(
              "set", "mapping", "",
              "run-time input name -> value (one number for every entry, or a list of the input's size), set on entry"),
          with_default(non_negative(number_param("ramp", "s", "the ramp of every rampable value of `set`")), 0.0),
          custom_param("until", "condition", "", "the condition that ends the phase; absent: it lasts until a fault"),
          non_negative(number_param("for", "s", "how long `until` must hold without a break (absent: one step)")),
          custom_param("next", "text", "", "the phase entered when `until` holds; absent: the next in the list"),
          custom_param("on_fault", "text", "", "the phase entered on a fault or the timeout; absent: none"),
          positive(number_param("timeout", "s", "the longest the phase may last; needs `on_fault`")),
      }};
  return section;
}

}  // namespace mvdc
