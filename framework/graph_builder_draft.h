// The drafts the graph builder passes from phase to phase (build_graph, graph_builder.h), and
// its parse phase (graph_builder_parse.cc). Private to graph_builder*.cc.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "framework/graph.h"
#include "framework/graph_keys.h"
#include "framework/plugin_loader.h"
#include "framework/plugin_policy.h"
#include "framework/registry.h"

namespace mvdc::graph_draft {

// A node as read from YAML, before ordering and construction.
struct NodeDraft {
  std::string name;
  ConfigNode config;
  const NodeType* type = nullptr;
  std::optional<ConfigNode> reference_node;
  std::string reference_name;
  int reference = -1;
  std::optional<ConfigNode> axes_node;
  std::vector<int> axis_index;
  std::vector<std::string> axis_names;
  ParamValues params;
  struct ForceDraft {
    std::string label;
    ConfigNode config;
    const VirtualForceType* type = nullptr;
    ParamValues params;
    bool clean = true;
  };
  std::vector<ForceDraft> forces;
  bool clean = true;  // its own keys read without error: its factory may run
};

// The whole graph as read, passed from phase to phase.
struct GraphDraft {
  std::vector<std::string> axis_names;
  double control_period = std::get<double>(graph_top_level_keys().key("control_period").default_value);  // s
  SafetyLimits safety;
  TaskFrame task_frame;       // not rotated unless `task_frame:` is given
  SensorConditioning sensor;  // not enabled unless `sensor:` is given
  // declared before the registry so that, on every return path, the registry (holding plugin
  // code) and every object built from it are destroyed before the plugins are unloaded
  std::vector<std::shared_ptr<PluginLibrary>> plugins;
  std::shared_ptr<Registry> registry;         // the caller's types plus the plugins'
  std::vector<std::string> unloaded_plugins;  // the `plugins:` entries, when the policy loads none
  int types_not_loaded = 0;                   // nodes and forces of types those would provide
  std::optional<ConfigNode> nodes_node;
  std::optional<ConfigNode> phases_node;
  std::vector<NodeDraft> nodes;  // file order
};

// Phase 1a: the top-level keys (description, axes, control_period, safety, task_frame, sensor, plugins,
// nodes). Plugins are loaded here, so that their types are known to the nodes. Returns false when the
// root is not a mapping.
bool parse_top_level(const ConfigNode& root, const std::string& base_dir, const PluginPolicy& policy, GraphDraft& graph,
                     Diagnostics& diagnostics);

// Phase 1b: every node under `nodes:`, in file order.
void parse_nodes(GraphDraft& graph, Diagnostics& diagnostics);

}  // namespace mvdc::graph_draft
