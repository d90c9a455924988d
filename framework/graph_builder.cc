#include "framework/graph_builder.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "framework/graph_keys.h"
#include "framework/overrides.h"
#include "framework/plugin_loader.h"
#include "framework/plugin_policy.h"

namespace mvdc {

namespace {

bool valid_name(const std::string& s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(),
                     [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; });
}

// What follows "unknown KIND type 'NAME'": "; did you mean ...; valid types: a, b", or that the
// registry the graph is built with has no type of that kind.
std::string valid_types(const std::string& name, const std::vector<std::string>& types, std::string_view kind) {
  if (types.empty()) return fmt::format(" (no {} types are registered)", kind);
  return fmt::format("{}; valid types: {}", did_you_mean(name, types), join_names(types));
}

// The warning for a type that is not known because the graph's plugins were not loaded
// (--no-plugins): what could not be checked.
std::string not_loaded_type(std::string_view kind, const std::string& name, const std::vector<std::string>& plugins) {
  if (plugins.size() == 1)
    return fmt::format("{} type '{}' is provided by plugin {}, not loaded", kind, name, plugins[0]);
  return fmt::format("{} type '{}' is provided by one of the plugins {}, not loaded", kind, name, join_names(plugins));
}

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

std::vector<std::string> read_axes(const ConfigNode& node, Diagnostics& diagnostics) {
  auto names = read_string_list(node, diagnostics);
  if (!names) return {};
  if (names->empty() || names->size() > static_cast<std::size_t>(kMaxAxes)) {
    diagnostics.error(node.mark(), node.path(),
                      fmt::format("expected 1 to {} axis names, found {}", kMaxAxes, names->size()));
    return {};
  }
  for (std::size_t i = 0; i < names->size(); ++i) {
    for (std::size_t j = 0; j < i; ++j) {
      if ((*names)[i] == (*names)[j]) {
        diagnostics.error(node.at(i).mark(), node.at(i).path(), fmt::format("axis '{}' is listed twice", (*names)[i]));
        return {};
      }
    }
    if (!valid_name((*names)[i])) {
      diagnostics.error(node.at(i).mark(), node.at(i).path(),
                        fmt::format("'{}' is not a valid axis name", (*names)[i]));
      return {};
    }
  }
  return *names;
}

// `unloaded`: the graph's plugins when they were not loaded, whose types are warned about (and
// counted in `not_loaded`), not refused.
void read_forces(const ConfigNode& list, const Registry& registry, const std::vector<std::string>& unloaded,
                 int& not_loaded, int axes, NodeDraft& draft, Diagnostics& diagnostics) {
  if (!list.is_sequence()) {
    diagnostics.error(list.mark(), list.path(),
                      fmt::format("expected a list of virtual forces, found {}", list.describe()));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const ConfigNode entry = list.at(i);
    MappingReader reader(entry, diagnostics);
    if (!reader.ok()) continue;
    NodeDraft::ForceDraft force;
    force.config = entry;
    const std::size_t errors_at_start = diagnostics.size();
    auto type_node = reader.require("type", "a virtual force type");
    if (!type_node) {
      reader.finish();
      continue;
    }
    auto type_name = read_string(*type_node, diagnostics);
    if (!type_name) continue;
    force.type = registry.find_virtual_force_type(*type_name);
    if (!force.type && !unloaded.empty()) {
      diagnostics.warning(type_node->mark(), type_node->path(), not_loaded_type("virtual force", *type_name, unloaded));
      ++not_loaded;
      continue;
    }
    if (!force.type) {
      diagnostics.error(type_node->mark(), type_node->path(),
                        fmt::format("unknown virtual force type '{}'{}", *type_name,
                                    valid_types(*type_name, registry.virtual_force_type_names(), "virtual force")));
      continue;
    }
    force.label = force.type->name;
    if (auto name_node = reader.take("name")) {
      if (auto label = read_string(*name_node, diagnostics)) {
        if (valid_name(*label)) force.label = *label;
        else
          diagnostics.error(name_node->mark(), name_node->path(),
                            fmt::format("'{}' is not a valid name (letters, digits, _)", *label));
      }
    }
    for (const auto& other : draft.forces) {
      if (other.label == force.label) {
        diagnostics.error(entry.mark(), entry.path(),
                          fmt::format("two virtual forces of node '{}' are named '{}'; give each a distinct `name:`",
                                      draft.name, force.label));
      }
    }
    force.params = read_params(force.type->params, reader, axes, diagnostics);
    // custom keys: the type's factory reads them from its BuildContext::config
    for (const ParamDecl& p : force.type->params)
      if (p.kind == ParamKind::kCustom) reader.allow(p.name);
    reader.finish();
    force.clean = diagnostics.size() == errors_at_start;
    draft.forces.push_back(std::move(force));
  }
}

// Follows references from `start`; returns the cycle as names if `start` is on one.
std::vector<std::string> cycle_from(const std::vector<NodeDraft>& drafts, int start) {
  std::vector<int> seen;
  int at = start;
  while (at >= 0) {
    if (std::find(seen.begin(), seen.end(), at) != seen.end()) {
      if (at != start) return {};  // a cycle further up, reported from one of its members
      std::vector<std::string> names;
      for (int i : seen) names.push_back(drafts[static_cast<std::size_t>(i)].name);
      names.push_back(drafts[static_cast<std::size_t>(start)].name);
      return names;
    }
    seen.push_back(at);
    at = drafts[static_cast<std::size_t>(at)].reference;
  }
  return {};
}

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

// Each entry resolved by the policy (framework/plugin_policy.h) and loaded; with a policy that
// loads nothing, only remembered.
void load_plugins(const ConfigNode& list, const std::string& base_dir, const PluginPolicy& policy, GraphDraft& graph,
                  Diagnostics& diagnostics) {
  auto entries = read_string_list(list, diagnostics);
  if (!entries) return;
  if (!policy.load) {
    graph.unloaded_plugins = *entries;
    return;
  }
  for (std::size_t i = 0; i < entries->size(); ++i) {
    try {
      graph.plugins.push_back(load_plugin(resolve_plugin_file((*entries)[i], base_dir, policy), *graph.registry));
    } catch (const std::exception& e) {
      diagnostics.error(list.at(i).mark(), list.at(i).path(), e.what());
    }
  }
}

// A graph with `sensor:` is meant for a robot: without `safety:` nothing limits its torque, its
// torque rate or the age of its force (docs/hardware.md, "Safety values").
void warn_hardware_graph_without_safety(const ConfigNode& sensor_node, Diagnostics& diagnostics) {
  diagnostics.warning(sensor_node.mark(), sensor_node.path(),
                      "a graph for hardware (it reads a wrist sensor) without a safety: section: no torque, "
                      "torque-rate or force-age limit acts; add one (docs/hardware.md, \"Safety values\")");
}

// Phase 1a: the top-level keys (description, axes, control_period, safety, task_frame, sensor, plugins,
// nodes).
// Plugins are loaded here, so that their types are known to the nodes. Returns false when the
// root is not a mapping.
bool parse_top_level(const ConfigNode& root, const std::string& base_dir, const PluginPolicy& policy, GraphDraft& graph,
                     Diagnostics& diagnostics) {
  MappingReader top(root, diagnostics);
  if (!top.ok()) return false;
  top.declare_keys(graph_top_level_keys().names());  // framework/graph_keys.cc
  top.allow("description");
  if (auto axes_node = top.require("axes", "the task axes, e.g. [x, z]"))
    graph.axis_names = read_axes(*axes_node, diagnostics);
  if (auto period_node = top.take("control_period")) {
    if (auto v = read_number(*period_node, diagnostics)) {
      if (*v <= 0.0)
        diagnostics.error(period_node->mark(), period_node->path(), fmt::format("must be positive, found {:g}", *v));
      else graph.control_period = *v;
    }
  }
  if (auto safety_node = top.take("safety"))
    read_safety_limits(*safety_node, graph.axis_names, graph.safety, diagnostics);
  if (auto frame_node = top.take("task_frame")) {
    if (!graph.axis_names.empty()) graph.task_frame = read_task_frame(*frame_node, graph.axis_names, diagnostics);
  }
  if (auto sensor_node = top.take("sensor")) {
    if (!graph.axis_names.empty())
      graph.sensor = read_sensor_conditioning(*sensor_node, graph.axis_names, graph.control_period, diagnostics);
    if (!root.find("safety")) warn_hardware_graph_without_safety(*sensor_node, diagnostics);
  }
  graph.phases_node = top.take("phases");  // read once the graph is built (its inputs and signals)
  if (auto plugins_node = top.take("plugins")) load_plugins(*plugins_node, base_dir, policy, graph, diagnostics);
  graph.nodes_node = top.require("nodes", "a mapping from node name to node");
  top.finish();
  return true;
}

// Phase 1b, one node: its type, axes, reference name, virtual forces and parameters; nothing
// when its value is not a mapping.
std::optional<NodeDraft> parse_node(const ConfigNode& key, const ConfigNode& value, GraphDraft& graph,
                                    Diagnostics& diagnostics) {
  const Registry& registry = *graph.registry;
  const std::vector<std::string>& axis_names = graph.axis_names;
  NodeDraft draft;
  draft.name = key.text();
  draft.config = value;
  const std::size_t errors_at_start = diagnostics.size();
  MappingReader reader(value, diagnostics);
  if (!reader.ok()) return std::nullopt;
  auto type_node = reader.require("type", "a node type");
  if (type_node) {
    if (auto type_name = read_string(*type_node, diagnostics)) {
      draft.type = registry.find_node_type(*type_name);
      if (!draft.type && !graph.unloaded_plugins.empty()) {
        diagnostics.warning(type_node->mark(), type_node->path(),
                            not_loaded_type("node", *type_name, graph.unloaded_plugins));
        ++graph.types_not_loaded;
        // its reference still resolves; its own keys are the plugin's to check
        if (auto r = reader.take("reference")) {
          draft.reference_node = r;
          if (auto ref = read_string(*r, diagnostics)) draft.reference_name = *ref;
        }
        return draft;
      } else if (!draft.type) {
        diagnostics.error(type_node->mark(), type_node->path(),
                          fmt::format("unknown node type '{}'{}", *type_name,
                                      valid_types(*type_name, registry.node_type_names(), "node")));
      }
    }
  }
  // the node's axes: the graph's, or a subset
  draft.axes_node = reader.take("axes");
  if (draft.axes_node && !axis_names.empty()) {
    draft.axis_names = read_axes(*draft.axes_node, diagnostics);
    for (std::size_t i = 0; i < draft.axis_names.size(); ++i) {
      auto it = std::find(axis_names.begin(), axis_names.end(), draft.axis_names[i]);
      if (it == axis_names.end()) {
        diagnostics.error(
            draft.axes_node->at(i).mark(), draft.axes_node->at(i).path(),
            fmt::format("axis '{}' is not an axis of the graph ({})", draft.axis_names[i], join_names(axis_names)));
        draft.axis_names.clear();
        break;
      }
    }
  } else {
    draft.axis_names = axis_names;
  }
  for (const auto& a : draft.axis_names) {
    draft.axis_index.push_back(
        static_cast<int>(std::find(axis_names.begin(), axis_names.end(), a) - axis_names.begin()));
  }
  if (!draft.type || draft.axis_names.empty()) {
    // without a type or axes nothing else can be checked; still flag unknown structure keys
    reader.allow("reference");
    reader.allow("virtual_forces");
    if (draft.type)
      for (const auto& p : draft.type->params) reader.allow(p.name);
    if (draft.type) reader.finish();
    return draft;
  }
  const int axes = static_cast<int>(draft.axis_names.size());
  if (draft.type->role == NodeRole::kSource) {
    if (auto r = reader.take("reference")) {
      diagnostics.error(r->mark(), r->path(), fmt::format("a node of type '{}' has no reference", draft.type->name));
    }
  } else {
    draft.reference_node = reader.require("reference", "the node or target this node follows");
    if (draft.reference_node) {
      if (auto ref = read_string(*draft.reference_node, diagnostics)) draft.reference_name = *ref;
    }
  }
  if (draft.type->role == NodeRole::kVirtual) {
    if (auto forces = reader.take("virtual_forces"))
      read_forces(*forces, registry, graph.unloaded_plugins, graph.types_not_loaded, axes, draft, diagnostics);
  }
  const std::size_t errors_before_params = diagnostics.size();
  draft.params = read_params(draft.type->params, reader, axes, diagnostics);
  reader.finish();
  // the node's own parameters are usable when they and its structure read cleanly
  draft.clean = diagnostics.size() == errors_before_params && errors_before_params == errors_at_start;
  return draft;
}

// Phase 1b: every node under `nodes:`, in file order.
void parse_nodes(GraphDraft& graph, Diagnostics& diagnostics) {
  if (!graph.nodes_node) return;
  MappingReader nodes_reader(*graph.nodes_node, diagnostics);
  if (!nodes_reader.ok()) return;
  for (const auto& [key, value] : graph.nodes_node->entries()) {
    nodes_reader.allow(key.text());
    if (!valid_name(key.text())) {
      diagnostics.error(key.mark(), key.path(),
                        fmt::format("'{}' is not a valid node name (letters, digits, _)", key.text()));
    }
    const std::string name = key.text();  // a structured binding cannot be captured before C++20
    if (std::any_of(graph.nodes.begin(), graph.nodes.end(), [&](const NodeDraft& d) { return d.name == name; })) {
      continue;  // duplicate key, already reported by the reader
    }
    if (auto draft = parse_node(key, value, graph, diagnostics)) graph.nodes.push_back(std::move(*draft));
  }
}

// Phase 2: each reference name to a node index; then cycles (each reported once, with the whole
// cycle) and the dimension of each node against its reference.
void resolve_references(GraphDraft& graph, Diagnostics& diagnostics) {
  std::vector<NodeDraft>& drafts = graph.nodes;
  std::vector<std::string> names;
  for (const auto& d : drafts) names.push_back(d.name);
  for (auto& d : drafts) {
    if (d.reference_name.empty()) continue;
    auto it = std::find(names.begin(), names.end(), d.reference_name);
    if (it == names.end()) {
      diagnostics.error(d.reference_node->mark(), d.reference_node->path(),
                        fmt::format("unknown node '{}'{}; nodes: {}", d.reference_name,
                                    did_you_mean(d.reference_name, names), join_names(names)));
      continue;
    }
    const int index = static_cast<int>(it - names.begin());
    const NodeDraft& ref = drafts[static_cast<std::size_t>(index)];
    if (ref.type && ref.type->role == NodeRole::kCommand) {
      diagnostics.error(
          d.reference_node->mark(), d.reference_node->path(),
          fmt::format("'{}' is a command node (type {}) and cannot be a reference", ref.name, ref.type->name));
      continue;
    }
    d.reference = index;
  }
  std::vector<bool> on_cycle(drafts.size(), false);
  for (std::size_t i = 0; i < drafts.size(); ++i) {
    if (on_cycle[i]) continue;
    std::vector<std::string> cycle = cycle_from(drafts, static_cast<int>(i));
    if (cycle.empty()) continue;
    for (const auto& n : cycle)
      on_cycle[static_cast<std::size_t>(std::find(names.begin(), names.end(), n) - names.begin())] = true;
    std::string text;
    for (std::size_t k = 0; k < cycle.size(); ++k) text += (k ? " -> " : "") + cycle[k];
    diagnostics.error(drafts[i].reference_node->mark(), drafts[i].reference_node->path(),
                      fmt::format("reference cycle: {}", text));
  }
  for (const auto& d : drafts) {
    if (d.reference < 0 || d.axis_names.empty()) continue;
    const NodeDraft& ref = drafts[static_cast<std::size_t>(d.reference)];
    if (ref.axis_names.empty() || ref.axis_names == d.axis_names) continue;
    const ConfigNode& at = d.axes_node ? *d.axes_node : *d.reference_node;
    diagnostics.error(at.mark(), at.path(),
                      fmt::format("dimension mismatch: node '{}' has axes [{}] but its reference '{}' has axes [{}]",
                                  d.name, join_names(d.axis_names), ref.name, join_names(ref.axis_names)));
  }
}

// Phase 3, check: the graph as a whole has nodes and a command node.
void check_graph_shape(const GraphDraft& graph, Diagnostics& diagnostics) {
  if (!graph.nodes_node || !graph.nodes_node->is_map()) return;
  const std::vector<NodeDraft>& drafts = graph.nodes;
  const bool has_command = std::any_of(drafts.begin(), drafts.end(),
                                       [](const NodeDraft& d) { return d.type && d.type->role == NodeRole::kCommand; });
  const bool all_typed =
      std::all_of(drafts.begin(), drafts.end(), [](const NodeDraft& d) { return d.type != nullptr; });
  if (!drafts.empty() && !has_command && all_typed) {
    diagnostics.error(graph.nodes_node->mark(), graph.nodes_node->path(),
                      "the graph has no command node (type impedance) to turn its motion into torque");
  }
  if (drafts.empty()) diagnostics.error(graph.nodes_node->mark(), graph.nodes_node->path(), "the graph has no nodes");
}

// A factory that returned null must have reported why (NodeType::make); one that did not (a
// plugin's defect) is an error at the entry's `type`, so that no node or force silently drops out.
void report_silent_factory(const ConfigNode& entry, const char* what, const std::string& type,
                           std::size_t errors_before, Diagnostics& diagnostics) {
  if (diagnostics.size() > errors_before) return;
  const auto type_node = entry.find("type");
  diagnostics.error(
      type_node ? type_node->mark() : entry.mark(), type_node ? type_node->path() : entry.path() + ".type",
      fmt::format("the {} type '{}' made nothing and reported no error (a defect of its factory)", what, type));
}

// Phase 3, check (a graph with errors): the type-specific checks of every node and force that
// read cleanly, so that all the errors of a file come out in one pass; nothing is kept, but a
// factory that makes nothing without saying why is reported here too.
void check_types_only(GraphDraft& graph, Diagnostics& diagnostics) {
  for (NodeDraft& d : graph.nodes) {
    if (!d.type || d.axis_names.empty()) continue;
    if (d.clean) {
      BuildContext ctx{d.params, d.axis_names, graph.control_period, diagnostics, d.config, d.name};
      const std::size_t errors = diagnostics.size();
      if (!d.type->make(ctx)) report_silent_factory(d.config, "node", d.type->name, errors, diagnostics);
    }
    for (auto& f : d.forces) {
      if (!f.clean) continue;
      const std::string full = d.name + "." + f.label;
      BuildContext fctx{f.params, d.axis_names, graph.control_period, diagnostics, f.config, full};
      const std::size_t errors = diagnostics.size();
      if (!f.type->make(fctx)) report_silent_factory(f.config, "virtual force", f.type->name, errors, diagnostics);
    }
  }
}

// Phase 4: the evaluation order, by depth from the sources, file order within a depth (the
// references resolve and have no cycle). Returns draft indices.
std::vector<int> evaluation_order(const std::vector<NodeDraft>& drafts) {
  std::vector<int> depth(drafts.size(), 0);
  for (std::size_t i = 0; i < drafts.size(); ++i) {
    for (int at = drafts[i].reference; at >= 0; at = drafts[static_cast<std::size_t>(at)].reference) ++depth[i];
  }
  std::vector<int> order(drafts.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    return depth[static_cast<std::size_t>(a)] < depth[static_cast<std::size_t>(b)];
  });
  return order;
}

