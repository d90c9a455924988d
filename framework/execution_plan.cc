#include "framework/execution_plan.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/axis_kernels.h"

namespace mvdc {

namespace {

double* at(std::vector<double>& pool, std::uint32_t offset) { return pool.data() + offset; }

// the motion of record `reference` (-1: none)
const NodeMotion* reference_of(const GraphState& state, std::int32_t reference) {
  return reference >= 0 ? &state.motion[static_cast<std::size_t>(reference)] : nullptr;
}

}  // namespace

ExecutionPlan::ExecutionPlan(const Graph& graph, const GraphState& state) : graph_(&graph), axes_(graph.axes()) {
  const auto& nodes = graph.nodes();
  const SafetyLimits& safety = graph.safety();
  std::uint32_t value = 0;
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const GraphNode& node = nodes[i];
    NodeStep step{};
    step.impl = node.impl.get();
    step.index = static_cast<std::uint32_t>(i);
    step.reference = node.reference;
    step.state_offset = static_cast<std::uint32_t>(node.state_offset);
    step.state_size = static_cast<std::uint32_t>(node.state_size);
    step.on_graph_axes = state.on_graph_axes[i] != 0;
    step.limits = node.role == NodeRole::kVirtual && safety.limits_virtual_objects();
    all_on_graph_axes_ = all_on_graph_axes_ && step.on_graph_axes;
    const auto* direct = dynamic_cast<const DirectNode*>(node.impl.get());
    step.first_force = static_cast<std::uint32_t>(forces_.size());
    step.forces = static_cast<std::uint32_t>(node.forces.size());
    for (const GraphForce& force : node.forces) {
      const auto* direct_force = dynamic_cast<const DirectForce*>(force.impl.get());
      ForceStep f{};
      f.impl = force.impl.get();
      f.kernel = direct_force ? direct_force->force_kernel(node.axes()) : nullptr;
      f.node = static_cast<std::uint32_t>(i);
      f.state_offset = static_cast<std::uint32_t>(force.state_offset);
      f.state_size = static_cast<std::uint32_t>(force.state_size);
      f.value = value++;
      f.observable_offset = static_cast<std::uint32_t>(force.observable_offset);
      f.observables = static_cast<std::uint32_t>(force.observable_names.size());
      if (!f.kernel) plugin_.push_back(static_cast<std::uint32_t>(forces_.size()));
      if (f.observables > 0) observers_.push_back(static_cast<std::uint32_t>(forces_.size()));
      forces_.push_back(f);
    }
    if (node.role == NodeRole::kCommand) {
      step.command = direct ? direct->command_kernel(node.axes()) : nullptr;
      commanding_.push_back(step);
      continue;
    }
    if (!node.forces.empty()) force_nodes_.push_back(step);
    if (direct && direct->fixed()) continue;  // its motion changes only through its inputs
    step.advance = direct ? direct->advance_kernel(node.axes()) : nullptr;
    advancing_.push_back(step);
  }
  rate_limit_ = safety.max_torque_rate > 0.0;
  for (Eigen::Index j = 0; j < state.max_torque.size(); ++j)
    saturation_ = saturation_ || state.max_torque[j] != std::numeric_limits<double>::infinity();
}

void ExecutionPlan::advance(GraphState& state, const RobotState& robot, const SensorSignals& sensors, double dt) const {
  kernels::with_axis_count(axes_, [&](auto axes) { advance_n<decltype(axes)::value>(state, robot, sensors, dt); });
}

void ExecutionPlan::command(GraphState& state, const RobotState& robot, double dt, bool held) const {
  kernels::with_axis_count(axes_, [&](auto axes) { command_n<decltype(axes)::value>(state, robot, dt, held); });
}

// The plugins' forces, through their virtual compute(): one try block for all of them; a force that
// throws is zero this period and the next one runs (no exception leaves the step).
void ExecutionPlan::plugin_forces(GraphState& state, const RobotState& robot, const SensorSignals& sensors,
                                  double dt) const {
  std::size_t k = 0;
  while (k < plugin_.size()) {
    try {
      for (; k < plugin_.size(); ++k) {
        const ForceStep& f = forces_[plugin_[k]];
        const std::size_t i = f.node;
        const AxisVector& sensed = state.on_graph_axes[i] ? sensors.force : state.sensed_force[i];
        const GraphNode& node = graph_->nodes()[i];
        const NodeMotion* reference = reference_of(state, node.reference);
        ForceContext context{robot, sensors, sensed, state.motion[i], reference, dt};
        f.impl->compute(context, std::span<double>(at(state.pool, f.state_offset), f.state_size),
                        state.force_value[f.value]);
      }
    } catch (...) {
      state.output.faults |= kFaultPluginError;
      state.force_value[forces_[plugin_[k]].value].setZero();
      ++k;
    }
  }
}

