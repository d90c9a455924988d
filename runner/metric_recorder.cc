#include "runner/metric_recorder.h"

#include <cmath>
#include <stdexcept>
#include <string>

#include <fmt/format.h>

#include "framework/task_frame.h"

namespace mvdc::sim {

namespace {
// The first observable whose name ends in `suffix`, -1 if none.
int observable_ending_in(const Graph& graph, const std::string& suffix) {
  for (std::size_t k = 0; k < graph.observable_names().size(); ++k) {
    const std::string& name = graph.observable_names()[k];
    if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      return static_cast<int>(k);
  }
  return -1;
}
}  // namespace

int metrics_axis(const ScenarioCase& c) { return c.metrics.axis >= 0 ? c.metrics.axis : c.graph->axes() - 1; }

int active_observable_index(const Graph& graph, const ScenarioCase& c) {
  const auto& axes = graph.axis_names();
  return observable_ending_in(
      graph, ".active." + (c.metrics.axis >= 0 ? axes[static_cast<std::size_t>(c.metrics.axis)] : std::string("?")));
}

int desired_observable_index(const Graph& graph, const ScenarioCase& c) {
  return observable_ending_in(graph, ".desired." + graph.axis_names()[static_cast<std::size_t>(metrics_axis(c))]);
}

MetricRecorder::MetricRecorder(const ClosedLoop& loop) : loop_(loop) {
  const ScenarioCase& c = loop.scenario();
  const Graph& graph = *c.graph;
  input_.desired_force = c.metrics.desired_force;
  input_.settle_band = c.metrics.settle_band;
  input_.loss_after = c.metrics.loss_after;
  for (const EventSpec& e : c.events) {
    if (e.action == EventSpec::Action::kRemove && c.objects[static_cast<std::size_t>(e.object_index)].present) {
      input_.loss_time = e.time;
      break;
    }
  }
  axis_ = metrics_axis(c);
  active_observable_ = active_observable_index(graph, c);
  desired_observable_ = desired_observable_index(graph, c);

  const auto n = static_cast<std::size_t>(loop.steps());
  series_.t.reserve(n);
  series_.force.reserve(n);
  series_.sensed_force.reserve(n);
  series_.position.reserve(n);
  if (active_observable_ >= 0) series_.active.reserve(n);
  if (desired_observable_ >= 0) series_.desired_force.reserve(n);
  if (loop.tracked_node() >= 0) {
    for (int a : graph.nodes()[static_cast<std::size_t>(loop.tracked_node())].axis_index)
      if (a != axis_) path_axes_ = true;
    series_.tracking_error.reserve(n);
    tracked_turns_tool_ = graph.nodes()[static_cast<std::size_t>(loop.tracked_node())].impl->turns_tool();
    if (tracked_turns_tool_) series_.orientation_error.reserve(n);
    series_.reference_speed.reserve(n);
    if (path_axes_) series_.path_error.reserve(n);
  }
  series_.friction_force.reserve(n);
}

void MetricRecorder::on_step(const ClosedLoop& loop) {
  const Graph& graph = *loop.scenario().graph;
  // the metrics axis is a graph axis: in the graph's task frame, when it has one
  const TaskFrame& frame = graph.task_frame();
  series_.t.push_back(loop.time());
  series_.force.push_back(frame.to_task(loop.true_force())[axis_]);
  series_.sensed_force.push_back(frame.to_task(loop.sensed_force())[axis_]);
  series_.position.push_back(loop.tool_position()[axis_]);
  const std::vector<double>& observables = loop.controller().state().observables;
  if (active_observable_ >= 0) series_.active.push_back(observables[static_cast<std::size_t>(active_observable_)]);
  if (desired_observable_ >= 0)
    series_.desired_force.push_back(observables[static_cast<std::size_t>(desired_observable_)]);
  if (loop.tracked_node() >= 0) {
    // the tool against its reference: the distance, its part off the metrics axis (the tangential
    // path error) and the reference's speed
    const GraphNode& node = graph.nodes()[static_cast<std::size_t>(loop.tracked_node())];
    const AxisVector& d = loop.reference_offset();
    const AxisVector& v = loop.reference_velocity();
    double tracking = 0.0, path = 0.0, speed = 0.0;
    for (int a = 0; a < node.axes(); ++a) {
      tracking += d[a] * d[a];
      if (node.axis_index[static_cast<std::size_t>(a)] != axis_) path += d[a] * d[a];
      speed += v[a] * v[a];
    }
    series_.tracking_error.push_back(std::sqrt(tracking));
    series_.reference_speed.push_back(std::sqrt(speed));
    if (path_axes_) series_.path_error.push_back(std::sqrt(path));
    if (tracked_turns_tool_) series_.orientation_error.push_back(loop.reference_orientation_error() * (180.0 / M_PI));
  }
  series_.friction_force.push_back(loop.true_friction_force_world().norm());
}

void MetricRecorder::expect_every_step() const {
  if (series_.t.size() != static_cast<std::size_t>(loop_.steps_done())) {
    throw std::logic_error(fmt::format("MetricRecorder: saw {} of the loop's {} steps (attached after the first)",
                                       series_.t.size(), loop_.steps_done()));
  }
}

double MetricRecorder::judged_loss_time() const {
  expect_every_step();
  return sim::judged_loss_time(series_, input_);
}

Metrics MetricRecorder::metrics() const {
  expect_every_step();
  return compute_metrics(series_, input_);
}

}  // namespace mvdc::sim