// Phase 5: every node and force built by its type's factory, in evaluation order; references
// become positions in that order. A factory that fails has reported to `diagnostics`.
std::vector<GraphNode> build_nodes(GraphDraft& graph, const std::vector<int>& order, Diagnostics& diagnostics) {
  std::vector<int> position(graph.nodes.size());
  for (std::size_t k = 0; k < order.size(); ++k) position[static_cast<std::size_t>(order[k])] = static_cast<int>(k);
  std::vector<GraphNode> nodes;
  for (int index : order) {
    NodeDraft& d = graph.nodes[static_cast<std::size_t>(index)];
    GraphNode node;
    node.name = d.name;
    node.type = d.type->name;
    node.role = d.type->role;
    node.reference = d.reference >= 0 ? position[static_cast<std::size_t>(d.reference)] : -1;
    node.axis_index = d.axis_index;
    node.axis_names = d.axis_names;
    node.mark = d.config.mark();
    BuildContext ctx{d.params, d.axis_names, graph.control_period, diagnostics, d.config, d.name};
    std::size_t errors = diagnostics.size();
    node.impl = d.type->make(ctx);
    if (!node.impl) report_silent_factory(d.config, "node", node.type, errors, diagnostics);
    for (auto& f : d.forces) {
      GraphForce force;
      force.label = f.label;
      force.type = f.type->name;
      const std::string full = d.name + "." + f.label;
      BuildContext fctx{f.params, d.axis_names, graph.control_period, diagnostics, f.config, full};
      errors = diagnostics.size();
      force.impl = f.type->make(fctx);
      if (!force.impl) report_silent_factory(f.config, "virtual force", force.type, errors, diagnostics);
      force.params = std::move(f.params);
      if (force.impl) node.forces.push_back(std::move(force));
    }
    node.params = std::move(d.params);
    if (node.impl) nodes.push_back(std::move(node));
  }
  return nodes;
}

