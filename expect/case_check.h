// Checks one scenario case against its expectations: runs it (keeping the trace when a window
// reads it), analyses it when an expectation reads an analysis value, evaluates every expectation.
#pragma once

#include <atomic>
#include <map>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "framework/expression.h"
#include "runner/runner.h"
#include "runner/trace_sink.h"
#include "scenario/scenario.h"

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

/// The values one run gives expressions (`mvdc test`, `mvdc design`): its summary metrics, its
/// analysis values, other named values (a design's parameters and conditions), its trace.
class RunValues : public ExpressionContext {
 public:
  std::optional<double> value(std::string_view name) const override;
  std::span<const double> times() const override { return column("t"); }
  std::span<const double> column(std::string_view name) const override;

  /// Sets a named value (NaN: the name has no value).
  void set(const std::string& name, double value) { values_[name] = value; }
  /// The value of `name`, NaN when it has none.
  double get(const std::string& name) const;
  /// Receives the run's trace (RunOptions::trace_sink) when a window reads it.
  sim::TraceColumns& trace() { return trace_; }

 private:
  std::map<std::string, double, std::less<>> values_;
  sim::TraceColumns trace_;
  mutable std::vector<double> zeros_;
};

/// One case's run and analysis as conditions read them.
struct CaseEvaluation {
  RunValues values;
  std::string run_error;       ///< the run failed: every condition fails with this
  std::string analysis_error;  ///< the analysis failed: every condition reading an analysis value fails with this
};

/// Whether `e` reads a value of the analysis (analysis_metric_names()).
bool reads_analysis(const Expression& e);

/// Runs the case (its trace kept in `out.values` when `keep_trace`) and adds its summary metrics;
/// a run that throws sets run_error. False when cancelled (nothing added).
bool run_for_conditions(const sim::ScenarioCase& scenario_case, bool keep_trace, const std::atomic<bool>* cancel,
                        CaseEvaluation& out);

/// Analyses the case (analysis::analyze_case) and adds the analysis values docs/testing.md lists;
/// an analysis that throws sets analysis_error.
void analyse_for_conditions(const sim::ScenarioCase& scenario_case, CaseEvaluation& out);

/// Checks condition `e` against an evaluation, as `mvdc test` does; never throws (a value
/// without a value, a failed run or analysis: pass false, `measured` says why).
ExpressionOutcome judge_condition(const Expression& e, const CaseEvaluation& evaluation);

/// Runs and checks `scenario_case`; never throws for a failing run or analysis (they become
/// failed expectations with the message). Stops early when `cancel` is set (cancelled = true).
CaseResult check_case(const sim::ScenarioCase& scenario_case, const std::atomic<bool>* cancel);

}  // namespace mvdc::expect
