#include "framework/controller.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <fmt/format.h>

#include "framework/axis_kernels.h"
#include "framework/config_node.h"
#include "framework/execution_plan.h"

namespace mvdc {

namespace {

std::span<double> slice(std::vector<double>& pool, std::size_t offset, std::size_t size) {
  return std::span<double>(pool.data() + offset, size);
}

}  // namespace

namespace {
// Checks the graph's per-joint limits against the robot's joint count before any state exists.
int checked_joints(const Graph& graph, int joints) {
  if (joints <= 0 || joints > kMaxJoints) {
    throw std::invalid_argument(fmt::format("joint count {} is outside 1..{}", joints, kMaxJoints));
  }
  const auto& limit = graph.safety().max_torque;
  if (limit.size() > 1 && static_cast<int>(limit.size()) != joints) {
    throw ConfigError(
        {Diagnostic{graph.safety().max_torque_mark, "safety.max_torque",
                    fmt::format("{} values for a robot with {} joints (give one per joint, or one for all)",
                                limit.size(), joints)}});
  }
  return joints;
}
}  // namespace

Controller::Controller(std::shared_ptr<const Graph> graph, int joints)
    : graph_(graph ? std::move(graph) : throw std::invalid_argument("Controller needs a graph")),
      state_(*graph_, checked_joints(*graph_, joints)), plan_(std::make_shared<const ExecutionPlan>(*graph_, state_)) {
  // a graph whose command node commands joint positions: the output carries them (sized here;
  // a torque graph keeps them empty), and that node is the only command node
  int commands = 0;
  const GraphNode* position = nullptr;
  for (const GraphNode& node : graph_->nodes()) {
    if (node.role != NodeRole::kCommand) continue;
    ++commands;
    if (node.impl->commands_joint_positions()) position = &node;
  }
  if (position && commands > 1) {
    throw ConfigError(
        {Diagnostic{position->mark, "nodes." + position->name,
                    fmt::format("commands joint positions: it must be the graph's only command node, the graph has {}",
                                commands)}});
  }
  if (position) {
    state_.output.joint_position.setZero(joints);
    state_.output.joint_velocity.setZero(joints);
  }
}

bool Controller::check_robot(const RobotState& robot) const {
  const int axes = graph_->axes();
  const int joints = state_.joints;
  if (robot.q.size() != joints || robot.dq.size() != joints || robot.x.size() != axes || robot.dx.size() != axes ||
      robot.J.rows() != axes || robot.J.cols() != joints) {
    return false;
  }
  if (robot.has_orientation && (robot.J_angular.cols() != joints || !robot.J_angular.allFinite() ||
                                !robot.orientation.coeffs().allFinite() || !robot.angular_velocity.allFinite())) {
    return false;
  }
  return kernels::all_finite(robot.q) && kernels::all_finite(robot.dq) && kernels::all_finite_axes(robot.x, robot.dx) &&
         kernels::all_finite(robot.J);
}

// A node on the graph's axes reads `robot` itself (tool_position() and friends); the others get
// copies of their rows.
void Controller::gather_tool(const RobotState& robot) {
  if (plan_->all_on_graph_axes()) return;
  const auto& nodes = graph_->nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& node = nodes[i];
    if (state_.on_graph_axes[i]) continue;
    // every node's limits read the tool position; only command nodes read its velocity and Jacobian
    const bool command = node.role == NodeRole::kCommand;
    for (int a = 0; a < node.axes(); ++a) {
      const int g = node.axis_index[static_cast<std::size_t>(a)];
      state_.tool_position[i][a] = robot.x[g];
      if (!command) continue;
      state_.tool_velocity[i][a] = robot.dx[g];
      state_.jacobian[i].row(a) = robot.J.row(g);
    }
  }
}

