// The section readers of a scenario file (scenario.cc reads the rest): the environment's objects,
// the sensors and the events of one case, each into its ScenarioCase, every error to `d`; and the
// small typed readers they share. Internal to scenario/.
#pragma once

#include <optional>
#include <string_view>
#include <vector>

#include <fmt/format.h>
#include <Eigen/Core>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "scenario/scenario.h"

namespace mvdc::sim::scenario_sections {

// Small typed readers on top of framework/config_node.h.

template <int N>
std::optional<Eigen::Matrix<double, N, 1>> read_fixed(const ConfigNode& node, Diagnostics& d) {
  if (!node.is_sequence() || static_cast<int>(node.size()) != N) {
    d.error(node.mark(), node.path(), fmt::format("expected a list of {} numbers, found {}", N, node.describe()));
    return std::nullopt;
  }
  Eigen::Matrix<double, N, 1> out;
  bool ok = true;
  for (int i = 0; i < N; ++i) {
    auto v = read_number(node.at(static_cast<std::size_t>(i)), d);
    if (v) out[i] = *v;
    else ok = false;
  }
  if (!ok) return std::nullopt;
  return out;
}

template <typename T, typename Read>
void read_into(MappingReader& r, std::string_view key, T& target, Read read) {
  if (auto node = r.take(key)) {
    if (auto v = read(*node)) target = *v;
  }
}

/// `environment:` (its `objects:`), scenario_objects.cc.
void read_environment(const ConfigNode& node, std::vector<ObjectSpec>& objects, Diagnostics& d);

/// `sensors:` (the robot read before: `wrist:` adds the tool to the arm's model), scenario_sensors.cc.
void read_sensors(const ConfigNode& node, ScenarioCase& c, Diagnostics& d);

/// `events:`, sorted by time into c.events (the graph built before), scenario_events.cc.
void read_events(const ConfigNode& list, ScenarioCase& c, Diagnostics& d);

}  // namespace mvdc::sim::scenario_sections
