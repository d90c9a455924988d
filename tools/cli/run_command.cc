#include "tools/cli/run_command.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <optional>
#include <thread>

#include <fmt/format.h>

#include "analysis/margin_warnings.h"
#include "runner/atomic_file.h"
#include "runner/metric_recorder.h"
#include "runner/plot.h"
#include "runner/plot_queue.h"
#include "runner/run_outputs.h"
#include "runner/runner.h"
#include "runner/view_page.h"
#include "scenario/scenario.h"
#include "studies/ordered_jobs.h"
#include "studies/sweep.h"

namespace mvdc::cli {

namespace {

namespace fs = std::filesystem;

double metric(const sim::Metrics& m, const std::string& name) {
  for (const auto& [k, v] : m)
    if (k == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

// The (t, f_ext.<axis>) pairs of the rows trace.csv keeps (every `every`-th step), for the comparison
// plot; with a commanded-force column (desired.<axis>), its (t, F_d) pairs too.
class ForceColumn : public sim::TraceSink {
 public:
  ForceColumn(std::string column, int every, std::string desired_column)
      : column_(std::move(column)), desired_column_(std::move(desired_column)), every_(std::max(1, every)) {}
  void begin(const std::vector<std::string>& columns, long steps) override {
    index_ = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), column_) - columns.begin());
    if (index_ >= columns.size()) throw std::runtime_error("no trace column " + column_);
    values_.reserve(2 * static_cast<std::size_t>(steps / every_ + 1));
    if (desired_column_.empty()) return;
    desired_index_ =
        static_cast<std::size_t>(std::find(columns.begin(), columns.end(), desired_column_) - columns.begin());
    if (desired_index_ >= columns.size()) throw std::runtime_error("no trace column " + desired_column_);
    desired_.reserve(values_.capacity());
  }
  void row(const std::vector<double>& values) override {
    if (step_++ % every_ != 0) return;
    values_.push_back(values[0]);
    values_.push_back(values[index_]);
    if (desired_column_.empty()) return;
    desired_.push_back(values[0]);
    desired_.push_back(values[desired_index_]);
  }
  std::vector<double> take() { return std::move(values_); }
  std::vector<double> take_desired() { return std::move(desired_); }