// After phase 5: a node that commands joint positions (Node::commands_joint_positions) is the
// graph's only command node, since the output carries either its joint command or a torque.
void check_position_command(const std::vector<GraphNode>& nodes, Diagnostics& diagnostics) {
  const long commands =
      std::count_if(nodes.begin(), nodes.end(), [](const GraphNode& n) { return n.role == NodeRole::kCommand; });
  for (const GraphNode& node : nodes) {
    if (node.role != NodeRole::kCommand || !node.impl->commands_joint_positions() || commands < 2) continue;
    diagnostics.error(
        node.mark, "nodes." + node.name,
        fmt::format("commands joint positions: it must be the graph's only command node, the graph has {}", commands));
  }
}

}  // namespace

std::shared_ptr<const Graph> build_graph(const ConfigNode& root, const std::string& base_dir, const Registry& types,
                                         Diagnostics& diagnostics, const PluginPolicy& plugins) {
  const std::size_t errors_before = diagnostics.size();
  GraphDraft graph;
  graph.registry = std::make_shared<Registry>(types);
  if (!parse_top_level(root, base_dir, plugins, graph, diagnostics)) return nullptr;
  parse_nodes(graph, diagnostics);
  resolve_references(graph, diagnostics);
  check_graph_shape(graph, diagnostics);
  // a type of a plugin not loaded: nothing can be built, everything else is checked
  if (diagnostics.size() != errors_before || graph.types_not_loaded > 0) {
    check_types_only(graph, diagnostics);
    return nullptr;
  }
  std::vector<GraphNode> nodes = build_nodes(graph, evaluation_order(graph.nodes), diagnostics);
  if (diagnostics.size() == errors_before) check_position_command(nodes, diagnostics);
  if (diagnostics.size() != errors_before) return nullptr;
  auto built =
      std::make_shared<Graph>(std::move(graph.plugins), std::move(graph.registry), graph.axis_names,
                              graph.control_period, std::move(nodes), root.file() ? *root.file() : std::string(),
                              std::move(graph.safety), std::move(graph.task_frame), std::move(graph.sensor));
  if (graph.phases_node) {
    PhasePlan phases = read_phases(*graph.phases_node, *built, diagnostics);
    if (diagnostics.size() != errors_before) return nullptr;
    built->set_phases(std::move(phases));
  }
  return built;
}

