#include "scenario/scenario_root.h"

#include "framework/diagnostics.h"

namespace mvdc::sim {

bool is_scenario_root(const ConfigNode& root) { return root.find("controller") || root.find("robot"); }

void refuse_graph_root(const ConfigNode& root) {
  if (!root.is_map() || is_scenario_root(root)) return;
  for (const auto& [key, value] : root.entries()) {
    if (key.text() != "nodes") continue;
    Diagnostics d;
    d.error(key.mark(), "",
            "a controller graph, not a scenario: a scenario names this graph as its `controller:` beside a "
            "`robot:` and an `environment:` (docs/scenarios.md); mvdc validate and mvdc graph read a graph file");
    d.throw_if_any();
  }
}

}  // namespace mvdc::sim
