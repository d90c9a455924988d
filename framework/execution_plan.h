// The graph compiled for Controller::step: built once, at Controller construction, from the
// Graph (docs/architecture.md, "How a step runs").
//
// A flat plan of contiguous records instead of a walk over GraphNode: one record per virtual
// force and per node that advances or commands, with the offsets of its state, motion and force
// buffers in the GraphState and, for the built-in types, a direct kernel specialised for its axis
// count (framework/direct_kernels.h). Plugins' types are called through their virtual functions,
// as before, grouped so that one try/catch covers a stage. The finiteness checks of a stage run
// in one pass over its buffers, the observables of a built-in force are written by its kernel and
// a virtual object's limits by its advance kernel. The result is bit for bit the per-node
// evaluation's (docs/performance.md).
//
// The records hold offsets, not pointers into the GraphState, so a copied or moved Controller
// keeps a valid plan; the node and force objects belong to the immutable Graph.
#pragma once

#include <cstdint>
#include <vector>

#include "framework/direct_kernels.h"
#include "framework/graph.h"
#include "framework/graph_state.h"

namespace mvdc {

class ExecutionPlan {
 public:
  ExecutionPlan(const Graph& graph, const GraphState& state);

  /// One control period `dt` of the virtual objects: every virtual force into its buffer, summed
  /// per node (each sees the motion at the period start), then the nodes advance in evaluation
  /// order with their limits. Faults and limits go into state.output.
  void advance(GraphState& state, const RobotState& robot, const SensorSignals& sensors, double dt) const;
  /// The command nodes (torque graphs): task force and torque into state.output, the finiteness
  /// check and the torque limits. `held`: the virtual objects hold (follow the references at rest).
  void command(GraphState& state, const RobotState& robot, double dt, bool held) const;
  /// The observables the force kernels did not write (plugins' forces); all of them with `all`.
  void observe(GraphState& state, bool all) const;

  /// While the virtual objects hold: `reference`'s position at rest, in state.held_reference.
  static const NodeMotion& held(GraphState& state, const NodeMotion& reference);

  /// Whether every node reads the graph's axes in order (no per-node copies of the tool state).
  bool all_on_graph_axes() const { return all_on_graph_axes_; }

 private:
  struct ForceStep {
    const VirtualForce* impl;
    ForceKernel kernel;  // null: a plugin's force (virtual compute, with try/catch)
    std::uint32_t node;  // index into Graph::nodes()
    std::uint32_t state_offset, state_size;
    std::uint32_t value;  // index into GraphState::force_value
    std::uint32_t observable_offset, observables;
  };
  struct NodeStep {
    const Node* impl;
    AdvanceKernel advance;  // null: virtual advance, with try/catch
    CommandKernel command;  // null: virtual command, with try/catch
    std::uint32_t index;    // into Graph::nodes() and GraphState::motion
    std::int32_t reference;
    std::uint32_t state_offset, state_size;
    std::uint32_t first_force, forces;  // its records in forces_
    bool on_graph_axes;
    bool limits;  // a virtual object under the graph's safety limits
  };

  template <int N>
  void advance_n(GraphState& state, const RobotState& robot, const SensorSignals& sensors, double dt) const;
  template <int N>
  void command_n(GraphState& state, const RobotState& robot, double dt, bool held) const;
  void plugin_forces(GraphState& state, const RobotState& robot, const SensorSignals& sensors, double dt) const;

  const Graph* graph_;
  int axes_;
  std::vector<ForceStep> forces_;         // node then force order (GraphState::force_value's)
  std::vector<std::uint32_t> plugin_;     // indices into forces_ of the plugins' forces
  std::vector<NodeStep> force_nodes_;     // nodes with virtual forces
  std::vector<NodeStep> advancing_;       // source and virtual nodes whose advance does something
  std::vector<NodeStep> commanding_;      // command nodes
  std::vector<std::uint32_t> observers_;  // indices into forces_ of forces with observables
  bool all_on_graph_axes_ = true;
  bool rate_limit_ = false, saturation_ = false;
};

}  // namespace mvdc