// With a task frame (Graph::task_frame): the robot's task quantities rotated into it, in the
// preallocated GraphState::task_robot (no allocation); the joint state and the orientation data are
// copied unchanged (frame-free or world). Without one: `robot` itself, untouched.
const RobotState& Controller::in_task_frame(const RobotState& robot) {
  const TaskFrame& frame = graph_->task_frame();
  if (!frame.rotated) return robot;
  const auto st = frame.on_axes.transpose();  // v_task = S^T v_world
  RobotState& task = state_.task_robot;
  task = robot;
  task.x.noalias() = st * robot.x;
  task.dx.noalias() = st * robot.dx;
  task.J.noalias() = st * robot.J;
  const Eigen::Index axes = frame.on_axes.rows();
  if (robot.has_task_inertia && robot.task_inertia.rows() == axes && robot.task_inertia.cols() == axes)
    task.task_inertia = st * robot.task_inertia * frame.on_axes;  // S^T Lambda S
  return task;
}

// With a task frame: ControlOutput::task_force back to the world (the torque J^T F is the same in
// either frame).
void Controller::command_to_world() {
  const TaskFrame& frame = graph_->task_frame();
  if (!frame.rotated) return;
  ControlOutput& out = state_.output;
  out.task_force = frame.on_axes * out.task_force;  // evaluated into a fixed-capacity temporary
}

void Controller::reset(const RobotState& robot) {
  if (!check_robot(robot)) {
    throw std::invalid_argument(fmt::format(
        "robot state does not match the controller: expected {} joints and {} task axes with finite values, "
        "found q {}, dq {}, x {}, dx {}, J {}x{}",
        state_.joints, graph_->axes(), robot.q.size(), robot.dq.size(), robot.x.size(), robot.dx.size(), robot.J.rows(),
        robot.J.cols()));
  }
  if (graph_->has_sensor() && !robot.has_orientation) {
    throw std::invalid_argument(
        "the graph's `sensor:` section needs the tool orientation, and the robot state has none "
        "(set RobotState::has_orientation and RobotState::orientation)");
  }
  const RobotState& task_robot = in_task_frame(robot);
  gather_tool(task_robot);
  const auto& nodes = graph_->nodes();
  std::size_t k = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& node = nodes[i];
    const NodeMotion* reference =
        node.reference >= 0 ? &state_.motion[static_cast<std::size_t>(node.reference)] : nullptr;
    ResetContext context{task_robot, tool_position(i, task_robot), reference};
    node.impl->reset(context, state_.motion[i], slice(state_.pool, node.state_offset, node.state_size));
    if (reference) state_.motion[i].follow_orientation(*reference);  // as ExecutionPlan::advance carries it
    state_.force_sum[i].setZero();
    for (const GraphForce& force : node.forces) {
      force.impl->reset(slice(state_.pool, force.state_offset, force.state_size));
      state_.force_value[k++].setZero();
    }
  }
  state_.output.task_force.setZero();
  state_.output.torque.setZero();
  if (state_.output.position_command()) {  // at the robot, at rest
    state_.output.joint_position = robot.q;
    state_.output.joint_velocity.setZero();
  }
  state_.output.faults = kFaultNone;
  state_.output.limits = kLimitNone;
  state_.last_torque.setZero();
  state_.force_age = 0;
  state_.last_force_sample = 0;
  state_.undelivered_steps = 0;
  state_.command_undelivered = false;
  state_.contact_cap.reset();
  state_.wrong_sign.reset();
  state_.singularity.reset(robot);
  state_.steps = 0;
  state_.world_force.setZero(graph_->axes());
  if (graph_->has_sensor()) state_.conditioner.reset();
  for (GraphState::InputSlot& slot : state_.inputs) slot.pending = false;
  state_.inputs_pending = false;
  state_.inputs_rejected = 0;
  state_.input_rejected_since_step = false;
  state_.phase.transitions = 0;
  if (!graph_->phases().empty()) enter_phase(0, task_robot);
  update_observables();
}

InputId Controller::input_id(std::string_view name) const {
  const int index = graph_->find_input(name);
  if (index >= 0) return InputId{index};
  std::vector<std::string> names;
  for (const GraphInput& input : graph_->inputs()) names.push_back(input.name);
  throw std::invalid_argument(fmt::format("the graph has no input '{}'{} (its inputs: {})", name,
                                          did_you_mean(name, names), names.empty() ? "none" : join_names(names)));
}

