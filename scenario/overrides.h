// The --set machinery lives in framework/overrides.h; here it knows a scenario's optional sections.
#pragma once

#include <string>
#include <vector>

#include "framework/overrides.h"

namespace mvdc::sim {

using mvdc::make_override;
using mvdc::Override;
using mvdc::parse_override;
using mvdc::parse_set_argument;
using mvdc::parse_set_arguments;

/// The sections of a scenario (and of its controller) that may be absent, all their keys
/// defaulted: a --set or a case may write into them anyway.
inline const std::vector<std::string>& scenario_optional_sections() {
  static const std::vector<std::string> sections{"outputs", "metrics", "sensors", "sensors.force", "controller.safety"};
  return sections;
}

/// framework's apply_override with the scenario's optional sections.
inline void apply_override(YAML::Node root, const Override& override, MarkOverrides& marks, Diagnostics& diagnostics) {
  mvdc::apply_override(std::move(root), override, marks, diagnostics, scenario_optional_sections());
}

}  // namespace mvdc::sim
