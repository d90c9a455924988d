// The one declaration of the run metrics: summary.json's (compute_metrics) and `mvdc analyze`'s
// that `expect:` may name, each once with its name, unit and definition. compute_metrics fills its
// values by these indices, summary_metric_names() / analysis_metric_names() and the expect: name
// checks read the names here, and docs/scenarios.md's metrics table is generated from them
// (metrics_markdown, a test keeps the page equal).
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>

namespace mvdc::sim::metric_schema {

struct Metric {
  std::string_view name;
  std::string_view unit;  ///< "" when it has none
  std::string_view description;
};

/// summary.json's metrics, in its order: the index of each in summary_metrics().
enum Summary : std::size_t {
  kDesiredForce,
  kPeakForce,
  kOvershootPercent,
  kSettlingTime,
  kSteadyStateError,
  kRipple,
  kLateRipple,
  kPeakImpactForce,
  kContactTime,
  kIntegralOnTime,
  kLossExcursionToward,
  kLossExcursionAway,
  kLossDisplacement50ms,
  kFinite,
  kContactLosses,
  kTrackingErrorMax,
  kTrackingErrorRms,
  kForceRmsErrorMotion,
  kForceMaxErrorMotion,
  kPathErrorRms,
  kFrictionForceMean,
  kOrientationTrackingErrorMax,
  kSummaryCount,
};

std::span<const Metric> summary_metrics();   ///< kSummaryCount entries, by Summary index
std::span<const Metric> analysis_metrics();  ///< `mvdc analyze`'s, in its order

/// docs/scenarios.md's summary metrics table: | metric | unit | definition |.
std::string metrics_markdown();
/// `page` with the lines between `<!-- generated: summary metrics -->` and the next
/// `<!-- end generated -->` replaced by that table. Throws std::invalid_argument without the marker.
std::string with_generated_metrics_table(std::string_view page);

}  // namespace mvdc::sim::metric_schema