bool Controller::set_input(InputId id, std::span<const double> values, double ramp_time) {
  const auto& inputs = graph_->inputs();
  if (id.index < 0 || static_cast<std::size_t>(id.index) >= inputs.size()) return false;
  const GraphInput& input = inputs[static_cast<std::size_t>(id.index)];
  GraphState::InputSlot& slot = state_.inputs[static_cast<std::size_t>(id.index)];
  // a refused value changes nothing; the next step reports it (kLimitInputRejected)
  auto refuse = [&] {
    ++state_.inputs_rejected;
    state_.input_rejected_since_step = true;
    return false;
  };
  if (values.size() != static_cast<std::size_t>(slot.size)) return refuse();
  for (double v : values) {
    if (!std::isfinite(v) || !within_bound(v, input.decl.bound)) return refuse();
  }
  // a ramp longer than 2^53 periods has no exact period count (and would overflow lround)
  const double ramp_periods = ramp_time / graph_->control_period();
  if (!std::isfinite(ramp_time) || ramp_time < 0.0 || ramp_periods > 9007199254740992.0 ||
      (ramp_time > 0.0 && !input.decl.rampable))
    return refuse();
  double* target = state_.input_values.data() + slot.offset + slot.size;
  std::copy(values.begin(), values.end(), target);
  slot.ramp_periods = std::max(1L, std::lround(ramp_periods));
  slot.ramp_done = 0;  // the ramp's start is read from the owner when it begins (apply_inputs)
  slot.pending = true;
  state_.inputs_pending = true;
  return true;
}

void Controller::apply_inputs() {
  if (!state_.inputs_pending) return;
  state_.inputs_pending = false;
  const auto& inputs = graph_->inputs();
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    GraphState::InputSlot& slot = state_.inputs[i];
    if (!slot.pending) continue;
    const GraphInput& input = inputs[i];
    const GraphNode& node = graph_->nodes()[static_cast<std::size_t>(input.node)];
    const GraphForce* force = input.force < 0 ? nullptr : &node.forces[static_cast<std::size_t>(input.force)];
    const std::span<double> owner_state = force ? slice(state_.pool, force->state_offset, force->state_size)
                                                : slice(state_.pool, node.state_offset, node.state_size);
    const auto size = static_cast<std::size_t>(slot.size);
    const std::span<double> start(state_.input_values.data() + slot.offset, size);
    const std::span<const double> target(state_.input_values.data() + slot.offset + size, size);
    const std::span<double> value(state_.input_scratch.data(), size);
    try {
      // a ramp starts from the owner's value at its first period (where an earlier ramp got to)
      if (slot.ramp_done == 0 && slot.ramp_periods > 1) {
        if (force) force->impl->read_input(input.index, owner_state, start);
        else node.impl->read_input(input.index, owner_state, start);
      }
      ++slot.ramp_done;
      if (slot.ramp_done >= slot.ramp_periods) {
        std::copy(target.begin(), target.end(), value.begin());
        slot.pending = false;
      } else {
        const double s = static_cast<double>(slot.ramp_done) / static_cast<double>(slot.ramp_periods);
        for (std::size_t k = 0; k < size; ++k) value[k] = start[k] + s * (target[k] - start[k]);
      }
      if (force) force->impl->write_input(input.index, value, owner_state);
      else node.impl->write_input(input.index, value, state_.motion[static_cast<std::size_t>(input.node)], owner_state);
      if (slot.pending) state_.inputs_pending = true;  // a ramp goes on next period
    } catch (...) {
      // a plugin that throws: the input is dropped (no exception leaves the step)
      slot.pending = false;
      state_.output.faults |= kFaultPluginError;
    }
  }
}

void Controller::advance_virtual(const RobotState& robot, const SensorSignals& sensors, double dt) {
  // stage 0: the run-time inputs handed over since the last period (and ramps in progress)
  apply_inputs();
  // stages 1 and 2: the virtual forces, then the nodes in evaluation order (framework/execution_plan.h)
  plan_->advance(state_, robot, sensors, dt);
}

