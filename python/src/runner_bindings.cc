// mvdc.run, mvdc.sweep, mvdc.analyze and mvdc.replay: run_case (the one closed loop, runner/closed_loop.h,
// plus its files), its sweeps, the analysis and the replay of a log (tools/replay.h), with
// the GIL released while they compute.
// python/mvdc/runs.py wraps their results.
#include <filesystem>

#include <fmt/format.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "analysis/analyze.h"
#include "framework/expression.h"
#include "python/src/bindings.h"
#include "python/src/graph_handle.h"
#include "python/src/interruptible.h"
#include "runner/atomic_file.h"
#include "runner/plot.h"
#include "runner/runner.h"
#include "runner/trace_sink.h"
#include "scenario/scenario.h"
#include "studies/distribution.h"
#include "studies/sweep.h"
#include "tools/replay.h"

namespace py = pybind11;
namespace fs = std::filesystem;

namespace mvdc::python {

namespace {

struct CaseRun {
  sim::RunResult result;
  sim::TraceColumns trace;
  std::string summary_json;
};

// The trace as a (columns, steps) array: row c is column c, contiguous.
py::array_t<double> trace_array(const sim::TraceColumns& t) {
  const std::size_t cols = t.columns().size(), rows = t.rows();
  py::array_t<double> out({static_cast<py::ssize_t>(cols), static_cast<py::ssize_t>(rows)});
  double* p = out.mutable_data();
  for (std::size_t c = 0; c < cols; ++c)
    for (std::size_t r = 0; r < rows; ++r) p[c * rows + r] = t.at(r, c);
  return out;
}

// Runs every selected case; with `out`, writes what `mvdc run --out` writes.
// Cancelled: the finished cases' files are kept (as by the CLI), no summary.csv.
std::vector<CaseRun> run_cases(const std::string& scenario, const std::vector<std::string>& cases,
                               const std::vector<std::string>& sets, const std::string& out, bool plot,
                               const std::atomic<bool>* cancel) {
  sim::ScenarioOptions options{parse_set_arguments(sets), cases};
  const bool write = !out.empty();
  std::string effective;  // from the same parse as the cases
  if (write) options.effective_yaml = &effective;
  auto loaded = sim::load_scenario(scenario, options);  // every error before any run
  if (write) {
    fs::create_directories(out);
    sim::write_file_atomically((fs::path(out) / "effective.yaml").string(), effective);
  }
  std::vector<CaseRun> runs(loaded.size());
  std::vector<sim::SweepRun> rows;
  std::vector<std::pair<std::string, std::string>> traces;
  for (std::size_t i = 0; i < loaded.size(); ++i) {
    sim::RunOptions ro;
    if (write) ro.case_dir = (fs::path(out) / loaded[i].name).string();
    ro.write_plot = plot;
    ro.trace_sink = &runs[i].trace;
    ro.cancel = cancel;
    runs[i].result = sim::run_case(loaded[i], ro);
    if (!runs[i].result.completed) return runs;
    runs[i].summary_json = sim::summary_json(runs[i].result);
    if (write) {
      traces.emplace_back(loaded[i].name, (fs::path(ro.case_dir) / "trace.csv").string());
      sim::SweepRun row;
      row.index = static_cast<long>(i);
      row.case_name = loaded[i].name;
      row.result = runs[i].result;
      rows.push_back(std::move(row));
    }
  }
  if (write) {
    sim::write_file_atomically((fs::path(out) / "summary.csv").string(), sim::sweep_summary_csv({}, rows, true));
    const auto& first = loaded.front();
    if (loaded.size() > 1 && plot && first.outputs.plot && first.outputs.trace) {
      const std::string axis =
          first.metrics.axis >= 0 ? first.graph->axis_names()[static_cast<std::size_t>(first.metrics.axis)] : "z";
      std::string error;
      sim::plot_force_comparison(traces, axis, first.metrics.desired_force, fs::path(scenario).filename().string(),
                                 (fs::path(out) / "comparison.png").string(), error);
    }
  }
  return runs;
}

}  // namespace

void bind_runner(py::module_& m) {
  m.def(
      "_run",
      [](const std::string& scenario, const std::vector<std::string>& cases, const std::vector<std::string>& sets,
         const std::string& out, bool plot) {
        const std::vector<CaseRun> runs = run_interruptible(
            [&](const std::atomic<bool>* cancel) { return run_cases(scenario, cases, sets, out, plot, cancel); });
        py::list results;
        for (const CaseRun& r : runs) {
          py::dict d;
          d["case"] = r.result.case_name;
          d["columns"] = r.trace.columns();
          d["data"] = trace_array(r.trace);
          d["summary_json"] = r.summary_json;
          d["steps"] = r.result.steps;
          d["fault_steps"] = r.result.fault_steps;
          d["plot_note"] = r.result.plot_note;
          results.append(d);
        }
        return results;
      },
      py::arg("scenario"), py::arg("cases"), py::arg("sets"), py::arg("out"), py::arg("plot"));

  m.def(
      "_sweep",
      [](const std::string& scenario, const std::vector<std::pair<std::string, std::vector<std::string>>>& params,
         int jobs, const std::vector<std::string>& sets, const std::vector<std::string>& cases, const std::string& out,
         bool traces, long samples, std::uint64_t seed, const std::vector<std::string>& dists,
         const std::string& criterion) {
        if (jobs < 1) throw py::value_error(fmt::format("sweep: jobs must be at least 1, found {}", jobs));
        sim::SweepOptions o;
        for (const auto& [path, values] : params) o.params.push_back(sim::SweepParam{path, values});
        o.scenario = sim::ScenarioOptions{parse_set_arguments(sets), cases};
        o.jobs = jobs;
        o.out_dir = out;
        o.traces = traces && !out.empty();
        o.progress = false;
        // Monte Carlo, as mvdc sweep --sample --seed --dist --criterion (docs/cluster.md)
        o.samples = samples;
        o.seed = seed;
        for (const auto& d : dists) o.dists.push_back(sim::parse_distribution(d));
        if (!criterion.empty())
          o.criterion = Expression::parse(criterion, ExpressionSource::command_line("--criterion", criterion));
        // cancelled: the finished runs go to out/summary.partial.csv, as with the CLI
        const std::vector<sim::SweepRun> runs = run_interruptible([&](const std::atomic<bool>* cancel) {
          o.cancel = cancel;
          return sim::run_sweep(scenario, o);
        });
        py::list rows;
        for (const sim::SweepRun& r : runs)
          rows.append(py::make_tuple(r.index, r.case_name, r.values, r.result.metrics, r.sample, r.draws, r.pass));
        return rows;
      },
      py::arg("scenario"), py::arg("params"), py::arg("jobs"), py::arg("sets"), py::arg("cases"), py::arg("out"),
      py::arg("traces"), py::arg("samples") = 0, py::arg("seed") = 1, py::arg("dists") = std::vector<std::string>{},
      py::arg("criterion") = std::string());

  m.def(
      "_replay",
      [](const std::string& log_path, const GraphHandle& graph, const std::string& out) {
        const std::string out_dir = out.empty() ? (fs::path(log_path).parent_path() / "replay").string() : out;
        std::vector<std::string> warnings;
        sim::ReplayResult r;
        {
          py::gil_scoped_release release;
          const sim::ReplayLog log = sim::ReplayLog::read(log_path, *graph.graph);  // LogError -> ValueError
          warnings = log.warnings();
          r = sim::replay(log, graph.graph, out_dir);
        }
        py::dict d;
        d["steps"] = r.steps;
        d["fault_steps"] = r.fault_steps;
        d["position"] = r.position;
        d["compared"] = r.compared;
        d["largest_difference"] = r.largest_difference;
        d["joint"] = r.joint;
        d["time"] = r.time;
        d["summary"] = sim::replay_summary(r);
        d["warnings"] = warnings;
        d["csv"] = (fs::path(out_dir) / "replay.csv").string();
        return d;
      },
      py::arg("log"), py::arg("graph"), py::arg("out"));

  m.def(
      "_analyze",
      [](const std::string& scenario, const std::vector<std::string>& cases, const std::vector<std::string>& sets,
         const std::string& at) {
        py::gil_scoped_release release;
        const analysis::AnalysisPoint point = analysis::parse_analysis_point(at);
        auto loaded = sim::load_scenario(scenario, sim::ScenarioOptions{parse_set_arguments(sets), cases});
        std::vector<analysis::AnalysisReport> reports;
        for (const auto& c : loaded) reports.push_back(analysis::analyze_case(c, point));
        return analysis::report_json(reports);
      },
      py::arg("scenario"), py::arg("cases"), py::arg("sets"), py::arg("at") = "last");
}

}  // namespace mvdc::python
