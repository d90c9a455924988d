#include "analysis/linearize.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include <fmt/format.h>

#include "analysis/contact_face.h"
#include "analysis/contact_friction.h"
#include "analysis/loop_model.h"
#include "analysis/sensor_chain.h"
#include "analysis/static_equilibrium.h"
#include "framework/diagnostics.h"
#include "scenario/shapes/shape_type.h"

namespace mvdc::analysis {

namespace {

[[noreturn]] void fail(const SourceMark& mark, const std::string& path, const std::string& message) {
  throw ConfigError({Diagnostic{mark, path, message}});
}

SourceMark file_mark(const std::string& file) { return SourceMark{std::make_shared<const std::string>(file), 0, 0}; }

// A round object's tangent plane: at most this many re-settlings, done when its normal turns less
// than this (rad) between two.
constexpr int kMaxTangentTurns = 20;
constexpr double kTangentTurned = 1e-12;

std::string vec_text(const AxisVector& v, const std::vector<std::string>& names, const char* unit) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i)
    s += fmt::format("{}{} = {:.6g}", i ? ", " : "", names[static_cast<std::size_t>(i)], v[i]);
  return s + ")" + (*unit ? std::string(" ") + unit : std::string());  // a unit-free vector: none
}

void add_note(std::vector<std::string>& notes, const std::string& note) {
  if (std::find(notes.begin(), notes.end(), note) == notes.end()) notes.push_back(note);
}

// The loop model's notes and its forces' linear models' notes (each named by its node), once each.
void add_model_notes(std::vector<std::string>& notes, const LoopModel& m, const Graph& graph) {
  for (const auto& note : m.notes) add_note(notes, note);
  for (const LinearNode& v : m.nodes)
    for (const ForceSlot& f : v.forces)
      for (const auto& note : f.model.notes)
        add_note(notes, fmt::format("node {}: {}", graph.nodes()[static_cast<std::size_t>(v.graph_index)].name, note));
}

// The loop's dead time in control periods beyond the sensor's: the forces that read the sensed
// force must all read it through the same delay (one delay per loop).
int force_dead_time_samples(const LoopModel& m, const Graph& graph) {
  int samples = -1;
  for (const LinearNode& v : m.nodes) {
    for (const ForceSlot& f : v.forces) {
      if (!f.model.reads_force()) continue;
      if (samples >= 0 && f.model.dead_time_samples != samples) {
        const GraphNode& g = graph.nodes()[static_cast<std::size_t>(v.graph_index)];
        fail(force_mark(*f.force, g), force_path(*f.force, g),
             fmt::format(
                 "the virtual forces read the sensed force through different dead times ({} and {} control periods): "
                 "the loop has several delays; the analysis handles one (put the dead time on the sensor instead)",
                 samples, f.model.dead_time_samples));
      }
      samples = f.model.dead_time_samples;
    }
  }
  return std::max(0, samples);
}

// The robot at the rest point `x` (task axes): posed in the world, its inertia, damping and
// joint-space model on the task axes (the target's key when out of reach).
RobotAtPoint robot_there(const sim::ScenarioCase& c, const LoopModel& m, const AxisVector& x,
                         const std::vector<std::string>& axes, const SourceMark& mark, const std::string& path) {
  const TaskFrame& frame = c.graph->task_frame();
  try {
    return in_task_frame(robot_at_point(c, frame.to_world(x), axes, m.joint_gains, m.servo.has_value()), frame);
  } catch (const std::exception& e) {
    fail(mark, path, fmt::format("operating point out of reach: {}", e.what()));
  }
}

// The rest position of the command's reference (the impedance's or the joint position command's), m.
AxisVector reference_at(const LoopModel& m, const Equilibrium& eq) {
  AxisVector x = m.X0;
  for (int v = m.leaf; v >= 0; v = m.nodes[static_cast<std::size_t>(v)].ref) x += eq.e[static_cast<std::size_t>(v)];
  return x;
}

