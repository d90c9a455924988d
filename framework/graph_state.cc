#include "framework/graph_state.h"

#include <algorithm>
#include <limits>

namespace mvdc {

GraphState::GraphState(const Graph& graph, int joint_count) : joints(joint_count) {
  const std::size_t n = graph.nodes().size();
  motion.resize(n);
  force_sum.resize(n);
  sensed_force.resize(n);
  tool_position.resize(n);
  tool_velocity.resize(n);
  jacobian.resize(n);
  std::size_t forces = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const GraphNode& node = graph.nodes()[i];
    const int axes = node.axes();
    bool in_order = axes == graph.axes();
    for (int a = 0; a < axes && in_order; ++a) in_order = node.axis_index[static_cast<std::size_t>(a)] == a;
    on_graph_axes.push_back(in_order ? 1 : 0);
    motion[i].resize(axes);
    force_sum[i].setZero(axes);
    sensed_force[i].setZero(axes);
    tool_position[i].setZero(axes);
    tool_velocity[i].setZero(axes);
    jacobian[i].setZero(axes, joint_count);
    forces += graph.nodes()[i].forces.size();
  }
  force_value.resize(forces);
  std::size_t k = 0;
  for (const GraphNode& node : graph.nodes()) {
    for (std::size_t f = 0; f < node.forces.size(); ++f) force_value[k++].setZero(node.axes());
  }
  pool.assign(graph.state_size(), 0.0);
  observables.assign(graph.observable_names().size(), 0.0);
  node_task_force.setZero(graph.axes());
  output.task_force.setZero(graph.axes());
  output.torque.setZero(joint_count);
  node_torque.setZero(joint_count);
  sensors = SensorSignals(graph.axes());
  held_reference.resize(graph.axes());
  task_robot.resize(graph.axes(), joint_count);
  world_force.setZero(graph.axes());
  conditioner = WrenchConditioner(graph.sensor());
  contact_cap = ContactForceCapState(graph.axis_names(), graph.control_period());
  wrong_sign = WrongSignDetector(graph.axis_names(), graph.control_period(), graph.safety().wrong_sign_window);
  max_torque = JointVector::Constant(joint_count, std::numeric_limits<double>::infinity());
  const auto& limit = graph.safety().max_torque;
  for (int j = 0; j < joint_count && !limit.empty(); ++j)
    max_torque[j] = limit.size() == 1 ? limit[0] : limit[static_cast<std::size_t>(j)];
  last_torque.setZero(joint_count);
  phase.entry_position.setZero(graph.axes());
  phase.signals.assign(graph.phases().signal_names.size(), 0.0);
  std::size_t input_offset = 0, largest = 0;
  for (const GraphInput& input : graph.inputs()) {
    InputSlot slot;
    slot.offset = input_offset;
    slot.size = input.decl.size;
    inputs.push_back(slot);
    input_offset += 2 * static_cast<std::size_t>(input.decl.size);
    largest = std::max(largest, static_cast<std::size_t>(input.decl.size));
  }
  input_values.assign(input_offset, 0.0);
  input_scratch.assign(largest, 0.0);
}

}  // namespace mvdc