void Controller::compute_command(const RobotState& robot, double dt, bool held) {
  ControlOutput& out = state_.output;
  if (!out.position_command()) {
    plan_->command(state_, robot, dt, held);  // with the finiteness check and the torque limits
    return;
  }
  // a position graph: its one command node, through joint_command (the torque stays 0)
  out.task_force.setZero();
  out.torque.setZero();
  const auto& nodes = graph_->nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& node = nodes[i];
    if (node.role != NodeRole::kCommand) continue;
    const NodeMotion* reference = &state_.motion[static_cast<std::size_t>(node.reference)];
    if (held) reference = &ExecutionPlan::held(state_, *reference);  // virtual objects hold
    CommandContext context{robot, *reference, tool_position(i, robot), tool_velocity(i, robot), jacobian(i, robot), dt};
    joint_command(node, context, slice(state_.pool, node.state_offset, node.state_size));
  }
}

// The position command node of a position graph (the only command node): joint position and
// velocity, fixed-capacity temporaries, so no allocation. A non-finite command or a node that
// throws holds the last joint position at rest (kFaultNonFiniteCommand, kFaultPluginError).
void Controller::joint_command(const GraphNode& node, const CommandContext& context, std::span<double> node_state) {
  ControlOutput& out = state_.output;
  JointVector position = JointVector::Zero(state_.joints), velocity = JointVector::Zero(state_.joints);
  unsigned acted = kNodeLimitNone;
  try {
    acted = node.impl->joint_command(context, node_state, position, velocity);
  } catch (...) {
    out.faults |= kFaultPluginError;
    out.joint_velocity.setZero();
    return;
  }
  if (!position.allFinite() || !velocity.allFinite()) {
    out.faults |= kFaultNonFiniteCommand;
    out.joint_velocity.setZero();
    return;
  }
  if (acted & kNodeLimitJointPosition) out.limits |= kLimitJointPosition;
  if (acted & kNodeLimitJointSpeed) out.limits |= kLimitJointSpeed;
  out.joint_position = position;
  out.joint_velocity = velocity;
}

// A torque command the robot does not deliver: the tool and the references at rest while the
// commanded force (world frame, N) exceeds the sensed environment force it would balance at rest
// (F_cmd = -F_ext) by more than kUndeliveredForce, for kUndeliveredPeriods steps in a row. Latched until reset(): zero
// torque, as for a non-finite command (the robot keeps compensating its gravity). A step whose
// force (or period) is not valid cannot be judged and restarts the count.
void Controller::check_delivery(const RobotState& robot, bool force_valid) {
  ControlOutput& out = state_.output;
  if (out.position_command()) return;
  if (!state_.command_undelivered) {
    // a stretched spring at rest: the tool and every command node's reference still
    bool still = robot.dx.norm() < kUndeliveredStillSpeed;
    for (const GraphNode& node : graph_->nodes()) {
      if (node.role == NodeRole::kCommand)
        still = still && state_.motion[static_cast<std::size_t>(node.reference)].dx.norm() < kUndeliveredStillSpeed;
    }
    const bool unbalanced =
        force_valid && (out.task_force + state_.world_force).cwiseAbs().maxCoeff() > kUndeliveredForce;
    state_.undelivered_steps = still && unbalanced ? state_.undelivered_steps + 1 : 0;
    state_.command_undelivered = state_.undelivered_steps >= kUndeliveredPeriods;
    if (!state_.command_undelivered) return;
  }
  out.faults |= kFaultCommandNotDelivered;
  out.task_force.setZero();
  out.torque.setZero();
  state_.last_torque.setZero();
}

// The forces' observables: a built-in force's kernel wrote its own in the pass that computed it; the
// others (plugins') are read here. All of them before the first advanced period (after reset).
void Controller::update_observables() { plan_->observe(state_, state_.steps == 0); }

bool Controller::check_force(const SensorSignals& sensors) {
  const SafetyLimits& safety = graph_->safety();
  if (sensors.force.size() != graph_->axes() || !kernels::all_finite_axes(sensors.force)) return false;
  if (safety.max_force > 0.0 && sensors.force.cwiseAbs().maxCoeff() > safety.max_force) return false;
  if (safety.max_force_age > 0) {
    if (sensors.force_sample != state_.last_force_sample || state_.steps == 0) {
      state_.last_force_sample = sensors.force_sample;
      state_.force_age = 0;
    } else if (++state_.force_age >= safety.max_force_age) {
      state_.output.faults |= kFaultStaleForce;
      return false;
    }
  }
  return true;
}

