#include "framework/graph.h"

#include "framework/plugin_loader.h"
#include "framework/registry.h"

namespace mvdc {

Graph::Graph(std::vector<std::shared_ptr<PluginLibrary>> plugins, std::shared_ptr<const Registry> registry,
             std::vector<std::string> axis_names, double control_period, std::vector<GraphNode> nodes,
             std::string source, SafetyLimits safety, TaskFrame task_frame, SensorConditioning sensor)
    : plugins_(std::move(plugins)), registry_(std::move(registry)), axis_names_(std::move(axis_names)),
      control_period_(control_period), nodes_(std::move(nodes)), source_(std::move(source)), safety_(std::move(safety)),
      task_frame_(std::move(task_frame)), sensor_(std::move(sensor)) {
  // lay out the state pool and the observables once
  std::size_t offset = 0;
  for (std::size_t n = 0; n < nodes_.size(); ++n) {
    GraphNode& node = nodes_[n];
    const std::vector<InputDecl> node_inputs = node.impl->inputs();
    for (std::size_t i = 0; i < node_inputs.size(); ++i) {
      inputs_.push_back(GraphInput{node.name + "." + node_inputs[i].name, static_cast<int>(n), -1, static_cast<int>(i),
                                   node_inputs[i]});
    }
    node.state_offset = offset;
    node.state_size = node.impl->state_size();
    offset += node.state_size;
    for (GraphForce& force : node.forces) {
      force.state_offset = offset;
      force.state_size = force.impl->state_size();
      offset += force.state_size;
      force.observable_offset = observable_names_.size();
      force.observable_names.clear();
      for (const std::string& value : force.impl->observable_names()) {
        force.observable_names.push_back(node.name + "." + force.label + "." + value);
        observable_names_.push_back(force.observable_names.back());
      }
      const std::vector<InputDecl> force_inputs = force.impl->inputs();
      for (std::size_t i = 0; i < force_inputs.size(); ++i) {
        inputs_.push_back(GraphInput{node.name + "." + force.label + "." + force_inputs[i].name, static_cast<int>(n),
                                     static_cast<int>(&force - node.forces.data()), static_cast<int>(i),
                                     force_inputs[i]});
      }
    }
  }
  state_size_ = offset;
}

Graph::~Graph() {
  // objects and types built from plugin code go before the plugins are unloaded
  nodes_.clear();
  registry_.reset();
}

int Graph::find(std::string_view name) const {
  for (std::size_t i = 0; i < nodes_.size(); ++i) {
    if (nodes_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

int Graph::find_input(std::string_view name) const {
  for (std::size_t i = 0; i < inputs_.size(); ++i) {
    if (inputs_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

}  // namespace mvdc