// A joint_position_command: the arm's servo from the scenario (robot.position_servo), noted.
void add_servo(const sim::ScenarioCase& c, LoopModel& m, std::vector<std::string>& notes) {
  if (!m.servo) return;
  if (!c.robot.position_servo) {
    fail(file_mark(c.source), "robot.position_servo",
         fmt::format("the graph's command node '{}' commands joint positions: the arm needs a position_servo",
                     m.servo->node));
  }
  const sim::PositionServoParams& p = *c.robot.position_servo;
  ServoCommand& s = *m.servo;
  s.omega = 2.0 * std::numbers::pi * p.bandwidth;
  s.zeta = p.damping_ratio;
  s.delay_samples = static_cast<int>(std::lround(p.dead_time / c.control_period));
  s.dead_time = s.delay_samples * c.control_period;
  notes.push_back(fmt::format(
      "the position servo (bandwidth {:g} Hz, damping ratio {:g}) acts on the joints: tau = M (w^2 (q_d - q) + "
      "2 zeta w (dq_d - dq)) from the command of {} control period{} before, held over the period; its dead time "
      "({:g} ms) is fixed, not the loop's swept one: exact in the sampled loop (a shift register of the commands), a "
      "second-order Padé approximant in the continuous one",
      p.bandwidth, p.damping_ratio, s.delay_samples, s.delay_samples == 1 ? "" : "s", s.dead_time * 1e3));
}

// A task-axis point as a world point: through the task frame, then the axes named x, y, z.
Eigen::Vector3d world_point(const TaskFrame& frame, const AxisVector& x, const std::vector<std::string>& axes) {
  return to_world(frame.to_world(x), axes);
}

// No object at the rest point: the free-space loop. No contact force feeds back (the sensor reads
// none), so every axis is delay-independent; the forces' models are those at zero sensed force.
LinearizedCase linearize_free_space(const sim::ScenarioCase& c, LoopModel m, Equilibrium eq, LinearizedCase out) {
  const Graph& graph = *c.graph;
  const auto& axes = out.axis_names;
  const int n = graph.axes();
  const GraphNode& target = graph.nodes()[static_cast<std::size_t>(m.target_graph_index)];
  const std::vector<double> none(kMaxProximityChannels, std::numeric_limits<double>::infinity());
  if (update_force_models(m, AxisVector::Zero(n), none)) {
    auto again = solve_static(m, std::nullopt);
    if (!again)
      fail(target.mark, nodes_path(graph),
           "the controller has no unique static equilibrium in free space at the operating point");
    eq = *again;
  }
  add_note(out.notes,
           fmt::format("no contact at the operating point: the controller comes to rest at {} in free space, outside "
                       "every object present at t = 0; this is the free-space loop (no contact force feeds back, "
                       "so no axis has a delay margin)",
                       vec_text(eq.x, axes, "m")));
  if (!c.proximity.empty()) add_note(out.notes, "the proximity sensors read nothing (out of range) in free space");
  add_model_notes(out.notes, m, graph);
  const int sensor_samples = sensor_chain(c).dead_time_samples;
  out.dead_time = c.control_period * (sensor_samples + force_dead_time_samples(m, graph));
  const bool has_position = target.params.has("position");
  const RobotAtPoint robot = robot_there(c, m, eq.x, axes, has_position ? target.params.mark("position") : target.mark,
                                         has_position ? target.params.path("position") : node_path(target));
  for (const auto& note : robot.notes) add_note(out.notes, note);
  m.Linv = robot.inverse_task_inertia;
  m.Drobot = robot.task_damping;
  m.arm = robot.arm;
  m.Kenv = AxisMatrix::Zero(n, n);
  m.Denv = AxisMatrix::Zero(n, n);
  out.op.tool_position = eq.x;
  out.op.joint_positions = robot.q;
  out.op.contact_force = AxisVector::Zero(n);
  out.op.normal = AxisVector::Zero(n);
  out.op.penetration = 0.0;
  out.op.inverse_task_inertia = m.Linv;
  out.force_loop_axis.assign(static_cast<std::size_t>(n), false);
  out.loop = loop_matrices(m, graph, axes);
  return out;
}

