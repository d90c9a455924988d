// Phase 1 of the graph builder: the top-level keys (loading the plugins) and every node with its
// type, axes, reference name, virtual forces and parameters, into a GraphDraft.
#include <algorithm>
#include <cctype>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "framework/graph_builder_draft.h"

namespace mvdc::graph_draft {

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

// The name of the node a node follows; an empty one names no node (it would leave the node
// without a reference).
void read_reference(const ConfigNode& node, NodeDraft& draft, Diagnostics& diagnostics) {
  auto name = read_string(node, diagnostics);
  if (!name) return;
  if (name->empty()) {
    diagnostics.error(node.mark(), node.path(), "an empty reference; name the node or target this node follows");
    return;
  }
  draft.reference_name = *name;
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
          read_reference(*r, draft, diagnostics);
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
    if (draft.reference_node) read_reference(*draft.reference_node, draft, diagnostics);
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

}  // namespace

// Phase 1a: the top-level keys (description, axes, control_period, safety, task_frame, sensor, plugins,
// nodes).
// Plugins are loaded here, so that their types are known to the nodes. Returns false when the
// root is not a mapping.
bool parse_top_level(const ConfigNode& root, const std::string& base_dir, const PluginPolicy& policy, GraphDraft& graph,
                     Diagnostics& diagnostics) {
  // a scenario given where a graph file belongs: one error, not one per key the graph misses
  if (root.is_map() && !root.find("nodes")) {
    const auto entries = root.entries();
    for (const std::string name : {"controller", "robot"}) {  // the hint of the controller first
      const auto it =
          std::find_if(entries.begin(), entries.end(), [&](const auto& e) { return e.first.text() == name; });
      if (it == entries.end()) continue;
      const auto& [key, value] = *it;
      diagnostics.error(key.mark(), "",
                        name == "controller" && value.is_scalar()
                            ? fmt::format("a scenario, not a controller graph: its controller is {} (relative to "
                                          "the scenario's folder); give that graph file here",
                                          value.text())
                            : fmt::format("a scenario, not a controller graph (it has `{}:` and no `nodes:`); give "
                                          "a graph file here",
                                          name));
      return false;
    }
  }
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

}  // namespace mvdc::graph_draft