template <int N>
void ExecutionPlan::advance_n(GraphState& state, const RobotState& robot, const SensorSignals& sensors,
                              double dt) const {
  ControlOutput& out = state.output;
  // stage 1: every virtual force into its own buffer (each sees the motion at the period start)
  for (const NodeStep& node : force_nodes_) {
    if (node.on_graph_axes) continue;
    const auto& axis_index = graph_->nodes()[node.index].axis_index;
    AxisVector& sensed = state.sensed_force[node.index];
    for (Eigen::Index a = 0; a < sensed.size(); ++a) sensed[a] = sensors.force[axis_index[static_cast<std::size_t>(a)]];
  }
  if (!plugin_.empty()) plugin_forces(state, robot, sensors, dt);
  for (const ForceStep& f : forces_) {
    if (!f.kernel) continue;
    const std::size_t i = f.node;
    const AxisVector& sensed = state.on_graph_axes[i] ? sensors.force : state.sensed_force[i];
    const ForceKernelArgs args{sensed.data(),
                               sensors.proximity.data(),
                               &state.motion[i],
                               dt,
                               at(state.pool, f.state_offset),
                               state.force_value[f.value].data(),
                               f.observables > 0 ? state.observables.data() + f.observable_offset : nullptr};
    f.kernel(*f.impl, args);
  }
  // one pass: each force finite (or zero, kFaultNonFiniteState), summed per node from +0 (0 + v:
  // a -0 force sums to +0)
  for (const NodeStep& node : force_nodes_) {
    double* sum = state.force_sum[node.index].data();
    const ForceStep* f = forces_.data() + node.first_force;
    const auto sum_n = [&](auto axes) {
      constexpr int M = decltype(axes)::value;
      const int n = kernels::count<M>(static_cast<int>(state.force_sum[node.index].size()));
      for (std::uint32_t k = 0; k < node.forces; ++k) {
        AxisVector& value = state.force_value[f[k].value];
        if (!kernels::all_finite(value.data(), n)) {
          out.faults |= kFaultNonFiniteState;
          value.setZero();
        }
        for (int a = 0; a < n; ++a) sum[a] = (k == 0 ? 0.0 : sum[a]) + value[a];
      }
    };
    if (node.on_graph_axes) sum_n(std::integral_constant<int, N>{});
    else sum_n(std::integral_constant<int, Eigen::Dynamic>{});
  }
  // stage 2: nodes advance in evaluation order (a reference before the nodes that follow it)
  const SafetyLimits& safety = graph_->safety();
  for (const NodeStep& node : advancing_) {
    NodeMotion& m = state.motion[node.index];
    const NodeMotion* reference = reference_of(state, node.reference);
    double* node_state = at(state.pool, node.state_offset);
    const AxisVector& tool = node.on_graph_axes ? robot.x : state.tool_position[node.index];
    unsigned acted = kNodeLimitNone;
    if (node.advance) {
      const AdvanceLimits limits{&tool, safety.max_virtual_speed, safety.max_offset};
      const AdvanceKernelArgs args{reference, state.force_sum[node.index].data(), &m, node_state,
                                   node.limits ? &limits : nullptr};
      acted = node.advance(*node.impl, args);
      if (!kernels::all_finite_axes(m.x, m.dx, m.ddx)) out.faults |= kFaultNonFiniteState;
    } else {
      const std::span<double> span(node_state, node.state_size);
      try {
        node.impl->advance(reference, state.force_sum[node.index], dt, m, span);
      } catch (...) {
        out.faults |= kFaultPluginError;
      }
      if (!kernels::all_finite_axes(m.x, m.dx, m.ddx)) out.faults |= kFaultNonFiniteState;
      if (node.limits) {
        const LimitContext context{reference, tool, safety.max_virtual_speed, safety.max_offset};
        acted = node.impl->limit(context, m, span);
      }
    }
    if (acted & kNodeLimitSpeed) out.limits |= kLimitVirtualSpeed;
    if (acted & kNodeLimitOffset) out.limits |= kLimitVirtualOffset;
    // a virtual object on translational axes carries its reference's tool orientation unchanged
    if (reference && reference->has_orientation) m.follow_orientation(*reference);
  }
}