// The case's header, checked: a modelled robot type; a rotated task frame noted.
LinearizedCase case_header(const sim::ScenarioCase& c) {
  const Graph& graph = *c.graph;
  LinearizedCase out;
  out.source = c.source;
  out.case_name = c.name;
  out.axis_names = graph.axis_names();
  out.control_period = c.control_period;
  if (!robot_modelled(c)) {
    fail(file_mark(c.source), "robot.type",
         fmt::format("the stability analysis models the planar_2link and urdf robots, found '{}'", c.robot.type));
  }
  // a disc tool: its contact is modelled at the tool point; a ball: its centre against the grown
  // objects, as simulated (docs/analysis.md, "What is modelled")
  if (c.robot.tool.kind == sim::ToolKind::kSphere) {
    out.notes.push_back(
        "the ball tool is modelled as the simulator has it, its centre against the objects grown by its radius; "
        "the moment of its friction about the centre is not in the model (its axes are translational)");
  } else if (!c.robot.tool.point()) {
    out.notes.push_back(
        "the disc tool is modelled as its tool point: the contact's stiffness K along the normal, as a pad "
        "pressed flat feels it; its tilt stiffness and moment are not in the model (its axes are translational), "
        "and a pad touching with its rim only is softer than K");
  }
  // a rotated task frame: the loop model is on the task axes (positions, the contact normal, the
  // arm's inertia and damping); the objects and the arm's pose are found in the world
  const TaskFrame& frame = graph.task_frame();
  if (frame.rotated) {
    out.notes.push_back(
        fmt::format("the model is on the graph's task frame ({}): the operating point, the contact "
                    "normal and the arm's inertia and damping are on the task axes",
                    frame.description));
  }
  return out;
}

// The sensor the controller reads (the force sensor, or the wrist's through `sensor:`) and its
// conditioning into the model, noted; returns the sensor's dead time in control periods.
int add_sensor(const sim::ScenarioCase& c, LoopModel& m, LinearizedCase& out) {
  const SensorChain chain = sensor_chain(c);
  m.sensor_tau = chain.sensor_tau;
  m.sensor_alpha = m.sensor_tau > 0.0 ? -std::expm1(-c.control_period / m.sensor_tau) : 1.0;
  m.conditioning_tau = chain.conditioning_tau;
  m.conditioning_alpha = chain.conditioning_alpha;
  m.sensor_tool_mass = chain.tool_mass;
  m.sample_at_instant = c.force_sensor.sample == sim::ForceSampling::kControlInstant;  // the wrist's too
  out.sensor_time_constant = m.sensor_tau;
  out.notes.insert(out.notes.end(), chain.notes.begin(), chain.notes.end());
  const bool noise =
      chain.wrist ? c.wrist->noise_std > 0.0 || c.wrist->moment_noise_std > 0.0 : c.force_sensor.noise_std > 0.0;
  if (noise) out.notes.push_back("sensor noise is ignored (it does not move the poles)");
  if (!c.events.empty()) out.notes.push_back("events are ignored: the objects present at t = 0 are the environment");
  return chain.dead_time_samples;
}

// The contact model is a plane spring on a world-aligned face: each shape says when it has none (ShapeType::unmodelled).
void check_objects_modelled(const sim::ScenarioCase& c) {
  for (const sim::ObjectSpec& o : c.objects) {
    if (!o.present) continue;
    if (const char* shape = sim::shape_type(o).unmodelled(o)) {
      fail(o.mark.line > 0 ? o.mark : file_mark(c.source), "environment.objects." + o.name,
           fmt::format("the stability analysis models planes and boxes aligned with the world axes; '{}' is {}", o.name,
                       shape));
    }
  }
}

// Which world axes (x, y, z) are task axes.
std::vector<bool> world_axes_in_task(const std::vector<std::string>& axes) {
  std::vector<bool> world_in_task(3, false);
  for (const auto& a : axes)
    if (world_component(a) >= 0) world_in_task[static_cast<std::size_t>(world_component(a))] = true;
  return world_in_task;
}

// The source held at the chosen point (--at); its own note about where it rests no longer holds.
void hold_source(const sim::ScenarioCase& c, LoopModel& m, const AnalysisPoint& at) {
  const GraphNode& target = c.graph->nodes()[static_cast<std::size_t>(m.target_graph_index)];
  if (auto held = source_at(c, m.target_graph_index, at)) {
    m.X0 = held->position;
    const std::string own = "node " + target.name + ": ";
    std::erase_if(m.notes, [&](const std::string& note) { return note.starts_with(own); });
    m.notes.insert(m.notes.begin(), held->note);
  }
}

