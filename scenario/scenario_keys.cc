#include "scenario/scenario_keys.h"

#include <algorithm>
#include <cctype>
#include <stdexcept>
#include <string>

#include "framework/task_frame.h"
#include "scenario/robots/robot_list.h"
#include "scenario/shapes/shape_geometry.h"

namespace mvdc::sim::scenario_keys {

namespace {

// Every robot type's `robot:` section, in RobotTypeList's order: `type` (a choice of every type), then its keys.
const std::vector<KeySection>& robot_sections() {
  static const std::vector<KeySection> all = [] {
    std::vector<std::string> types;
    for (const RobotKeys* k : robot_keys()) types.push_back(k->name);
    std::vector<KeySection> out;
    for (const RobotKeys* k : robot_keys()) {
      KeySection s{std::string("robot (type: ") + k->name + ")",
                   k->description,
                   {required(choice_param("type", types, "the arm"))}};
      s.keys.insert(s.keys.end(), k->keys.begin(), k->keys.end());
      out.push_back(std::move(s));
    }
    return out;
  }();
  return all;
}

}  // namespace

const KeySection& top_level() {
  static const KeySection s{
      "",
      "The top level of a scenario file (docs/scenarios.md).",
      {
          text_param("description", "free text"),
          with_default(
              text_param("name", "the case name of a file without `cases:` (a case's `effective.yaml` writes it)"),
              std::string("default")),
          required(positive(number_param("duration", "s", "simulated time"))),
          with_default_text(
              positive(number_param("control_period", "s", "must equal the controller's `control_period` when given")),
              "the controller's"),
          with_default(in_range(integer_param("physics_substeps", "physics steps per control period"), 1, 1000), 1.0),
          with_default_text(fixed_list_param("gravity", 3, "m/s^2", "gravity, world frame"), "[0, 0, -9.81]"),
          required(custom_param("robot", "mapping", "", "the arm (below)")),
          custom_param("environment", "mapping", "", "the objects (below)"),
          custom_param("sensors", "mapping", "", "force and proximity sensors (below)"),
          required(
              custom_param("controller", "path or mapping", "",
                           "a graph file (relative to the scenario) or an inline graph (the graph file keys above)")),
          custom_param("events", "list of mappings", "", "object removals and insertions, sensor faults (below)"),
          custom_param("outputs", "mapping", "", "what a run writes (below)"),
          custom_param("metrics", "mapping", "", "which axis and force the metrics judge (below)"),
          custom_param("expect", "condition or list", "",
                       "conditions `mvdc test` checks, e.g. `settling_time < 1` (docs/testing.md)"),
          custom_param("cases", "mapping", "",
                       "case name -> `{PATH: value, ...}` overrides and the case's own `expect:`"),
      }};
  return s;
}

const KeySection& robot(std::string_view type) {
  for (std::size_t i = 0; i < robot_keys().size(); ++i)
    if (robot_keys()[i]->name == type) return robot_sections()[i];
  throw std::logic_error("scenario_keys::robot: no robot type '" + std::string(type) + "'");
}

const KeySection& joint_friction() {
  static const KeySection s{
      "robot.joint_friction",
      "Per-joint friction of the Gaz et al. model, tau_f = phi1 / (1 + exp(-phi2 (qdot + phi3))) - phi1 / (1 + exp(-phi2 phi3)).",
      {
          required(custom_param("phi1", "list (one per joint)", "N*m", "magnitude")),
          required(custom_param("phi2", "list (one per joint)", "s/rad", "slope")),
          required(custom_param("phi3", "list (one per joint)", "rad/s", "offset")),
      }};
  return s;
}

const KeySection& position_servo() {
  static const KeySection s{
      "robot.position_servo",
      "A position-controlled arm (sim/position_servo.h): the controller's joint position and velocity commands pass "
      "the servo's own dead time, then tau = M(q) (w^2 (q_d - q) + 2 zeta w (dq_d - dq)), w = 2 pi bandwidth, on "
      "top of the gravity compensation: each joint closes as a second-order system of that bandwidth and damping.",
      {
          required(positive(number_param("bandwidth", "Hz", "natural frequency of the closed joint"))),
          with_default(non_negative(number_param("damping_ratio", "", "zeta of the closed joint")), 1.0),
          with_default(
              non_negative(number_param("dead_time", "s", "the servo's own delay, a multiple of the control period")),
              0.0),
      }};
  return s;
}

const KeySection& tool() {
  static const KeySection s{
      "robot.tool",
      "The shape that touches the environment (sim/tool_shape.h, docs/simulator.md §3): a point (the tool point), "
      "a flat disc, a polishing pad, whose face is centred on the tool point in the tool frame's x-y plane (the "
      "tool-link frame, its axis the frame's z axis), or a sphere, a ball tip centred on the tool point. The disc's "
      "face is sampled by its centre (half the contact's stiffness and damping) and `ring_points` rim points (the "
      "other half), so that it feels the force and the tilt stiffness K r^2 / 4 of a uniform pressure over the "
      "face. The ball touches when its surface reaches the object's, along the normal through its centre, and its "
      "friction acts at its contact point. A disc's or a ball's moment about the tool point is in the trace "
      "(`f_ext.rx`..`rz`) and in the wrist sensor's reading.",
      {
          required(choice_param("shape", {"point", "disc", "sphere"}, "the tool's shape")),
          positive(number_param("radius", "m", "the disc's or the ball's radius (a disc and a sphere need it)")),
          with_default(in_range(integer_param("ring_points", "penalty points on the disc's rim"), 3, 360), 16.0),
      }};
  return s;
}

const KeySection& environment() {
  static const KeySection s{
      "environment",
      "The world's objects.",
      {required(custom_param("objects", "mapping", "", "object name -> object (events name them)"))}};
  return s;
}

// The shape keys (each once, first where a shape takes it, its description after every shape
// that takes it), from the shapes' own declarations (scenario/shapes/<shape>.h).
const KeySection& object() {
  static const KeySection s = [] {
    const std::vector<const ShapeKeys*>& shapes = shape_keys();
    std::vector<std::string> types;
    std::string which;  // "A box (`center`, ...), ... or a cylinder (...)"
    for (std::size_t i = 0; i < shapes.size(); ++i) {
      types.push_back(shapes[i]->name);
      which += i == 0 ? "" : i + 1 == shapes.size() ? " or " : ", ";
      which += shapes[i]->noun;
      std::string keys;
      for (const ParamDecl& k : shapes[i]->keys) keys += (keys.empty() ? "`" : ", `") + k.name + "`";
      which += " (" + keys + ")";
    }
    which[0] = static_cast<char>(std::toupper(static_cast<unsigned char>(which[0])));
    KeySection out{
        "environment.objects.NAME",
        which +
            "; each type takes only its own shape keys. Contact is a linear spring-damper along the outward normal of "
            "the nearest surface on the tool point, F_n = max(0, K depth - D v_n), with depth and normal in closed "
            "form, plus Coulomb friction in the tangent plane (a stick-slip anchor spring of stiffness K and damping "
            "D, capped at static_friction F_n while sticking and at friction F_n while sliding; docs/simulator.md "
            "§3).",
        {required(choice_param("type", types, "the shape"))}};
    for (const ShapeKeys* shape : shapes) {
      for (const ParamDecl& k : shape->keys) {
        const auto same = [&](const ParamDecl& p) { return p.name == k.name; };
        if (std::any_of(out.keys.begin(), out.keys.end(), same)) continue;
        std::string owners;
        for (const ShapeKeys* t : shapes)
          if (std::any_of(t->keys.begin(), t->keys.end(), same))
            owners += (owners.empty() ? "" : ", ") + std::string(t->name);
        ParamDecl decl = k;
        decl.description = owners + ": " + k.description;
        out.keys.push_back(std::move(decl));
      }
    }
    for (ParamDecl& k : std::vector<ParamDecl>{
             required(positive(number_param("stiffness", "N/m", "contact stiffness K"))),
             with_default(non_negative(number_param("damping", "N*s/m", "contact damping D")), 0.0),
             with_default(non_negative(number_param("friction", "",
                                                    "Coulomb coefficient while sliding, mu_k (0: frictionless)")),
                          0.0),
             with_default_text(non_negative(number_param("static_friction", "",
                                                         "Coulomb coefficient while sticking, mu_s, >= friction")),
                               "friction"),
             with_default(bool_param("present", "in the world at t = 0 (an `insert` event adds it later)"), true),
         })
      out.keys.push_back(std::move(k));
    return out;
  }();
  return s;
}

const KeySection& sensors() {
  static const KeySection s{
      "sensors",
      "What the controller reads.",
      {
          custom_param("force", "mapping", "", "the force sensor (below); default: no delay, filter or noise"),
          custom_param("proximity", "list of mappings", "",
                       "distance sensors along rays from the tool (below), at most 8"),
          custom_param("wrist", "mapping", "",
                       "a 6-axis force/torque sensor between the flange and a tool with mass (below); needs a "
                       "`type: urdf` robot and a controller with a `sensor:` section"),
      }};
  return s;
}

const KeySection& wrist_sensor() {
  static const KeySection s{
      "sensors.wrist",
      "A wrist force/torque sensor on the tool link (sim/wrist_sensor.h): it reads the wrench the tool exerts on "
      "it, in its own frame, which turns with the flange: F = R_ws^T (F_contact + m g - m a_c), M = r_p x F_contact "
      "+ c x (m g - m a_c) about its origin (a point-mass tool; a_c from the CoM's velocity difference over the "
      "control period), delayed, low-pass filtered, plus a bias, a drift growing with time and Gaussian noise. The "
      "tool's mass and centre of mass are added to the arm's last body, so the robot's gravity compensation "
      "carries the tool (a Franka with its load set). The controller reads it through its `sensor:` section. "
      "The stability analysis puts its dead time (the loop's: what `stability-map --delay` sets and the margin "
      "warnings point at), its low-pass and the tool's inertial force in the loop (docs/analysis.md, \"Frames and "
      "sensors\").",
      {
          with_default_text(custom_param("frame", "mapping", "",
                                         "the sensor frame in the tool-link frame: `rpy` (deg) or `rotation_axis` "
                                         "with `rotation_angle` (deg), the forms of a graph's task_frame"),
                            "the tool-link frame"),
          with_default(fixed_list_param("position", 3, "m", "the sensor origin in the tool-link frame"), 0.0),
          with_default(non_negative(number_param("tool_mass", "kg", "the tool body beyond the sensor")), 0.0),
          with_default(fixed_list_param("tool_center_of_mass", 3, "m", "the tool's centre of mass, sensor frame"), 0.0),
          with_default(
              fixed_list_param("bias", 6, "N, N*m", "constant offset of (fx, fy, fz, tx, ty, tz), sensor frame"), 0.0),
          with_default(fixed_list_param("drift", 6, "N/s, N*m/s", "the bias's growth per second of simulated time"),
                       0.0),
          with_default(non_negative(number_param("noise_std", "N", "std of Gaussian noise on each force axis")), 0.0),
          with_default(
              non_negative(number_param("moment_noise_std", "N*m", "std of Gaussian noise on each moment axis")), 0.0),
          with_default(non_negative(integer_param("seed", "noise seed: same seed, same noise")), 0.0),
          with_default(non_negative(number_param("dead_time", "s", "delay, a multiple of the control period")), 0.0),
          with_default(non_negative(number_param("time_constant", "s", "first-order low-pass; 0 = no filter")), 0.0),
      }};
  return s;
}

const KeySection& force_sensor() {
  static const KeySection s{
      "sensors.force",
      "The measured contact force: delayed, low-pass filtered (give at most one of `cutoff_frequency` and "
      "`time_constant`) and noisy.",
      {
          with_default(non_negative(number_param("dead_time", "s", "delay, a multiple of the control period")), 0.0),
          with_default(
              non_negative(number_param("cutoff_frequency", "Hz", "first-order low-pass cutoff; 0 = no filter")), 0.0),
          with_default(non_negative(number_param("time_constant", "s", "or the low-pass time constant; 0 = no filter")),
                       0.0),
          with_default(
              non_negative(number_param("noise_std", "N", "standard deviation of additive Gaussian noise, every axis")),
              0.0),
          with_default(non_negative(integer_param("seed", "noise seed: same seed, same noise")), 0.0),
          with_default(choice_param("sample", {"previous_step", "control_instant"},
                                    "which contact force a control instant samples (docs/scenarios.md, loop timing)"),
                       std::string("previous_step")),
      }};
  return s;
}

const KeySection& proximity_sensor() {
  static const KeySection s{
      "sensors.proximity[i]",
      "Entry i fills proximity channel i with the distance from the tool point to the first object along the ray "
      "(+inf beyond range; 0 while pressed into the face the ray looks into).",
      {
          required(custom_param("direction", "list of 3 numbers", "",
                                "the ray's direction from the tool, world frame, not zero")),
          required(positive(number_param("range", "m", "the longest distance measured"))),
      }};
  return s;
}

const KeySection& wrist_sensor_frame() {
  static const KeySection s{
      "sensors.wrist.frame",
      "The sensor frame in the tool-link frame: a fixed rotation R_ts whose columns are the sensor's x, y, z in "
      "tool-link coordinates. Give `rotation_axis` with `rotation_angle`, or `rpy`.",
      rotation_params("tool-link", "R_ts")};
  return s;
}

const KeySection& event() {
  static const KeySection s{
      "events[i]",
      "At `time`, one of: remove an object, insert one, inject a sensor fault for `duration` "
      "(what the controller reads, never the truth; docs/reliability.md), or set run-time inputs of the graph "
      "(`set:`, at the first control step at or after `time`; docs/tasks.md).",
      {
          required(non_negative(number_param("time", "s", "when"))),
          custom_param("remove", "object name", "", "take this object out of the world"),
          custom_param("insert", "object name", "", "put this object into the world"),
          custom_param("fault", "one of nan, freeze, dropout, spike", "", "inject this fault"),
          custom_param("sensor", "one of force, proximity", "", "fault: the faulty sensor (required)"),
          custom_param("duration", "number", "s", "fault: how long, positive (required)"),
          custom_param("magnitude", "number", "N or m", "spike: added to every selected value (required for a spike)"),
          with_default_text(custom_param("channel", "axis name or index", "",
                                         "fault: one force axis by name or one proximity channel by index"),
                            "all"),
          custom_param("set", "mapping of input name -> value", "",
                       "set these graph inputs (NODE.INPUT or NODE.FORCE.INPUT, `mvdc graph` lists them), each a list "
                       "of the input's size or one number for every entry, all at the same step"),
          with_default(non_negative(number_param("ramp", "s",
                                                 "set: reach the values linearly over this time, for every input of "
                                                 "the event (each must be rampable); 0 is at once")),
                       0.0),
      }};
  return s;
}

const KeySection& outputs() {
  static const KeySection s{
      "outputs",
      "What `mvdc run` writes per case.",
      {
          with_default(bool_param("trace", "write trace.csv"), true),
          with_default(bool_param("plot", "write trace.png (needs the trace)"), true),
          with_default(positive(integer_param("trace_every", "write every Nth control step's trace row")), 1.0),
          with_default(bool_param("robot_state",
                                  "also trace the robot state the controller read (q, dq, J, ...): what "
                                  "`mvdc replay` needs (docs/replay.md)"),
                       false),
          with_default(bool_param("manipulability",
                                  "also trace the controller's manipulability sqrt(det(J J^T)) on the task axes (the "
                                  "observable `safety.min_manipulability` guards; docs/reliability.md)"),
                       false),
      }};
  return s;
}

const KeySection& metrics() {
  static const KeySection s{
      "metrics",
      "Which axis and force the metrics judge; by default the axis and F_d of the graph's first `force_error_integral` "
      "(its largest |F_d|).",
      {
          with_default_text(custom_param("axis", "axis name", "", "the judged axis"), "from the graph"),
          with_default_text(number_param("desired_force", "N", "the force the metrics judge against"),
                            "from the graph"),
          with_default(positive(number_param("settle_band", "", "settling band, a fraction of |desired_force|")), 0.02),
          with_default_text(non_negative(number_param("loss_after", "s",
                                                      "without a scheduled removal: the contact loss the loss metrics "
                                                      "judge is the first fall of the force to 0 at or after this")),
                            "not set"),
      }};
  return s;
}

std::vector<const KeySection*> all() {
  std::vector<const KeySection*> out{&top_level()};
  for (const KeySection& s : robot_sections()) out.push_back(&s);
  for (const KeySection* s :
       {&joint_friction(), &position_servo(), &tool(), &environment(), &object(), &sensors(), &force_sensor(),
        &proximity_sensor(), &wrist_sensor(), &wrist_sensor_frame(), &event(), &outputs(), &metrics()})
    out.push_back(s);
  return out;
}

ReferencePart reference_part() {
  return ReferencePart{"Scenario file",
                       "A scenario (`mvdc run`, docs/scenarios.md) names the robot, the environment, the sensors, the "
                       "controller graph, events, the duration and the outputs. Unknown and duplicate keys are errors.",
                       all()};
}

}  // namespace mvdc::sim::scenario_keys
