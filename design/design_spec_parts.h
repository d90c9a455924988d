// The two halves of load_design_spec (design/design_spec.h): reading the spec's keys
// (design_spec.cc) and checking it against its scenario (design_spec_scenario.cc), sharing where
// each value sits in the spec.
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "design/design_spec.h"
#include "framework/config_node.h"

namespace mvdc::design::detail {

/// A value of the spec, for messages about it.
struct Located {
  SourceMark mark;
  std::string path;  ///< spec key path, e.g. "parameters.zeta.paths[1]"
};

/// Where the spec's values sit, and which of them were read without error.
struct SpecMarks {
  Located root;
  Located scenario;                   ///< the `scenario:` value
  std::optional<Located> case_value;  ///< the `case:` value, when given
  std::vector<Located> sets;          ///< per spec.sets entry: its key
  struct Parameter {
    std::vector<Located> paths;  ///< per path
    Located grid;                ///< `range:` or `choices:`
    bool ok = false;             ///< values() can be called
  };
  std::vector<Parameter> parameters;  ///< per spec.parameters entry
  struct Condition {
    Located path;
    Located nominal;           ///< the `nominal:` value, when given
    Located dist;              ///< the `dist:` value
    bool ok = false;           ///< its distribution parsed
    bool has_nominal = false;  ///< `nominal:` given
  };
  std::vector<Condition> conditions;  ///< per spec.conditions entry
  std::vector<Located> baseline;      ///< per parameter: its `baseline:` value
  bool baseline_ok = false;           ///< spec.baseline holds every parameter's value
};

/// The shortest text that reads back to the same double (as trace.csv and summary.csv print).
std::string number_text(double v);

/// The YAML text of a value: a plain scalar as written, anything else as flow YAML.
std::string yaml_text(const YAML::Node& value);

Located located(const ConfigNode& node);

/// Reports a name a parameter or a condition (`what`) must not take: one expressions cannot
/// read, a metric's, an analysis value's, or one of `taken`.
void check_own_name(const ConfigNode& key, const char* what, const std::vector<std::string>& taken, Diagnostics& d);

/// Reads `parameters:` (and checks the grid's size).
void read_parameters(const ConfigNode& node, DesignSpec& spec, SpecMarks& marks, Diagnostics& d);

/// The first and the last of p.values(), without making the grid.
std::pair<std::string, std::string> grid_ends(const DesignParameter& p);

/// Reads every key of the spec (no file but the spec is read); errors to `d`.
void read_spec_keys(const ConfigNode& root, DesignSpec& spec, SpecMarks& marks, Diagnostics& d);

/// Loads the scenario and checks the spec against it: the case, the `set:` and every parameter
/// and condition path (loads at the grid's first and last values), the nominals, the names and
/// windows of every expression, the baseline. Fills spec.case_name and the conditions' nominals.
void check_against_scenario(DesignSpec& spec, const SpecMarks& marks, Diagnostics& d);

}  // namespace mvdc::design::detail
