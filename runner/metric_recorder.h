// The metrics of one run as an observer of its ClosedLoop (runner/closed_loop.h): each step it
// appends what the metrics need to a MetricSeries (the force, sensed force and tool position on
// the metrics axis, the force integral's on/off, the commanded force, the tracking and path errors
// and the reference's speed, the friction force), reserved for the whole run, so on_step
// allocates nothing; at the end compute_metrics (runner/metrics.h) reduces the series.
//
//   ClosedLoop loop(scenario_case);
//   MetricRecorder recorder(loop);
//   loop.add_observer(recorder);
//   loop.run();
//   const Metrics m = recorder.metrics();
#pragma once

#include "runner/closed_loop.h"
#include "runner/metrics.h"
#include "scenario/scenario.h"

namespace mvdc::sim {

/// The graph axis the metrics judge: `metrics.axis`, or the graph's last axis.
int metrics_axis(const ScenarioCase& scenario);

/// The index of the observable NODE.FORCE.active.AXIS of the metrics axis (the first such), -1 if
/// the graph has none.
int active_observable_index(const Graph& graph, const ScenarioCase& scenario);

/// The index of the observable NODE.FORCE.desired.AXIS (a force_error_integral's commanded force)
/// of the metrics axis (given, or the last axis; the first such), -1 if the graph has none.
int desired_observable_index(const Graph& graph, const ScenarioCase& scenario);

class MetricRecorder : public StepObserver {
 public:
  /// For `loop`'s case, before its first step: resolves the metrics axis and observables and
  /// reserves the series for loop.steps() steps. `loop` must outlive the recorder.
  explicit MetricRecorder(const ClosedLoop& loop);

  /// Appends this step's entry of every series (no allocation).
  void on_step(const ClosedLoop& loop) override;

  int axis() const { return axis_; }  ///< the metrics axis (a graph axis)
  /// The graph observable that is the force integral's on/off on the metrics axis (-1: none).
  int active_observable() const { return active_observable_; }
  /// s, the first scheduled removal of an object present at the start (< 0: none).
  double loss_time() const { return input_.loss_time; }
  /// Whether the loop's tracked node has an axis besides the metrics axis (the path error's axes).
  bool has_path_axes() const { return path_axes_; }
  const MetricSeries& series() const { return series_; }

  // The reduction happens here, after the steps, not per step: the judged window ends where the
  // run's loss is, and a loss found in the force (metrics.loss_after) and the end of its fall are
  // known only from the steps after it. Both throw std::logic_error when the recorder missed
  // some of the loop's steps (attached after the first).

  /// s, the loss the metrics judge from the steps so far: loss_time(), or without one the first
  /// fall of the force to 0 at or after `metrics.loss_after` (< 0: none; docs/scenarios.md).
  double judged_loss_time() const;
  /// The summary metrics of the steps so far (docs/scenarios.md).
  Metrics metrics() const;

 private:
  void expect_every_step() const;

  const ClosedLoop& loop_;
  MetricsInput input_;
  int axis_ = 0;
  int active_observable_ = -1;
  int desired_observable_ = -1;  // NODE.FORCE.desired.AXIS: the commanded force on the metrics axis
  bool path_axes_ = false;
  bool tracked_turns_tool_ = false;  ///< the tracked node turns the tool: its orientation error is recorded
  MetricSeries series_;
};

}  // namespace mvdc::sim
