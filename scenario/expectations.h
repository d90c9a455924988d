// A scenario's `expect:` entries: conditions over the run's summary metrics, its trace (windows)
// and its analysis (delay margin), checked by `mvdc test` (docs/testing.md).
#pragma once

#include <string>
#include <vector>

#include "framework/config_node.h"
#include "framework/expression.h"

namespace mvdc::sim {

struct Expectation {
  Expression expression;
  std::string scope;  ///< "expect" (every case) or "cases.NAME.expect"
};

/// The summary.json metrics, in summary order.
std::vector<std::string> summary_metric_names();
/// The values of `mvdc analyze` an expectation may read (reading one runs the analysis on the case).
std::vector<std::string> analysis_metric_names();

/// Reads `expect:` — a list of conditions, or one — parsing each and checking its names against
/// `names` (nullptr: the syntax only) and its windows against `duration` (s, 0: unknown). Every
/// error goes to `diagnostics`.
void read_expectations(const ConfigNode& node, const ExpressionNames* names, double duration,
                       std::vector<Expectation>& out, Diagnostics& diagnostics);

}  // namespace mvdc::sim
