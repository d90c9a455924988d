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
  /// speed of that node at the step's instant, |dx| on its axes, m/s (empty: not measured)
  std::vector<double> reference_speed;
  /// tool minus that node on its axes except the metrics axis (the tangential path error), the
  /// distance, m (empty: not measured, or the node has no other axis)
  std::vector<double> path_error;
  /// |true friction force| (the tangential part of the contact force), N (empty: not measured)
  std::vector<double> friction_force;
  /// the commanded force on the metrics axis at each step (a force_error_integral's desired.<axis>,
  /// its schedule and set: ramps applied), N; empty: the constant MetricsInput::desired_force
  std::vector<double> desired_force;
  /// the angle between the tool orientation and that node's orientation, deg (empty: the node does
  /// not turn the tool)
  std::vector<double> orientation_error;
};

/// A step where the reference moves: its speed exceeds this, m/s.
inline constexpr double kMovingSpeed = 1e-6;

struct MetricsInput {
  double desired_force = 0.0;  ///< N (sign: the project convention, environment on the tool)
  double settle_band = 0.02;   ///< fraction of |desired_force|
  double loss_time = -1.0;     ///< s, first contact-loss event (< 0: none)
  /// s, without a loss_time: the loss is the first control instant at or after this where f falls
  /// from > 0 to 0, and the judged window ends where that fall leaves the settle band (< 0: none)
  double loss_after = -1.0;
};

/// s, the loss the metrics judge (docs/scenarios.md): `loss_time` when given, else the first fall
/// of f from > 0 to 0 at or after `loss_after` when that is given; < 0: none.
double judged_loss_time(const MetricSeries& series, const MetricsInput& input);

/// Metrics as (name, value) in a fixed order; NaN means "does not apply" (null in JSON).
using Metrics = std::vector<std::pair<std::string, double>>;

Metrics compute_metrics(const MetricSeries& series, const MetricsInput& input);

/// {"name": value, ...} with NaN as null.
std::string metrics_to_json(const Metrics& metrics, const std::string& case_name);

}  // namespace mvdc::sim
