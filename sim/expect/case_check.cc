#include "sim/expect/case_check.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <map>
#include <optional>
#include <vector>

#include <fmt/format.h>

#include "sim/analysis/analyze.h"
#include "sim/runner/runner.h"

namespace mvdc::expect {

namespace {

// summary metrics, analysis values and the trace of one run, by name
class RunContext : public ExpressionContext {
 public:
  std::optional<double> value(std::string_view name) const override {
    const auto it = values_.find(std::string(name));
    if (it == values_.end() || std::isnan(it->second)) return std::nullopt;
    return it->second;
  }
  std::span<const double> times() const override { return column("t"); }
  std::span<const double> column(std::string_view name) const override {
    const std::span<const double> values = trace_.column(name);
    // a frictionless case's trace has no f_friction.*: its friction force is 0 at every step
    if (values.empty() && sim::is_friction_column(name)) {
      zeros_.assign(trace_.rows(), 0.0);
      return zeros_;
    }
    return values;
  }

  std::map<std::string, double> values_;
  sim::TraceColumns trace_;

 private:
  mutable std::vector<double> zeros_;
};

bool reads_analysis(const sim::Expectation& e) {
  const auto names = sim::analysis_metric_names();
  return std::any_of(names.begin(), names.end(), [&](const std::string& n) { return e.expression.reads_value(n); });
}

// the analysis values an expectation may read (docs/testing.md lists them)
void add_analysis(const sim::ScenarioCase& c, std::map<std::string, double>& values) {
  const analysis::AnalysisReport r = analysis::analyze_case(c);
  values["delay_margin_s"] = r.sampled.margin;
  values["continuous_delay_margin_s"] = r.continuous.margin;
  values["configured_spectral_radius"] = r.configured_spectral_radius;
  values["configured_dead_time_stable"] = r.configured_stable ? 1.0 : 0.0;
  values["stick_slip_frequency_hz"] = r.stick_slip ? r.configured_frequency_hz : 0.0;
  // damping of the metrics axis (else the first axis the delayed force feeds back on)
  const std::string axis = c.metrics.axis >= 0 ? c.graph->axis_names()[static_cast<std::size_t>(c.metrics.axis)] : "";
  const analysis::AxisReport* chosen = nullptr;
  for (const auto& a : r.axes) {
    if (a.axis == axis || (axis.empty() && a.force_loop && !chosen)) chosen = &a;
  }
  if (chosen) {
    values["dominant_damping_ratio"] = chosen->dominant_damping_ratio;
    values["least_damping_ratio"] = chosen->least_damping_ratio;
  }
}

}  // namespace

CaseResult check_case(const sim::ScenarioCase& c, const std::atomic<bool>* cancel) {
  const auto start = std::chrono::steady_clock::now();
  CaseResult out;
  out.scenario = c.source;
  out.case_name = c.name;
  const bool needs_trace = std::any_of(c.expectations.begin(), c.expectations.end(),
                                       [](const sim::Expectation& e) { return !e.expression.windows().empty(); });
  const bool needs_analysis = std::any_of(c.expectations.begin(), c.expectations.end(), reads_analysis);

  RunContext context;
  try {
    sim::RunOptions options;
    if (needs_trace) options.trace_sink = &context.trace_;
    options.cancel = cancel;
    sim::RunResult run = sim::run_case(c, options);
    if (!run.completed) {
      out.cancelled = true;
      return out;
    }
    for (const auto& [name, value] : run.metrics) context.values_[name] = value;
  } catch (const std::exception& e) {
    out.run_error = fmt::format("the run failed: {}", e.what());
  }
  std::string analysis_error;
  if (needs_analysis && out.run_error.empty()) {
    try {
      add_analysis(c, context.values_);
    } catch (const std::exception& e) {
      analysis_error = fmt::format("the analysis failed: {}", e.what());
    }
  }

  for (const sim::Expectation& e : c.expectations) {
    ExpectationResult r;
    r.expression = e.expression.text();
    r.where = e.expression.source().start.to_string();
    if (!out.run_error.empty()) {
      r.measured = out.run_error;
    } else if (!analysis_error.empty() && reads_analysis(e)) {
      r.measured = analysis_error;
    } else {
      try {
        const ExpressionOutcome outcome = e.expression.check(context);
        r.pass = outcome.pass;
        r.measured = outcome.measured;
      } catch (const ExpressionError& error) {
        r.measured = error.what();
      }
    }
    out.expectations.push_back(std::move(r));
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return out;
}

}  // namespace mvdc::expect