// The contact's fixed data while the equilibrium is found: the face, its object, the normal on the
// task axes, the proximity readings there, and where errors about the target are located.
struct ContactSetup {
  const Face& face;
  const sim::ObjectSpec& object;
  AxisVector nt;  // the face's normal on the task axes
  std::vector<double> proximity;
  SourceMark target_mark;
  std::string target_path;
};

// In contact: the forces' models at the point they produce, until they stop changing (a switch
// that turns on at contact, and stays on at the force it regulates to).
Equilibrium settle(const sim::ScenarioCase& c, LoopModel& m, const ContactSetup& s, const ContactSpring& spring) {
  const Graph& graph = *c.graph;
  const GraphNode& target = graph.nodes()[static_cast<std::size_t>(m.target_graph_index)];
  std::optional<Equilibrium> eq = solve_static(m, spring);
  constexpr int kMaxRounds = 8;
  for (int round = 0;; ++round) {
    if (!eq)
      fail(target.mark, nodes_path(graph),
           "the controller has no unique static equilibrium in contact (two force integrals on one axis?)");
    if (!update_force_models(m, eq->force, s.proximity)) break;
    if (round == kMaxRounds) {
      fail(s.target_mark, s.target_path,
           fmt::format("no consistent operating point: the virtual forces' linear models keep changing at the "
                       "equilibrium they produce (contact force {}); a switch that turns itself off there, e.g. a "
                       "desired force below disable_below?",
                       vec_text(eq->force, graph.axis_names(), "N")));
    }
    eq = solve_static(m, spring);
  }
  return *eq;
}

// The normal contact's equilibrium; with a position servo, its stiffness at the tool from the
// arm's pose there, until the pose stops moving.
Equilibrium settle_normal(const sim::ScenarioCase& c, LoopModel& m, const ContactSetup& s, const AxisVector& free_x) {
  const auto& axes = c.graph->axis_names();
  const ContactSpring spring = normal_spring(s.nt, s.face.offset, s.object.contact.stiffness);
  if (!m.servo) return settle(c, m, s, spring);
  std::optional<Equilibrium> eq;
  AxisVector x = free_x;
  for (int round = 0; round < 4; ++round) {
    m.servo->task_stiffness =
        servo_task_stiffness(m.servo->omega, *robot_there(c, m, x, axes, s.target_mark, s.target_path).arm);
    eq = settle(c, m, s, spring);
    if ((eq->x - x).cwiseAbs().maxCoeff() < 1e-12) break;
    x = eq->x;
  }
  return *eq;
}

// With friction: sticking at the anchor of the first contact, or sliding to where mu_k F_n holds;
// `eq` becomes that regime's equilibrium. Returns the regime, noted.
RegimeDecision settle_friction(const sim::ScenarioCase& c, LoopModel& m, const ContactSetup& s,
                               const AxisVector& free_x, const AxisMatrix& tangent, bool has_position, Equilibrium& eq,
                               std::vector<std::string>& notes) {
  const auto& axes = c.graph->axis_names();
  const sim::ContactParams& law = s.object.contact;
  RegimeDecision regime = decide_regime(law, s.nt, tangent, eq.force);
  if (law.frictionless()) return regime;
  // a fixed target is approached straight from the start; a path's anchor is dragged along it
  const auto first =
      has_position ? approach_contact(tool_position_at_reset(c, axes), free_x, s.nt, s.face.offset) : std::nullopt;
  const AxisVector anchor = first ? *first : AxisVector(eq.x + (s.face.offset - s.nt.dot(eq.x)) * s.nt);
  eq = settle(c, m, s, sticking_spring(law, s.nt, s.face.offset, tangent, anchor));
  regime = decide_regime(law, s.nt, tangent, eq.force);
  if (regime.regime == ContactRegime::kSliding)
    eq = settle(c, m, s, sliding_spring(law, s.nt, s.face.offset, regime.direction));
  add_note(notes, regime_note(s.object.name, law, regime, first.has_value()));
  return regime;
}

