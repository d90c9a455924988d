// Pass rates of a Monte Carlo sweep with a --criterion: per grid point (case and --param values),
// the fraction of samples that pass, with its Wilson score interval (95 %).
#pragma once

#include <string>

namespace mvdc::sim {

struct WilsonInterval {
  double low = 0.0, high = 1.0;
};

/// The Wilson score interval of `passed` successes in `runs` trials at z (1.96: 95 %).
/// runs == 0 gives [0, 1].
WilsonInterval wilson_interval(long passed, long runs, double z = 1.959963984540054);

/// pass_rate.csv from a complete summary.csv (its header included) whose columns are
/// run, case, `params` --param columns, ..., pass: one row per (case, params) in table order,
/// `case,<params>,passed,runs,pass_rate,wilson_low,wilson_high`. Throws std::runtime_error for a
/// table without a last `pass` column.
std::string pass_rate_csv(const std::string& summary_csv, std::size_t params);

/// The same as an aligned text table for a terminal.
std::string pass_rate_text(const std::string& pass_rate_csv);

}  // namespace mvdc::sim