 private:
  std::string column_, desired_column_;
  long every_;
  long step_ = 0;
  std::size_t index_ = 0, desired_index_ = 0;
  std::vector<double> values_, desired_;
};

// The page of mvdc view (docs/viewer.md) of the cases' traces in run_dir, written to out_file
// (default RUN_DIR/view.html).
void write_view(const std::vector<sim::ScenarioCase>& cases, const std::string& run_dir, const std::string& title,
                const sim::ViewerBundle& bundle, std::string out_file) {
  if (out_file.empty()) out_file = (fs::path(run_dir) / "view.html").string();
  sim::write_file_atomically(out_file, sim::view_page(cases, run_dir, title, bundle));
  std::cout << "view in " << out_file << '\n';
}

class Run : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
    auto* cmd = app.add_subcommand("run", "simulate a scenario: DIR/<case>/trace.csv, summary.json, trace.png");
    cmd->add_option("scenario", scenario_, "scenario YAML file")->required();
    cmd->add_option("--set", sets_, "override PATH=VALUE before validation (repeatable)");
    cmd->add_option("--case", cases_, "run only this case (repeatable)");
    cmd->add_option("--out", out_dir_, "output directory (default out/<scenario>)");
    cmd->add_flag("--no-plot", no_plot_, "skip the PNG plots");
    cmd->add_flag("--view", view_page_, "also write DIR/view.html, the page of mvdc view");
    cmd->add_flag("--werror", werror_, "treat warnings as errors (exit status 2, nothing run)");
    cmd->add_option("--jobs,-j", jobs_, "cases (and plots) at a time; the outputs are the same for any value")
        ->check(CLI::Range(1, 256))
        ->capture_default_str();
    plugin_flags.add_to(cmd, false);
    return cmd;
  }

  int run() override {
    prepare();
    // the cases run on `jobs` threads, each with its own world and controller, and each case's plot
    // is drawn while other cases run (gnuplot is its own process), `jobs` at a time; the table and
    // the files are the same for any `jobs`: a case's line is printed once every earlier case's is
    sim::PlotQueue plots(jobs_);
    for (const auto& c : loaded_) width_ = std::max(width_, c.name.size());
    fmt::print("{:<{}} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "case", width_, "peak [N]", "settle [s]", "ss err [N]",
               "ripple [N]", "late p-p");
    std::fflush(stdout);
    outcomes_.resize(loaded_.size());
    sim::run_ordered(
        loaded_.size(), jobs_, [&](std::size_t i) { start_case(i, plots); }, [&](std::size_t i) { finish_case(i); },
        &g_cancel);
    if (interrupted_ || rows_.size() + failures_.size() < loaded_.size()) {  // a case never started
      std::cerr << "mvdc: interrupted; finished cases are kept in " << out_dir_ << '\n';
      return kExitInterrupted;
    }
    if (!failures_.empty()) {
      // the finished cases' table under a name that cannot pass for the whole run's
      const std::string partial = (fs::path(out_dir_) / "summary.partial.csv").string();
      sim::write_file_atomically(partial, sim::sweep_summary_csv({}, rows_, true));
      std::cerr << fmt::format("mvdc: {} of {} cases failed; the {} finished case{} are in {}\n", failures_.size(),
                               loaded_.size(), rows_.size(), rows_.size() == 1 ? "" : "s", partial);
      return 1;
    }
    print_motion_table();
    sim::write_file_atomically((fs::path(out_dir_) / "summary.csv").string(), sim::sweep_summary_csv({}, rows_, true));
    if (comparison_) {
      plots.submit("comparison plot", [&] {
        std::string error;
        sim::plot_force_comparison(traces_, force_axis_, loaded_.front().metrics.desired_force,
                                   fs::path(scenario_).filename().string(),
                                   (fs::path(out_dir_) / "comparison.png").string(), error, commanded_);
        return error;
      });
    }
    for (const auto& note : plots.wait()) std::cerr << "  " << note << '\n';
    std::cout << "outputs in " << out_dir_ << '\n';
    if (bundle_) write_view(loaded_, out_dir_, fs::path(scenario_).filename().string(), *bundle_, "");
    return 0;
  }

 private:
  struct Outcome {
    std::unique_ptr<ForceColumn> force;
    sim::RunResult result;
    std::string error;  // the case failed while running
  };

  // Every error before any run; then the output directory cleared and effective.yaml written.
  void prepare() {
    if (out_dir_.empty()) out_dir_ = (fs::path("out") / fs::path(scenario_).stem()).string();
    // --view: the bundle is read before anything runs, so that a missing one stops the run unstarted
    if (view_page_) bundle_ = sim::read_viewer_bundle(sim::viewer_bundle_dir());
    std::vector<Diagnostic> warnings;
    sim::ScenarioOptions options{parse_set_arguments(sets_), cases_};
    options.warnings = &warnings;
    std::string effective;  // from the same parse as the cases
    options.effective_yaml = &effective;
    loaded_ = sim::load_scenario(scenario_, options);  // every error before any run
    analysis::append_margin_warnings(loaded_, options.sets, warnings);
    report_warnings(warnings, werror_);
    check_writable(out_dir_);
    sim::clear_previous_run(out_dir_);  // an earlier run's plots and case folders go (docs/scenarios.md)
    sim::write_file_atomically((fs::path(out_dir_) / "effective.yaml").string(), effective);
    comparison_ = loaded_.size() > 1 && !no_plot_ && loaded_.front().outputs.plot && loaded_.front().outputs.trace;
    const auto& metrics_spec = loaded_.front().metrics;
    force_axis_ =
        metrics_spec.axis >= 0 ? loaded_.front().graph->axis_names()[static_cast<std::size_t>(metrics_spec.axis)] : "z";
  }

  // On a worker thread: case i runs.
  void start_case(std::size_t i, sim::PlotQueue& plots) {
    const auto& c = loaded_[i];
    Outcome& o = outcomes_[i];
    sim::RunOptions ro;
    ro.case_dir = (fs::path(out_dir_) / c.name).string();
    ro.progress = jobs_ == 1;  // one progress line at a time
    ro.write_plot = !no_plot_;
    ro.cancel = &g_cancel;
    ro.plots = &plots;
    const int desired = sim::desired_observable_index(*c.graph, c);
    o.force = std::make_unique<ForceColumn>(
        fmt::format("f_ext.{}", force_axis_), c.outputs.trace_every,
        desired >= 0 ? c.graph->observable_names()[static_cast<std::size_t>(desired)] : std::string());
    if (comparison_) ro.trace_sink = o.force.get();
    try {
      o.result = sim::run_case(c, ro);
    } catch (const std::exception& e) {
      o.error = e.what();  // the other cases still run and keep their outputs
    }
  }

  // In case order, on the main thread: case i's line of the table.
  void finish_case(std::size_t i) {
    const auto& c = loaded_[i];
    Outcome& o = outcomes_[i];
    if (!o.error.empty()) {
      failures_.push_back(fmt::format("case {}: {}", c.name, o.error));
      std::cerr << "mvdc: error: " << failures_.back() << '\n';
      return;
    }
    if (!o.result.completed) {
      interrupted_ = true;
      return;
    }
    if (interrupted_) return;
    if (!o.result.plot_note.empty() && !no_plot_) std::cerr << "  " << c.name << ": " << o.result.plot_note << '\n';
    fmt::print("{:<{}} {:>10.3f} {:>10.3f} {:>10.4f} {:>10.3f} {:>10.4f}\n", c.name, width_,
               metric(o.result.metrics, "peak_force"), metric(o.result.metrics, "settling_time"),
               metric(o.result.metrics, "steady_state_error"), metric(o.result.metrics, "ripple"),
               metric(o.result.metrics, "late_ripple"));
    std::fflush(stdout);
    traces_.push_back({c.name, o.force->take()});
    if (commanded_.label.empty()) {
      commanded_.time_force = o.force->take_desired();
      if (!commanded_.time_force.empty()) commanded_.label = c.name;
    }
    sim::SweepRun row;
    row.index = static_cast<long>(rows_.size());
    row.case_name = c.name;
    row.result = std::move(o.result);
    rows_.push_back(std::move(row));
  }

  // cases whose reference moves (a trajectory): the force while moving and the path (docs/scenarios.md)
  void print_motion_table() const {
    const auto moving = [](const sim::SweepRun& r) {
      return std::isfinite(metric(r.result.metrics, "path_error_rms"));
    };
    if (!std::any_of(rows_.begin(), rows_.end(), moving)) return;
    fmt::print("\nwhile the reference moves:\n{:<{}} {:>14} {:>14} {:>14} {:>8} {:>13}\n", "case", width_,
               "F rms err [N]", "F max err [N]", "path rms [mm]", "losses", "friction [N]");
    for (const auto& r : rows_) {
      if (!moving(r)) continue;
      fmt::print("{:<{}} {:>14.4f} {:>14.4f} {:>14.4f} {:>8.0f} {:>13.3f}\n", r.case_name, width_,
                 metric(r.result.metrics, "force_rms_error_motion"), metric(r.result.metrics, "force_max_error_motion"),
                 1e3 * metric(r.result.metrics, "path_error_rms"), metric(r.result.metrics, "contact_losses"),
                 metric(r.result.metrics, "friction_force_mean"));
    }
  }

  // the command line
  std::string scenario_, out_dir_;
  std::vector<std::string> sets_, cases_;
  bool no_plot_ = false, werror_ = false, view_page_ = false;
  int jobs_ = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1U, 256U));  // the machine's cores
  // the run
  std::optional<sim::ViewerBundle> bundle_;
  std::vector<sim::ScenarioCase> loaded_;
  bool comparison_ = false;
  std::string force_axis_;
  std::size_t width_ = 16;  // the case column fits the longest name
  std::vector<Outcome> outcomes_;
  std::vector<std::string> failures_;
  bool interrupted_ = false;
  std::vector<sim::SweepRun> rows_;
  std::vector<sim::ComparisonTrace> traces_;
  sim::ComparisonTrace commanded_;  // the first case's commanded force, when its graph says it
};