// The operating point must really be in contact, on the face (within its edges); returns the
// penetration depth, m.
double check_on_face(const sim::ScenarioCase& c, const ContactSetup& s, const Equilibrium& eq) {
  const auto& axes = c.graph->axis_names();
  const sim::ObjectSpec& object = s.object;
  const Eigen::Vector3d p = world_point(c.graph->task_frame(), eq.x, axes);
  const double depth = s.face.offset - s.face.normal.dot(p);
  if (!(depth > 0.0)) {
    fail(s.target_mark, s.target_path,
         fmt::format("no contact at the operating point: the equilibrium with the force integral on is at {} with "
                     "contact force {}, off the surface of '{}' (a desired force that pulls?)",
                     vec_text(eq.x, axes, "m"), vec_text(eq.force, axes, "N"), object.name));
  }
  if (!sim::shape_type(object).within_face(object, s.face.axis, p)) {
    fail(s.target_mark, s.target_path,
         fmt::format("no contact at the operating point: the equilibrium {} lies beyond the edge of '{}'",
                     vec_text(eq.x, axes, "m"), object.name));
  }
  return depth;
}

// A position servo at the operating point: the terms the model freezes, and where the command
// rests, noted.
void add_servo_operating_point(const LoopModel& m, const Equilibrium& eq, const AxisVector& nt,
                               const std::vector<std::string>& axes, LinearizedCase& out) {
  // the servo's terms the model freezes: M(q)'s and J's change with q, of relative size
  // |q_c - q| = |(w^2 M)^-1 J^T F| per radian
  const ArmModel& arm = *m.arm;
  const double lag =
      (arm.M.inverse() * arm.J.transpose() * eq.force).cwiseAbs().maxCoeff() / (m.servo->omega * m.servo->omega);
  add_note(out.notes,
           fmt::format("the servo's and the command's M(q) and J are frozen at the operating pose: their change "
                       "over q_c - q (at most {:.3g} rad here), the contact force's geometric torque and the "
                       "Coriolis terms (zero at rest) are left out",
                       lag));
  out.op.command_position = reference_at(m, eq);
  out.op.servo_stiffness = m.servo->task_stiffness;
  add_note(
      out.notes,
      fmt::format(
          "the command q_c rests where its reference is, x_c = {}; the servo's stiffness at the tool, "
          "K_s = w^2 (J M^-1 J^T)^-1 ({:.6g} N/m along the normal, 1 / n^T K_s^-1 n), holds the contact force with the tool {:.4g} mm "
          "above x_c",
          vec_text(out.op.command_position, axes, "m"), 1.0 / nt.dot(m.servo->task_stiffness.inverse() * nt),
          1e3 * nt.dot(eq.x - out.op.command_position)));
}

// Which axes carry the sensed force back: where the contact is stiff (the normal; sticking: the
// surface too), with a force that reads it.
std::vector<bool> force_loop_axes(const LoopModel& m, int n) {
  std::vector<bool> loop_axis(static_cast<std::size_t>(n), false);
  const AxisMatrix gain = m.sensor_gain.size() ? m.sensor_gain : AxisMatrix(AxisMatrix::Identity(n, n));
  for (int a = 0; a < n; ++a) {
    bool sensed = false;
    for (const LinearNode& v : m.nodes) {
      for (const ForceSlot& f : v.forces) {
        const ForceLinearModel& fm = f.model;
        sensed = sensed || (fm.Ds * gain).col(a).cwiseAbs().sum() > 0.0 ||
                 (fm.states() && (fm.C * fm.Bs * gain).col(a).cwiseAbs().sum() > 0.0);
      }
    }
    // (a normal rotated into the task frame has round-off ~1e-17 on the axes it is orthogonal to)
    loop_axis[static_cast<std::size_t>(a)] =
        sensed && m.Kenv.row(a).cwiseAbs().maxCoeff() > 1e-12 * m.Kenv.cwiseAbs().maxCoeff();
  }
  return loop_axis;
}

}  // namespace