const ControlOutput& Controller::step(const RobotState& robot, const SensorSignals& raw_sensors, double dt) {
  ControlOutput& out = state_.output;
  out.faults = kFaultNone;
  out.limits = kLimitNone;
  if (state_.input_rejected_since_step) {
    out.limits |= kLimitInputRejected;
    state_.input_rejected_since_step = false;
  }
  const bool sensor = graph_->has_sensor();
  if (!check_robot(robot) || (sensor && !robot.has_orientation)) {
    // no trustworthy state to act on: no torque (the robot keeps compensating its gravity)
    out.faults |= kFaultBadRobotState;
    out.task_force.setZero();
    out.torque.setZero();
    out.joint_velocity.setZero();  // a position command holds its last joint position, at rest
    state_.last_torque.setZero();
    return out;
  }
  // the number of control periods in dt (a missed cycle counts twice)
  const double period = graph_->control_period();
  const double ratio = dt / period;
  const double periods = std::round(ratio);
  const bool period_ok = std::isfinite(ratio) && periods >= 1.0 && std::abs(ratio - periods) <= 1e-6 * periods;
  if (!period_ok) out.faults |= kFaultBadPeriod;
  const long count = period_ok ? static_cast<long>(periods) : 0;
  // the force, world frame, graph axes: the conditioned wrist reading, or the signal as given
  bool taring = false, bad_wrench = false;
  if (sensor) {
    const auto result = state_.conditioner.condition(raw_sensors.wrench, robot.orientation, count, state_.world_force);
    taring = result == WrenchConditioner::Result::kTaring;
    bad_wrench = result == WrenchConditioner::Result::kBadInput;
  } else {
    state_.world_force = raw_sensors.force;
  }
  const RobotState& task_robot = in_task_frame(robot);
  // proximity: NaN is no reading, a negative distance is touching
  SensorSignals& sensors = state_.sensors;
  sensors.force = state_.world_force;
  const TaskFrame& frame = graph_->task_frame();
  if (frame.rotated && sensors.force.size() == frame.on_axes.rows())
    sensors.force.noalias() = frame.on_axes.transpose() * state_.world_force;  // into the task frame
  sensors.force_sample = raw_sensors.force_sample;
  sensors.wrench = raw_sensors.wrench;
  for (std::size_t p = 0; p < sensors.proximity.size(); ++p) {
    double d = raw_sensors.proximity[p];
    if (std::isnan(d)) {
      d = std::numeric_limits<double>::infinity();
      out.faults |= kFaultBadProximity;
    } else if (d < 0.0) {
      d = 0.0;
      out.faults |= kFaultBadProximity;
    }
    sensors.proximity[p] = d;
  }
  gather_tool(task_robot);
  // while a tare runs the virtual objects hold (no fault); a non-finite wrist reading is a bad force
  const bool force_ok = !taring && !bad_wrench && check_force(sensors);
  if (!force_ok && !taring && !(out.faults & kFaultStaleForce)) out.faults |= kFaultBadForceSignal;
  const long judged = period_ok && force_ok ? count : 0;  // periods with a valid force
  // safety.max_contact_force and a wrong force sign: latched, judged before the virtual objects move
  const bool capped = cap_contact_force(task_robot, sensors, judged);
  const bool wrong_sign = guard_force_sign(task_robot, sensors, judged);
  if (judged > 0) {
    if (!capped && !wrong_sign)
      for (long s = 0; s < count; ++s) advance_virtual(task_robot, sensors, period);
    state_.steps += static_cast<std::uint64_t>(count);
  }
  // with bad inputs (or a tripped cap) the virtual objects hold and the command nodes follow them at rest
  if (!wrong_sign) compute_command(task_robot, period, judged == 0 || capped);
  command_to_world();
  check_delivery(robot, period_ok && force_ok);
  state_.singularity.apply(robot, graph_->safety().min_manipulability, graph_->safety().max_torque_rate, period, out,
                           state_.last_torque);
  if (!graph_->phases().empty()) update_phases(task_robot, sensors, count);
  update_observables();
  return out;
}

}  // namespace mvdc
