// Whether a YAML file is a scenario or a controller graph: the one rule of the CLI and the Python
// module (no simulator needed to tell).
#pragma once

#include "framework/config_node.h"

namespace mvdc::sim {

/// Whether a parsed YAML file is a scenario (it has a `robot:` or a `controller:`) rather than a
/// controller graph (which has `nodes:`).
bool is_scenario_root(const ConfigNode& root);

/// Throws ConfigError, located at its `nodes:` key, when a file read as a scenario is a graph file:
/// one error that says so, not one per scenario key the graph lacks.
void refuse_graph_root(const ConfigNode& root);

}  // namespace mvdc::sim
