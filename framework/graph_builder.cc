#include "framework/graph_builder.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include <fmt/format.h>

#include "framework/graph_builder_draft.h"
#include "framework/overrides.h"

namespace mvdc {

namespace {

using graph_draft::GraphDraft;
using graph_draft::NodeDraft;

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
      BuildContext ctx{d.params, d.axis_names, graph.control_period, diagnostics, d.config, d.name, &graph.task_frame};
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
    // the parse reported every node without a reference; the step reads the reference's motion
    if (node.role != NodeRole::kSource && node.reference < 0)
      throw std::logic_error("graph builder: node '" + d.name + "' has no reference and no error was reported");
    node.axis_index = d.axis_index;
    node.axis_names = d.axis_names;
    node.mark = d.config.mark();
    BuildContext ctx{d.params, d.axis_names, graph.control_period, diagnostics, d.config, d.name, &graph.task_frame};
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

// After phase 5: a source that turns the tool (Node::turns_tool) needs every command node it leads
// to to follow the orientation, or the tool would not turn and nothing would say why.
void check_orientation_followed(const std::vector<GraphNode>& nodes, Diagnostics& diagnostics) {
  for (const GraphNode& node : nodes) {
    if (node.role != NodeRole::kCommand || node.impl->follows_orientation()) continue;
    int root = node.reference;
    while (root >= 0 && nodes[static_cast<std::size_t>(root)].reference >= 0)
      root = nodes[static_cast<std::size_t>(root)].reference;
    if (root < 0 || !nodes[static_cast<std::size_t>(root)].impl->turns_tool()) continue;
    diagnostics.error(node.mark, "nodes." + node.name,
                      fmt::format("follows '{}', whose waypoints give orientations, but does not turn the tool: "
                                  "give it orientation_stiffness > 0 (an impedance) or drop the orientations",
                                  nodes[static_cast<std::size_t>(root)].name));
  }
}

}  // namespace

std::shared_ptr<const Graph> build_graph(const ConfigNode& root, const std::string& base_dir, const Registry& types,
                                         Diagnostics& diagnostics, const PluginPolicy& plugins) {
  const std::size_t errors_before = diagnostics.size();
  GraphDraft graph;
  graph.registry = std::make_shared<Registry>(types);
  if (!graph_draft::parse_top_level(root, base_dir, plugins, graph, diagnostics)) return nullptr;
  graph_draft::parse_nodes(graph, diagnostics);
  resolve_references(graph, diagnostics);
  check_graph_shape(graph, diagnostics);
  // a type of a plugin not loaded: nothing can be built, everything else is checked
  if (diagnostics.size() != errors_before || graph.types_not_loaded > 0) {
    check_types_only(graph, diagnostics);
    return nullptr;
  }
  std::vector<GraphNode> nodes = build_nodes(graph, evaluation_order(graph.nodes), diagnostics);
  if (diagnostics.size() == errors_before) check_position_command(nodes, diagnostics);
  if (diagnostics.size() == errors_before) check_orientation_followed(nodes, diagnostics);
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
