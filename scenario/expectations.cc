#include "scenario/expectations.h"

#include <fmt/format.h>

#include "runner/metric_schema.h"
#include "runner/metrics.h"

namespace mvdc::sim {

std::vector<std::string> summary_metric_names() {
  std::vector<std::string> out;
  for (const metric_schema::Metric& m : metric_schema::summary_metrics()) out.emplace_back(m.name);
  return out;
}

std::vector<std::string> analysis_metric_names() {
  std::vector<std::string> out;
  for (const metric_schema::Metric& m : metric_schema::analysis_metrics()) out.emplace_back(m.name);
  return out;
}

namespace {

void read_one(const ConfigNode& node, const ExpressionNames* names, double duration, std::vector<Expectation>& out,
              Diagnostics& d) {
  if (!node.is_scalar()) {
    d.error(node.mark(), node.path(),
            fmt::format("expected a condition such as 'settling_time < 1', found {}", node.describe()));
    return;
  }
  try {
    Expression e = Expression::parse(node.text(), ExpressionSource::yaml_scalar(node));
    const std::size_t before = d.size();
    e.check_is_condition(d);
    if (names) e.check_names(*names, d);
    if (duration > 0.0) e.check_windows(duration, d);
    if (d.size() == before) out.push_back({std::move(e), ""});
  } catch (const ConfigError& error) {
    for (const auto& diag : error.diagnostics()) d.error(diag.mark, diag.path, diag.message);
  }
}

}  // namespace

void read_expectations(const ConfigNode& node, const ExpressionNames* names, double duration,
                       std::vector<Expectation>& out, Diagnostics& d) {
  const std::size_t first = out.size();
  if (node.is_sequence()) {
    if (node.size() == 0) d.error(node.mark(), node.path(), "an empty list; give at least one condition");
    for (std::size_t i = 0; i < node.size(); ++i) read_one(node.at(i), names, duration, out, d);
  } else {
    read_one(node, names, duration, out, d);
  }
  for (std::size_t i = first; i < out.size(); ++i) out[i].scope = node.path();
}

}  // namespace mvdc::sim
