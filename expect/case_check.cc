#include "expect/case_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "analysis/analyze.h"
#include "runner/runner.h"

namespace mvdc::expect {

std::optional<double> RunValues::value(std::string_view name) const {
  const auto it = values_.find(name);
  if (it == values_.end() || std::isnan(it->second)) return std::nullopt;
  return it->second;
}

double RunValues::get(const std::string& name) const {
  const auto it = values_.find(name);
  return it == values_.end() ? std::nan("") : it->second;
}

std::span<const double> RunValues::column(std::string_view name) const {
  const std::span<const double> values = trace_.column(name);
  // a frictionless case's trace has no f_friction.*: its friction force is 0 at every step
  if (values.empty() && sim::is_friction_column(name)) {
    zeros_.assign(trace_.rows(), 0.0);
    return zeros_;
  }
  return values;
}

bool reads_analysis(const Expression& e) {
  const auto names = sim::analysis_metric_names();
  return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return e.reads_value(n); });
}

bool run_for_conditions(const sim::ScenarioCase& c, bool keep_trace, const std::atomic<bool>* cancel,
                        CaseEvaluation& out) {
  try {
    sim::RunOptions options;
    if (keep_trace) options.trace_sink = &out.values.trace();
    options.cancel = cancel;
    sim::RunResult run = sim::run_case(c, options);
    if (!run.completed) return false;
    for (const auto& [name, value] : run.metrics) out.values.set(name, value);
  } catch (const std::exception& e) {
    out.run_error = fmt::format("the run failed: {}", e.what());
  }
  return true;
}

// the analysis values an expectation may read (docs/testing.md lists them)
void analyse_for_conditions(const sim::ScenarioCase& c, CaseEvaluation& out) {
  try {
    const analysis::AnalysisReport r = analysis::analyze_case(c);
    RunValues& values = out.values;
    values.set("delay_margin_s", r.sampled.margin);
    values.set("continuous_delay_margin_s", r.continuous.margin);
    values.set("configured_spectral_radius", r.configured_spectral_radius);
    values.set("configured_dead_time_stable", r.configured_stable ? 1.0 : 0.0);
    values.set("stick_slip_frequency_hz", r.stick_slip ? r.configured_frequency_hz : 0.0);
    // damping of the metrics axis (else the first axis the delayed force feeds back on)
    const std::string axis = c.metrics.axis >= 0 ? c.graph->axis_names()[static_cast<std::size_t>(c.metrics.axis)] : "";
    const analysis::AxisReport* chosen = nullptr;
    for (const auto& a : r.axes) {
      if (a.axis == axis || (axis.empty() && a.force_loop && !chosen)) chosen = &a;
    }
    if (chosen) {
      values.set("dominant_damping_ratio", chosen->dominant_damping_ratio);
      values.set("least_damping_ratio", chosen->least_damping_ratio);
    }
  } catch (const std::exception& e) {
    out.analysis_error = fmt::format("the analysis failed: {}", e.what());
  }
}

ExpressionOutcome judge_condition(const Expression& e, const CaseEvaluation& evaluation) {
  if (!evaluation.run_error.empty()) return {false, evaluation.run_error};
  if (!evaluation.analysis_error.empty() && reads_analysis(e)) return {false, evaluation.analysis_error};
  try {
    return e.check(evaluation.values);
  } catch (const ExpressionError& error) {
    return {false, error.what()};
  }
}

CaseResult check_case(const sim::ScenarioCase& c, const std::atomic<bool>* cancel) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult out;
  out.scenario = c.source;
  out.case_name = c.name;
  const bool needs_trace = std::any_of(c.expectations.begin(), c.expectations.end(),
                                       [](const sim::Expectation& e) { return !e.expression.windows().empty(); });
  const bool needs_analysis = std::any_of(c.expectations.begin(), c.expectations.end(),
                                          [](const sim::Expectation& e) { return reads_analysis(e.expression); });

  CaseEvaluation evaluation;
  if (!run_for_conditions(c, needs_trace, cancel, evaluation)) {
    out.cancelled = true;
    return out;
  }
  out.run_error = evaluation.run_error;
  if (needs_analysis && out.run_error.empty()) analyse_for_conditions(c, evaluation);

  for (const sim::Expectation& e : c.expectations) {
    ExpectationResult r;
    r.expression = e.expression.text();
    r.where = e.expression.source().start.to_string();
    const ExpressionOutcome outcome = judge_condition(e.expression, evaluation);
    r.pass = outcome.pass;
    r.measured = outcome.measured;
    out.expectations.push_back(std::move(r));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace mvdc::expect
