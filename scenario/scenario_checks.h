// The checks of a scenario case that need several of its sections at once (robot, environment,
// sensors, events, the built graph): everything `mvdc run` would otherwise find only at its first
// step is an error here, and a configuration that is valid but almost certainly wrong is a
// warning (docs/reliability.md lists both).
#pragma once

#include "framework/config_node.h"
#include "scenario/scenario.h"

namespace mvdc::sim {

/// The most control steps one run may have: the metrics keep the judged force and position of
/// every step in memory (3 doubles, 24 bytes, each), so 10^7 steps are about 240 MB.
inline constexpr long kMaxRunSteps = 10'000'000;

/// The longest dead time of a simulated sensor or servo, in control periods: each keeps one sample
/// per period of its delay (as a graph's delayed_external_force, which has the same bound).
inline constexpr long kMaxDelayPeriods = 1'000'000;

/// Reports to `diagnostics` the errors a run would hit before or at its first step (duration too
/// long, a sensor's or servo's dead time beyond kMaxDelayPeriods, initial tool position out of reach, per-joint limits of the wrong size, too many joints)
/// and, when there are none, the warnings. `root` is the case's scenario tree after overrides,
/// `graph_root` the controller's (the inline `controller:` node or the controller file).
void check_scenario_case(const ScenarioCase& scenario, const ConfigNode& root, const ConfigNode& graph_root,
                         Diagnostics& diagnostics);

}  // namespace mvdc::sim
