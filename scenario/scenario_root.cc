#include "scenario/scenario_root.h"

namespace mvdc::sim {

bool is_scenario_root(const ConfigNode& root) { return root.find("controller") || root.find("robot"); }

}  // namespace mvdc::sim