LinearizedCase linearize(const sim::ScenarioCase& c, const AnalysisPoint& at) {
  const Graph& graph = *c.graph;
  LinearizedCase out = case_header(c);
  const auto& axes = out.axis_names;
  const int n = graph.axes();
  LoopModel m = read_loop_model(graph, c.control_period);
  m.substeps = c.physics_substeps;
  add_servo(c, m, out.notes);
  const int sensor_samples = add_sensor(c, m, out);
  check_objects_modelled(c);
  const std::vector<bool> world_in_task = world_axes_in_task(axes);
  // 0. the source held at the chosen point (--at)
  hold_source(c, m, at);

  // 1. where the controller rests without contact; 2. the object and face it presses there
  // a target's position; a trajectory (analysed at rest at its last waypoint) has none: the node
  const GraphNode& target = graph.nodes()[static_cast<std::size_t>(m.target_graph_index)];
  const bool has_position = target.params.has("position");
  auto free_eq = solve_static(m, std::nullopt);
  if (!free_eq) {
    fail(
        target.mark, nodes_path(graph),
        "the controller has no unique static equilibrium (a virtual layer or the impedance has zero stiffness on some axis)");
  }
  const TaskFrame& frame = graph.task_frame();
  // the objects as the tool's contact point meets them (a ball's centre: grown by its radius)
  const std::vector<sim::ObjectSpec> objects = sim::objects_for_tool(c.objects, c.robot.tool);
  std::optional<Face> face = face_containing(objects, world_point(frame, free_eq->x, axes), world_in_task);
  if (!face) return linearize_free_space(c, std::move(m), *free_eq, std::move(out));
  const sim::ObjectSpec& object = objects[static_cast<std::size_t>(face->object)];
  const sim::ShapeType& shape = sim::shape_type(object);
  const bool round = !shape.face_alignment(object, face->normal);  // a sphere's or a cylinder's tangent plane
  const auto setup = [&] {
    return ContactSetup{*face,
                        object,
                        frame.to_task(normal_on_axes(*face, axes)),
                        proximity_in_contact(c.proximity, *face),
                        has_position ? target.params.mark("position") : target.mark,
                        has_position ? target.params.path("position") : node_path(target)};
  };

  // 3. in contact: the equilibrium on the normal spring (a round object's plane: the one tangent
  // where the tool comes to rest, settled again on each until it stops turning), then with friction
  Equilibrium eq = settle_normal(c, m, setup(), free_eq->x);
  for (int turn = 0; round && turn < kMaxTangentTurns; ++turn) {
    const auto there = shape.aligned_face(object, world_point(frame, eq.x, axes), world_in_task);
    if (!there || (there->normal - face->normal).norm() < kTangentTurned) break;
    face->normal = there->normal;
    face->offset = there->offset;
    eq = settle_normal(c, m, setup(), free_eq->x);
  }
  const ContactSetup s = setup();
  const AxisVector& nt = s.nt;
  if (round) {
    add_note(out.notes,
             fmt::format("'{}' is round: its contact is the plane tangent to it where the tool presses (normal {}); "
                         "the surface's curvature, which turns the contact force as the tool slides (a tangential "
                         "stiffness of about -|F|/R for radius R), is not in the model",
                         object.name, vec_text(nt, axes, "")));
  }
  const sim::ContactParams& law = object.contact;
  const AxisMatrix tangent = tangent_projector(nt, axes);
  const RegimeDecision regime = settle_friction(c, m, s, free_eq->x, tangent, has_position, eq, out.notes);
  add_model_notes(out.notes, m, graph);

  // 4. the operating point must really be in contact, on the face
  const double depth = check_on_face(c, s, eq);
  out.dead_time = c.control_period * (sensor_samples + force_dead_time_samples(m, graph));

  // 5. the robot at the operating point
  const RobotAtPoint robot = robot_there(c, m, eq.x, axes, s.target_mark, s.target_path);  // on the task axes
  for (const auto& note : robot.notes) add_note(out.notes, note);
  m.Linv = robot.inverse_task_inertia;
  m.Drobot = robot.task_damping;
  m.arm = robot.arm;
  m.sensor_gain = sensor_gain(c, robot, eq.force, out.notes);
  const ContactMatrices env = contact_matrices(law, regime.regime, nt, tangent, regime.direction);
  m.Kenv = env.K;
  m.Denv = env.D;

  out.op.tool_position = eq.x;
  out.op.joint_positions = robot.q;
  out.op.contact_force = eq.force;
  out.op.object = object.name;
  out.op.normal = nt;
  out.op.penetration = depth;
  out.op.regime = regime.regime;
  out.op.tangential_force = regime.tangential_force;
  out.op.friction_limit = regime.limit;
  out.op.inverse_task_inertia = m.Linv;
  if (m.servo) add_servo_operating_point(m, eq, nt, axes, out);
  out.force_loop_axis = force_loop_axes(m, n);

  // 6. the loop matrices
  out.loop = loop_matrices(m, graph, axes);
  return out;
}

}  // namespace mvdc::analysis