// mvdc view RUN_DIR: the cases of the run's effective.yaml (or of --scenario FILE).
class View : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags&) override {
    auto* cmd = app.add_subcommand(
        "view", "write one self-contained HTML page of a run: a 3-D replay with linked time plots (docs/viewer.md)");
    cmd->add_option("run_dir", run_dir_, "the output directory of mvdc run")->required();
    cmd->add_option("--out", out_file_, "the HTML file (default RUN_DIR/view.html)");
    cmd->add_option("--scenario", scenario_, "the scenario the run was made from (default RUN_DIR/effective.yaml)");
    return cmd;
  }
  int run() override {
    if (!fs::is_directory(run_dir_)) {
      std::cerr << fmt::format("{}: error: not a folder (give the output directory of mvdc run)\n", run_dir_);
      return kExitBadInput;
    }
    const bool from_run = scenario_.empty();
    if (from_run) scenario_ = (fs::path(run_dir_) / "effective.yaml").string();
    if (!fs::is_regular_file(scenario_)) {
      std::cerr << fmt::format(
          "{}: error: no effective.yaml (mvdc run writes one): give the scenario with --scenario\n", run_dir_);
      return kExitBadInput;
    }
    const auto bundle = sim::read_viewer_bundle(sim::viewer_bundle_dir());
    std::vector<Diagnostic> warnings;  // shown when the run was made
    sim::ScenarioOptions options;
    options.warnings = &warnings;
    std::vector<sim::ScenarioCase> cases;
    try {
      cases = sim::load_scenario(scenario_, options);
    } catch (const ConfigError&) {
      if (from_run) {
        std::cerr << "mvdc view: the run's effective.yaml does not load (below; a run made before mvdc wrote its "
                     "files' absolute paths names them relative to the scenario's folder): give the scenario with "
                     "--scenario FILE\n";
      }
      throw;
    }
    write_view(cases, run_dir_, fs::path(run_dir_).filename().string(), bundle, out_file_);
    return 0;
  }

 private:
  std::string run_dir_, scenario_, out_file_;
};

}  // namespace

std::unique_ptr<Command> run_command() { return std::make_unique<Run>(); }
std::unique_ptr<Command> view_command() { return std::make_unique<View>(); }

}  // namespace mvdc::cli
