// Runs one scenario case through its ClosedLoop (runner/closed_loop.h), writing
// DIR/<case>/trace.csv, summary.json, trace.png, path.png (a moving reference) and effective.yaml
// (each atomically).
#pragma once

#include <atomic>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "runner/metrics.h"
#include "runner/plot.h"
#include "runner/plot_queue.h"
#include "runner/trace_sink.h"
#include "scenario/scenario.h"

namespace mvdc::sim {

struct RunOptions {
  std::string case_dir;                       ///< where this case's files go; empty: write nothing
  bool write_trace = true;                    ///< also subject to the scenario's outputs.trace
  bool write_plot = true;                     ///< also subject to outputs.plot
  bool progress = false;                      ///< a progress line on stderr
  const std::atomic<bool>* cancel = nullptr;  ///< stop early when set (nothing is written then)
  std::string title_note = {};                ///< added to the plot title (a sweep run's parameter values)
  TraceSink* trace_sink = nullptr;            ///< also receives every trace row, with or without case_dir
  /// When set, trace.png (and path.png) is drawn there (concurrently, after run_case returns; its note comes from
  /// PlotQueue::wait()) instead of before run_case returns.
  PlotQueue* plots = nullptr;
};

struct RunResult {
  std::string case_name;
  Metrics metrics;
  bool completed = false;  ///< false when cancelled
  std::string plot_note;   ///< why no plot was drawn, if none was
  long steps = 0;
  long fault_steps = 0;  ///< control steps that reported a fault
  /// run-time input writes the controller refused (Controller::rejected_inputs(): a `set:` value
  /// beyond its bound in a case that bypassed the load checks); each is limit bit 64 in the trace
  long rejected_inputs = 0;
};

/// summary.json of a run: its metrics, then `fault_steps` and `rejected_inputs` when not 0
/// (docs/scenarios.md).
std::string summary_json(const RunResult& result);

/// The trace.csv column names of a case (docs/scenarios.md), known before it runs.
std::vector<std::string> trace_columns(const ScenarioCase& scenario);

/// Whether some object of the case has friction (trace.csv then has the f_friction.* columns).
bool has_friction(const ScenarioCase& scenario);

/// The trace columns the case's `expect:` may read: trace_columns(), and for a frictionless case
/// also f_friction.* (which trace.csv leaves out; they read 0 there, exactly the friction force),
/// so that one scenario's conditions hold for every friction a sweep gives its objects.
std::vector<std::string> expectable_trace_columns(const ScenarioCase& scenario);
/// Whether `column` is one that expectable_trace_columns() adds to a frictionless case (f_friction.*).
bool is_friction_column(std::string_view column);

/// What path.png draws for a case (its plane's axes, the reference node; no file names), or
/// nothing when it draws none: the graph's first source node is not a `trajectory`, or it has
/// fewer than two of x, y, z besides the metrics axis for a graph of three or more (docs/scenarios.md).
std::optional<PathPlotRequest> path_plot(const ScenarioCase& scenario);

/// Throws std::runtime_error for a scenario that cannot start (e.g. unreachable initial pose) or
/// an output that cannot be written.
RunResult run_case(const ScenarioCase& scenario, const RunOptions& options);

}  // namespace mvdc::sim
