// The built, immutable controller graph: nodes in evaluation (topological) order, their virtual
// forces, resolved parameters, and where each one's state lives in a GraphState.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/graph_input.h"
#include "framework/node.h"
#include "framework/param_decl.h"
#include "framework/phases.h"
#include "framework/safety_limits.h"
#include "framework/task_frame.h"
#include "framework/virtual_force.h"
#include "framework/wrench_conditioner.h"

namespace mvdc {

class PluginLibrary;
class Registry;

struct GraphForce {
  std::string label;  ///< unique within its node; the type name unless `name:` is given
  std::string type;
  ParamValues params;
  std::unique_ptr<VirtualForce> impl;
  std::size_t state_offset = 0;  ///< into GraphState::pool
  std::size_t state_size = 0;
  std::vector<std::string> observable_names;  ///< full names "node.label.value"
  std::size_t observable_offset = 0;          ///< into Graph::observable_names()
};

struct GraphNode {
  std::string name;
  std::string type;
  NodeRole role = NodeRole::kVirtual;
  int reference = -1;           ///< index into Graph::nodes(), -1 for sources
  std::vector<int> axis_index;  ///< for each node axis, its index among the graph's axes
  std::vector<std::string> axis_names;
  ParamValues params;
  std::unique_ptr<Node> impl;
  std::vector<GraphForce> forces;
  std::size_t state_offset = 0;
  std::size_t state_size = 0;
  SourceMark mark;

  int axes() const { return static_cast<int>(axis_index.size()); }
};

class Graph {
 public:
  Graph(std::vector<std::shared_ptr<PluginLibrary>> plugins, std::shared_ptr<const Registry> registry,
        std::vector<std::string> axis_names, double control_period, std::vector<GraphNode> nodes, std::string source,
        SafetyLimits safety = {}, TaskFrame task_frame = {}, SensorConditioning sensor = {});
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;
  ~Graph();

  int axes() const { return static_cast<int>(axis_names_.size()); }
  const std::vector<std::string>& axis_names() const { return axis_names_; }
  double control_period() const { return control_period_; }       ///< s
  const std::vector<GraphNode>& nodes() const { return nodes_; }  ///< evaluation order
  int find(std::string_view name) const;                          ///< -1 when absent
  std::size_t state_size() const { return state_size_; }          ///< doubles in the pool
  /// Every virtual force's observable, "node.label.value", in node then force order.
  const std::vector<std::string>& observable_names() const { return observable_names_; }
  /// Every run-time input, in node then force order (framework/graph_input.h).
  const std::vector<GraphInput>& inputs() const { return inputs_; }
  /// Index into inputs() of the input named `name`, -1 when absent.
  int find_input(std::string_view name) const;
  const std::string& source() const { return source_; }  ///< file it was built from
  const SafetyLimits& safety() const { return safety_; }
  /// The rotation of the task axes against the world (framework/task_frame.h); not rotated by default.
  const TaskFrame& task_frame() const { return task_frame_; }
  /// The wrist force/torque conditioning of `sensor:` (framework/wrench_conditioner.h).
  const SensorConditioning& sensor() const { return sensor_; }
  /// Whether the graph has `sensor:`: its force comes from SensorSignals::wrench and the tool orientation.
  bool has_sensor() const { return sensor_.enabled; }
  /// The task's `phases:` (framework/phases.h); empty without.
  const PhasePlan& phases() const { return phases_; }
  /// Sets the phases, read against this graph once it is built (build_graph, before it is shared).
  void set_phases(PhasePlan phases) { phases_ = std::move(phases); }
  /// The types the graph was built with (built-ins and its plugins').
  const Registry& registry() const { return *registry_; }

 private:
  // plugins first: destroyed last, after every object built from their code
  std::vector<std::shared_ptr<PluginLibrary>> plugins_;
  std::shared_ptr<const Registry> registry_;  // owns the parameter declarations
  std::vector<std::string> axis_names_;
  double control_period_;
  std::vector<GraphNode> nodes_;
  std::size_t state_size_ = 0;
  std::vector<std::string> observable_names_;
  std::vector<GraphInput> inputs_;
  std::string source_;
  SafetyLimits safety_;
  TaskFrame task_frame_;
  SensorConditioning sensor_;
  PhasePlan phases_;
};

}  // namespace mvdc