std::shared_ptr<const Graph> load_graph_file(const std::string& path, const Registry& types,
                                             const PluginPolicy& plugins) {
  return load_graph_file_with_sets(path, {}, types, plugins);
}

std::shared_ptr<const Graph> load_graph_file_with_sets(const std::string& path, const std::vector<std::string>& sets,
                                                       const Registry& types, const PluginPolicy& plugins,
                                                       std::vector<Diagnostic>* warnings) {
  ConfigNode root = load_yaml_file(path);
  Diagnostics diagnostics;
  if (!sets.empty()) {
    root = apply_set_arguments(root, sets, {"safety"}, diagnostics);
    diagnostics.throw_if_any();
  }
  const std::string base = std::filesystem::path(path).parent_path().string();
  auto graph = build_graph(root, base.empty() ? "." : base, types, diagnostics, plugins);
  diagnostics.throw_if_any();
  if (warnings) *warnings = diagnostics.warnings();
  return graph;
}

std::shared_ptr<const Graph> load_graph_string(const std::string& text, const Registry& types, const std::string& name,
                                               const std::string& base_dir, const PluginPolicy& plugins) {
  ConfigNode root = load_yaml_string(text, name);
  Diagnostics diagnostics;
  auto graph = build_graph(root, base_dir, types, diagnostics, plugins);
  diagnostics.throw_if_any();
  return graph;
}

}  // namespace mvdc
