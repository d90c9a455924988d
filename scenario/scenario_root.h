// Whether a YAML file is a scenario or a controller graph: the one rule of the CLI and the Python
// module (no simulator needed to tell).
#pragma once

#include "framework/config_node.h"

namespace mvdc::sim {

/// Whether a parsed YAML file is a scenario (it has a `robot:` or a `controller:`) rather than a
/// controller graph (which has `nodes:`).
bool is_scenario_root(const ConfigNode& root);

}  // namespace mvdc::sim
