// YAML -> validated, immutable Graph (docs/yaml-reference.md describes the format).
#pragma once

#include <memory>
#include <string>

#include "framework/config_node.h"
#include "framework/graph.h"
#include "framework/registry.h"

namespace mvdc {

/// Builds a graph from a YAML mapping (a graph file's root, or the inline `controller:` of a
/// scenario). Plugin paths are resolved against `base_dir`. Every error is reported to
/// `diagnostics`; returns null when there is any.
std::shared_ptr<const Graph> build_graph(const ConfigNode& root, const std::string& base_dir,
                                         Diagnostics& diagnostics);

/// Loads and builds a graph file; throws ConfigError listing every error.
std::shared_ptr<const Graph> load_graph_file(const std::string& path);

/// Builds from YAML text (tests, embedding); `name` stands for the file name in messages.
std::shared_ptr<const Graph> load_graph_string(const std::string& text, const std::string& name = "<graph>",
                                               const std::string& base_dir = ".");

}  // namespace mvdc