template <int N>
void ExecutionPlan::command_n(GraphState& state, const RobotState& robot, double dt, bool held) const {
  ControlOutput& out = state.output;
  const int joints = state.joints;
  const int axes = kernels::count<N>(axes_);
  // the sum of the command nodes' task forces and torques, from +0: a first node on the graph's
  // axes is added to 0 as it is written (0 + v, the same bits as zero-and-add, without zeroing)
  const bool assign = !commanding_.empty() && commanding_.front().on_graph_axes;
  if (!assign) {
    out.task_force.setZero();
    out.torque.setZero();
  }
  bool first = true;
  for (const NodeStep& node : commanding_) {
    const NodeMotion* reference = &state.motion[static_cast<std::size_t>(node.reference)];
    if (held) reference = &ExecutionPlan::held(state, *reference);
    const std::size_t i = node.index;
    const bool own = node.on_graph_axes;
    const AxisVector& position = own ? robot.x : state.tool_position[i];
    const AxisVector& velocity = own ? robot.dx : state.tool_velocity[i];
    const TaskJacobian& jacobian = own ? robot.J : state.jacobian[i];
    double* node_state = at(state.pool, node.state_offset);
    const int n = own ? axes : static_cast<int>(position.size());
    AxisVector& task_force = state.node_task_force;
    JointVector& torque = state.node_torque;
    task_force.resize(n);  // within its capacity: no allocation
    if (node.command) {
      // a direct kernel writes every entry of both
      const CommandKernelArgs args{&robot, reference,  &position,   &velocity, &jacobian,
                                   dt,     node_state, &task_force, &torque};
      node.command(*node.impl, args);
    } else {
      task_force.setZero();
      torque.setZero();
      try {
        const CommandContext context{robot, *reference, position, velocity, jacobian, dt};
        node.impl->command(context, std::span<double>(node_state, node.state_size), task_force, torque);
      } catch (...) {
        out.faults |= kFaultPluginError;
        task_force.setZero();
        torque.setZero();
      }
    }
    if (first && assign) {
      for (int a = 0; a < n; ++a) out.task_force[a] = 0.0 + task_force[a];
      for (int j = 0; j < joints; ++j) out.torque[j] = 0.0 + torque[j];
    } else if (own) {
      for (int a = 0; a < n; ++a) out.task_force[a] += task_force[a];
      for (int j = 0; j < joints; ++j) out.torque[j] += torque[j];
    } else {
      const auto& axis_index = graph_->nodes()[i].axis_index;
      for (int a = 0; a < n; ++a) out.task_force[axis_index[static_cast<std::size_t>(a)]] += task_force[a];
      for (int j = 0; j < joints; ++j) out.torque[j] += torque[j];
    }
    first = false;
  }
  if (!(kernels::all_finite(out.torque) && kernels::all_finite(out.task_force.data(), axes))) {
    out.faults |= kFaultNonFiniteCommand;
    out.torque.setZero();
    out.task_force.setZero();
  }
  // the torque limits: rate first (real arms reject discontinuities), then saturation
  if (rate_limit_) {
    const double step = graph_->safety().max_torque_rate * dt;
    for (int j = 0; j < joints; ++j) {
      const double lo = state.last_torque[j] - step, hi = state.last_torque[j] + step;
      if (out.torque[j] < lo || out.torque[j] > hi) {
        out.torque[j] = std::clamp(out.torque[j], lo, hi);
        out.limits |= kLimitTorqueRate;
      }
    }
  }
  if (saturation_) {
    for (int j = 0; j < joints; ++j) {
      const double m = state.max_torque[j];
      if (std::abs(out.torque[j]) > m) {
        out.torque[j] = std::clamp(out.torque[j], -m, m);
        out.limits |= kLimitTorque;
      }
    }
  }
  for (int j = 0; j < joints; ++j) state.last_torque[j] = out.torque[j];
}

const NodeMotion& ExecutionPlan::held(GraphState& state, const NodeMotion& reference) {
  state.held_reference.x = reference.x;
  state.held_reference.dx.setZero(reference.x.size());
  state.held_reference.ddx.setZero(reference.x.size());
  state.held_reference.follow_orientation(reference);  // held too: at rest
  state.held_reference.angular_velocity.setZero();
  state.held_reference.angular_acceleration.setZero();
  return state.held_reference;
}

void ExecutionPlan::observe(GraphState& state, bool all) const {
  for (const std::uint32_t k : observers_) {
    const ForceStep& f = forces_[k];
    if (f.kernel && !all) continue;  // its kernel wrote them
    f.impl->observe(std::span<const double>(at(state.pool, f.state_offset), f.state_size),
                    std::span<double>(state.observables.data() + f.observable_offset, f.observables));
  }
}

}  // namespace mvdc
