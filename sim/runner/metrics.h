// Force-control metrics of one run (summary.json / summary.csv; docs/scenarios.md defines each).
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace mvdc::sim {

/// The series the metrics are computed from, one entry per control step.
struct MetricSeries {
  std::vector<double> t;      ///< s
  std::vector<double> force;  ///< true contact force on the metrics axis, N
  std::vector<double>
      sensed_force;  ///< the force sensor's reading on that axis as the controller saw it (faults applied), N
  std::vector<double> position;  ///< tool position on the metrics axis, m
  std::vector<double> active;    ///< the force integral's on/off (empty if there is none)
  /// distance from the tool to the graph's first source node (its target or trajectory) on that
  /// node's axes, both at the step's instant, m (empty: not measured)
  std::vector<double> tracking_error;
};

struct MetricsInput {
  double desired_force = 0.0;  ///< N (sign: the project convention, environment on the tool)
  double settle_band = 0.02;   ///< fraction of |desired_force|
  double loss_time = -1.0;     ///< s, first contact-loss event (< 0: none)
};

/// Metrics as (name, value) in a fixed order; NaN means "does not apply" (null in JSON).
using Metrics = std::vector<std::pair<std::string, double>>;

Metrics compute_metrics(const MetricSeries& series, const MetricsInput& input);

/// {"name": value, ...} with NaN as null.
std::string metrics_to_json(const Metrics& metrics, const std::string& case_name);

}  // namespace mvdc::sim
