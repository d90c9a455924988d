// Checks one scenario case against its expectations: runs it (keeping the trace when a window
// reads it), analyses it when an expectation reads an analysis value, evaluates every expectation.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "sim/runner/scenario.h"

namespace mvdc::expect {

struct ExpectationResult {
  std::string expression;  ///< the expectation's text
  std::string where;       ///< "FILE:LINE:COL" of the text
  bool pass = false;
  std::string measured;  ///< "settling_time = 0.62, bound < 1", or why it could not be evaluated
};

struct CaseResult {
  std::string scenario;  ///< the scenario file as given
  std::string case_name;
  std::vector<ExpectationResult> expectations;
  std::string run_error;  ///< why the run failed (then every expectation fails with it)
  double seconds = 0.0;   ///< wall time of the run and the analysis
  bool cancelled = false;
};

/// Runs and checks `scenario_case`; never throws for a failing run or analysis (they become
/// failed expectations with the message). Stops early when `cancel` is set (cancelled = true).
CaseResult check_case(const sim::ScenarioCase& scenario_case, const std::atomic<bool>* cancel);

}  // namespace mvdc::expect
