// YAML -> validated, immutable Graph (docs/yaml-reference.md describes the format).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/config_node.h"
#include "framework/graph.h"
#include "framework/plugin_policy.h"
#include "framework/registry.h"

namespace mvdc {

/// Builds a graph from a YAML mapping (a graph file's root, or the inline `controller:` of a
/// scenario) with the node and virtual-force types of `types` (usually `builtin_registry()`,
/// layers/builtins.h) plus those of the graph's own `plugins:`, found and trusted by `plugins`
/// (a relative path is taken from `base_dir`, the graph file's directory). The graph keeps a copy
/// of `types`. Every error is reported to `diagnostics`; returns null when there is any. With a
/// policy that loads nothing, each node or force of a type the graph's plugins would provide is a
/// warning in `diagnostics`, everything else is checked, and the result is null without an error.
///
/// In phases, each a function passing one draft (graph_builder_draft.h) on: parse
/// (graph_builder_parse.cc: the top-level keys, loading the plugins, then every node); in
/// graph_builder.cc, resolve references (names, cycles, dimensions),
/// check (the graph's shape; with any error so far, each cleanly read type's own checks, and
/// stop), order (depth from the sources), build (the types' factories).
std::shared_ptr<const Graph> build_graph(const ConfigNode& root, const std::string& base_dir, const Registry& types,
                                         Diagnostics& diagnostics,
                                         const PluginPolicy& plugins = default_plugin_policy());

/// Loads and builds a graph file; throws ConfigError listing every error.
std::shared_ptr<const Graph> load_graph_file(const std::string& path, const Registry& types,
                                             const PluginPolicy& plugins = default_plugin_policy());

/// The same with "PATH=VALUE" overrides `sets` applied to the file's tree before it is built
/// (`mvdc validate|graph --set`, Python's `load_graph(sets=)`): a `safety:` section may be absent
/// and is created. Every error, the overrides' included, in one ConfigError; the build's warnings
/// (types of plugins not loaded, plausible slips) into `warnings` when given. Null when a type of
/// a plugin not loaded is used.
std::shared_ptr<const Graph> load_graph_file_with_sets(const std::string& path, const std::vector<std::string>& sets,
                                                       const Registry& types,
                                                       const PluginPolicy& plugins = default_plugin_policy(),
                                                       std::vector<Diagnostic>* warnings = nullptr);

/// Builds from YAML text (tests, embedding); `name` stands for the file name in messages.
std::shared_ptr<const Graph> load_graph_string(const std::string& text, const Registry& types,
                                               const std::string& name = "<graph>", const std::string& base_dir = ".",
                                               const PluginPolicy& plugins = default_plugin_policy());

}  // namespace mvdc
