// One case of a scenario file, loaded as `mvdc run --case NAME --set ...` would load it.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"

namespace mvdc::test {

/// The case `name` (the first case when empty) of the scenario at `file`, with `sets` applied.
inline sim::ScenarioCase load_case(const std::string& file, const std::vector<std::string>& sets = {},
                                   const std::string& name = {}) {
  sim::ScenarioOptions o;
  o.sets = mvdc::parse_set_arguments(sets);
  if (!name.empty()) o.cases = {name};
  return sim::load_scenario(file, o).front();
}

}  // namespace mvdc::test
