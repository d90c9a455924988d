// A design spec (`mvdc design SPEC`, docs/design.md): the scenario to design for, the free
// parameters and their ranges, the uncertain conditions, the requirements with the probability
// each must hold with, and the objective. Read strictly like every other file: every error as
// FILE:LINE:COL: error: KEY.PATH: MESSAGE, all of them before anything runs.
//
//   scenario: ../paper/delay_sweep.yaml     # relative to the spec file
//   case: zeta_3                            # required when the scenario has several cases
//   set: {outputs.trace: false}             # overrides applied to the scenario first (optional)
//   parameters:                             # the design space: a grid, in declaration order
//     zeta:
//       paths: [controller.nodes.admittance.damping_ratio, controller.nodes.force_control.damping_ratio]
//       range: [1, 10]                      # or `choices: [a, b, ...]` (YAML values)
//       scale: log                          # linear | log | integer
//       levels: 19                          # grid values over the range, ends included
//   conditions:                             # drawn per Monte Carlo sample (the --dist language)
//     dead_time: {path: sensors.force.dead_time, dist: 'uniform(0.005, 0.03, step=0.001)'}
//                                     # quoted: a comma ends a {...} value; a dead time is a whole
//                                     # number of control periods, hence the grid of step=
//   requirements:                           # expect: conditions, each with its pass probability
//     - {condition: delay_margin_s > 1.2 * dead_time, probability: 0.95}
//     - {condition: settling_time < 1, probability: 0.95}
//   objective: {minimize: settling_time}    # or {maximize: EXPR}
//   certify: {max_samples: 400, batch: 16}  # optional
//   compare: {samples: 100}                 # optional, with `baseline:`
//   baseline: {zeta: 3}                     # optional: a point to compare the design with
//
// Requirements and the objective read the summary metrics, the analysis values
// (analysis_metric_names()), the trace in windows, and the parameters' and conditions' own names.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "framework/expression.h"
#include "framework/overrides.h"
#include "studies/distribution.h"

namespace mvdc::design {

/// A free parameter: one design-space axis. Its value at a point is written into every path.
struct DesignParameter {
  enum class Scale { kLinear, kLog, kInteger, kChoice };
  std::string name;                ///< the key under `parameters:`; expressions read it by this name
  std::vector<std::string> paths;  ///< dotted scenario key paths, as for --set (`path:` or `paths:`)
  Scale scale = Scale::kLinear;
  double low = 0.0, high = 0.0;      ///< `range: [low, high]` (not for kChoice)
  int levels = 0;                    ///< grid values over the range, ends included (>= 2)
  std::vector<std::string> choices;  ///< kChoice: the YAML texts, in file order
  SourceMark mark;                   ///< of the parameter's key, for messages
  /// The grid values as YAML texts (numbers in their shortest exact form): `levels` values
  /// low + k (high - low) / (levels - 1) (linear), geometric from low to high (log), the linear
  /// grid rounded to integers without repeats (integer), or the choices.
  std::vector<std::string> values() const;
};

/// An uncertain condition: drawn for every Monte Carlo sample, at its nominal (the scenario's own
/// value) for screening and the nominal run.
struct DesignCondition {
  std::string name;                ///< the key under `conditions:`; expressions read the drawn value by it
  sim::Distribution distribution;  ///< path and law (parse_distribution of "PATH=DIST")
  /// The value at screening and in the nominal run, YAML text: `nominal:` if given, else the
  /// scenario's own value at the path (an error when the scenario leaves the key out).
  std::string nominal;
  SourceMark mark;
};

struct DesignRequirement {
  Expression condition;      ///< an expect: condition
  double probability = 0.0;  ///< required pass rate, 0 < p < 1 (the Wilson 95 % lower bound must reach it)
  std::string name;          ///< `name:` if given, else the condition's text
};

struct DesignObjective {
  Expression expression;
  bool minimize = true;
};

struct DesignSpec {
  std::string file;       ///< the spec file as given
  std::string scenario;   ///< the scenario's path, resolved against the spec's folder
  std::string case_name;  ///< the case designed for (the scenario's only case when not given)
  /// `set:` in file order: each the spec's own value, named in messages as the --set of it would be
  /// (its `argument`, "PATH=VALUE", is for display only)
  std::vector<Override> sets;
  std::vector<DesignParameter> parameters;
  std::vector<DesignCondition> conditions;
  std::vector<DesignRequirement> requirements;
  DesignObjective objective;
  long max_samples = 400;      ///< certification stops here at the latest (undecided)
  long batch = 16;             ///< samples between two stopping checks
  long compare_samples = 100;  ///< samples on which the design and the baseline are compared
  /// `baseline:` the value (YAML text) of every parameter, in parameter order; empty: none
  std::vector<std::string> baseline;
  std::string text;  ///< the spec file's content (its hash goes into shard.yaml)
};

/// The names requirements and the objective may read outside windows: the summary metrics, the
/// analysis values, then the parameters' and the conditions' names.
ExpressionNames design_expression_names(const DesignSpec& spec);

/// Reads and checks a spec: its keys, the scenario (loaded once with `set:`, so a bad scenario
/// is reported too), every parameter path (a --set of it onto the scenario must load), every
/// condition's distribution, every expression's names and windows, the baseline's values.
/// Throws ConfigError with every error, each located in the spec (or the scenario).
/// Plausible slips (a range that leaves the scenario's own value outside, a probability below
/// 0.5) are warnings appended to `warnings` when given.
DesignSpec load_design_spec(const std::string& path, std::vector<Diagnostic>* warnings = nullptr);

}  // namespace mvdc::design
