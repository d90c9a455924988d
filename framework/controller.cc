#include "framework/controller.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace mvdc {

namespace {

std::span<double> slice(std::vector<double>& pool, std::size_t offset, std::size_t size) {
  return std::span<double>(pool.data() + offset, size);
}

}  // namespace

Controller::Controller(std::shared_ptr<const Graph> graph, int joints)
    : graph_(graph ? std::move(graph) : throw std::invalid_argument("Controller needs a graph")),
      state_(*graph_, joints > 0 && joints <= kMaxJoints
                          ? joints
                          : throw std::invalid_argument(fmt::format("joint count {} is outside 1..{}", joints, kMaxJoints))) {}

bool Controller::check_robot(const RobotState& robot) const {
  const int axes = graph_->axes();
  const int joints = state_.joints;
  if (robot.q.size() != joints || robot.dq.size() != joints || robot.x.size() != axes ||
      robot.dx.size() != axes || robot.J.rows() != axes || robot.J.cols() != joints) {
    return false;
  }
  return robot.q.allFinite() && robot.dq.allFinite() && robot.x.allFinite() && robot.dx.allFinite() &&
         robot.J.allFinite();
}

void Controller::gather_tool(const RobotState& robot) {
  const auto& nodes = graph_->nodes();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& node = nodes[i];
    for (int a = 0; a < node.axes(); ++a) {
      const int g = node.axis_index[static_cast<std::size_t>(a)];
      state_.tool_position[i][a] = robot.x[g];
      state_.tool_velocity[i][a] = robot.dx[g];
      state_.jacobian[i].row(a) = robot.J.row(g);
    }
  }
}

void Controller::reset(const RobotState& robot) {
  if (!check_robot(robot)) {
    throw std::invalid_argument(fmt::format(
        "robot state does not match the controller: expected {} joints and {} task axes with finite values, "
        "found q {}, dq {}, x {}, dx {}, J {}x{}",
        state_.joints, graph_->axes(), robot.q.size(), robot.dq.size(), robot.x.size(), robot.dx.size(),
        robot.J.rows(), robot.J.cols()));
  }
  gather_tool(robot);
  const auto& nodes = graph_->nodes();
  std::size_t k = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& node = nodes[i];
    const NodeMotion* reference = node.reference >= 0 ? &state_.motion[static_cast<std::size_t>(node.reference)] : nullptr;
    ResetContext context{robot, state_.tool_position[i], reference};
    node.impl->reset(context, state_.motion[i], slice(state_.pool, node.state_offset, node.state_size));
    state_.force_sum[i].setZero();
    for (const GraphForce& force : node.forces) {
      force.impl->reset(slice(state_.pool, force.state_offset, force.state_size));
      state_.force_value[k++].setZero();
    }
  }
  state_.output.task_force.setZero();
  state_.output.torque.setZero();
  state_.output.faults = kFaultNone;
  state_.steps = 0;
  update_observables();
}

void Controller::advance_virtual(const RobotState& robot, const SensorSignals& sensors, double dt) {
  const auto& nodes = graph_->nodes();
  // stage 1: every virtual force into its own buffer (each sees the motion at the period start)
  std::size_t k = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& node = nodes[i];
    for (int a = 0; a < node.axes(); ++a) state_.sensed_force[i][a] = sensors.force[node.axis_index[static_cast<std::size_t>(a)]];
    const NodeMotion* reference = node.reference >= 0 ? &state_.motion[static_cast<std::size_t>(node.reference)] : nullptr;
    state_.force_sum[i].setZero();
    for (const GraphForce& force : node.forces) {
      AxisVector& value = state_.force_value[k++];
      ForceContext context{robot, sensors, state_.sensed_force[i], state_.motion[i], reference, dt};
      force.impl->compute(context, slice(state_.pool, force.state_offset, force.state_size), value);
      if (!value.allFinite()) {
        state_.output.faults |= kFaultNonFiniteState;
        value.setZero();
      }
      state_.force_sum[i] += value;
    }
  }
  // stage 2: nodes advance in evaluation order (a reference before the nodes that follow it)
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& node = nodes[i];
    if (node.role == NodeRole::kCommand) continue;
    const NodeMotion* reference = node.reference >= 0 ? &state_.motion[static_cast<std::size_t>(node.reference)] : nullptr;
    node.impl->advance(reference, state_.force_sum[i], dt, state_.motion[i],
                       slice(state_.pool, node.state_offset, node.state_size));
    NodeMotion& m = state_.motion[i];
    if (!m.x.allFinite() || !m.dx.allFinite() || !m.ddx.allFinite()) state_.output.faults |= kFaultNonFiniteState;
  }
}

void Controller::compute_command(const RobotState& robot, double dt) {
  const auto& nodes = graph_->nodes();
  state_.output.task_force.setZero();
  state_.output.torque.setZero();
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& node = nodes[i];
    if (node.role != NodeRole::kCommand) continue;
    const NodeMotion& reference = state_.motion[static_cast<std::size_t>(node.reference)];
    CommandContext context{robot, reference, state_.tool_position[i], state_.tool_velocity[i], state_.jacobian[i], dt};
    state_.node_task_force.setZero(node.axes());
    JointVector torque = JointVector::Zero(state_.joints);
    node.impl->command(context, slice(state_.pool, node.state_offset, node.state_size), state_.node_task_force, torque);
    for (int a = 0; a < node.axes(); ++a) {
      state_.output.task_force[node.axis_index[static_cast<std::size_t>(a)]] += state_.node_task_force[a];
    }
    state_.output.torque += torque;
  }
  if (!state_.output.torque.allFinite() || !state_.output.task_force.allFinite()) {
    state_.output.faults |= kFaultNonFiniteCommand;
    state_.output.torque.setZero();
    state_.output.task_force.setZero();
  }
}

void Controller::update_observables() {
  for (const GraphNode& node : graph_->nodes()) {
    for (const GraphForce& force : node.forces) {
      if (force.observable_names.empty()) continue;
      force.impl->observe(std::span<const double>(state_.pool.data() + force.state_offset, force.state_size),
                          std::span<double>(state_.observables.data() + force.observable_offset, force.observable_names.size()));
    }
  }
}

const ControlOutput& Controller::step(const RobotState& robot, const SensorSignals& sensors, double dt) {
  ControlOutput& out = state_.output;
  out.faults = kFaultNone;
  if (!check_robot(robot)) {
    out.faults |= kFaultBadRobotState;
    out.task_force.setZero();
    out.torque.setZero();
    return out;
  }
  gather_tool(robot);
  // the number of control periods in dt (a missed cycle counts twice)
  const double period = graph_->control_period();
  const double ratio = dt / period;
  const double periods = std::round(ratio);
  const bool period_ok = std::isfinite(ratio) && periods >= 1.0 && std::abs(ratio - periods) <= 1e-6 * periods;
  const bool force_ok = sensors.force.size() == graph_->axes() && sensors.force.allFinite();
  if (!period_ok) out.faults |= kFaultBadPeriod;
  if (!force_ok) out.faults |= kFaultBadForceSignal;
  if (period_ok && force_ok) {
    const long count = static_cast<long>(periods);
    for (long s = 0; s < count; ++s) advance_virtual(robot, sensors, period);
    state_.steps += static_cast<std::uint64_t>(count);
  }
  // with bad inputs the virtual objects hold and the command nodes keep following them
  compute_command(robot, period);
  update_observables();
  return out;
}

}  // namespace mvdc
