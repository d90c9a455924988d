// mvdc: validate, list, run, sweep, analyze and test controller graphs and scenarios.
// Exit status: 0 success, 2 bad input (every error as FILE:LINE:COL: error: KEY.PATH: message),
// 1 any other failure (for `mvdc test`: an unmet expectation), 130 interrupted (SIGINT; finished
// cases are kept whole).
#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <thread>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include "framework/graph_builder.h"
#include "framework/graph_printer.h"
#include "framework/overrides.h"
#include "framework/plugin_api.h"
#include "framework/plugin_policy.h"
#include "framework/reference_doc.h"
#include "layers/builtins.h"
#include "sim/analysis/commands.h"
#include "sim/analysis/margin_warnings.h"
#include "sim/design/design_command.h"
#include "sim/design/design_keys.h"
#include "sim/design/design_spec.h"
#include "sim/expect/test_command.h"
#include "sim/runner/atomic_file.h"
#include "sim/runner/check_signs.h"
#include "sim/runner/closed_loop.h"
#include "sim/runner/identify_tool.h"
#include "sim/runner/ordered_jobs.h"
#include "sim/runner/pass_rate.h"
#include "sim/runner/plot.h"
#include "sim/runner/replay.h"
#include "sim/runner/rt_check.h"
#include "sim/runner/run_outputs.h"
#include "sim/runner/runner.h"
#include "sim/runner/scenario.h"
#include "sim/runner/scenario_keys.h"
#include "sim/runner/sweep.h"
#include "sim/runner/view_page.h"

namespace {

namespace fs = std::filesystem;
constexpr int kExitBadInput = 2;
constexpr int kExitInterrupted = 130;

std::atomic<bool> g_cancel{false};
extern "C" void on_sigint(int) { g_cancel.store(true); }

bool is_scenario(const std::string& file) { return mvdc::sim::is_scenario_root(mvdc::load_yaml_file(file)); }

// A design spec (docs/design.md) has `requirements:`, which no graph or scenario has.
bool is_design_spec(const std::string& file) {
  const mvdc::ConfigNode root = mvdc::load_yaml_file(file);
  return root.is_map() && root.find("requirements") && !mvdc::sim::is_scenario_root(root);
}

// Prints the warnings on stderr (`FILE:LINE:COL: warning: ...`), or with --werror throws them as
// errors (exit status 2, nothing run or written).
void report_warnings(const std::vector<mvdc::Diagnostic>& warnings, bool werror) {
  if (werror && !warnings.empty()) {
    std::vector<mvdc::Diagnostic> errors = warnings;
    for (auto& e : errors) e.warning = false;
    throw mvdc::ConfigError(std::move(errors));
  }
  for (const auto& w : warnings) std::cerr << w.to_string() << '\n';
}

// The plugin flags of every command that reads graphs (docs/plugins.md, "Trust").
struct PluginFlags {
  std::vector<std::string> trust;  // --trust DIR
  bool trust_graph_dir = false;
  bool no_plugins = false;

  void add_to(CLI::App* command, bool inspection) {
    command->add_option("--trust", trust, "load plugins given by path from this directory too (repeatable)");
    command->add_flag("--trust-graph-dir", trust_graph_dir,
                      "load plugins given by path from the graph file's own directory too");
    if (inspection) {
      command->add_flag("--no-plugins", no_plugins,
                        "load no plugin library; check everything else and note the types of plugins");
    }
  }
  // The environment's policy (MVDC_PLUGIN_PATH, MVDC_TRUSTED_DIRS) with these flags.
  mvdc::PluginPolicy policy() const {
    mvdc::PluginPolicy p = mvdc::PluginPolicy::from_environment();
    p.trusted_dirs.insert(p.trusted_dirs.end(), trust.begin(), trust.end());
    p.trust_graph_dir = trust_graph_dir;
    p.load = !no_plugins;
    return p;
  }
};

// The log and graph options of the commands that drive a graph from a recorded log (replay,
// identify-tool, check-signs): LOG, --graph (a graph file or a scenario), --case, --set.
struct LogGraphOptions {
  std::string log;
  std::string graph;
  std::vector<std::string> sets;
  std::vector<std::string> cases;

  void add_to(CLI::App* command, const std::string& log_help, bool graph_required, const std::string& graph_help) {
    command->add_option("log", log, log_help)->required();
    auto* g = command->add_option("--graph", graph, graph_help);
    if (graph_required) g->required();
    command->add_option("--case", cases, "the scenario's case whose controller to use (one)");
    command->add_option("--set", sets, "override PATH=VALUE in the graph or scenario file (repeatable)");
  }
};

// A graph file with --set PATH=VALUE overrides applied (framework/graph_builder.h).
std::shared_ptr<const mvdc::Graph> load_graph_with_sets(const std::string& file, const std::vector<std::string>& sets,
                                                        std::vector<mvdc::Diagnostic>* warnings = nullptr) {
  return mvdc::load_graph_file_with_sets(file, sets, mvdc::builtin_registry(), mvdc::default_plugin_policy(), warnings);
}

// "1 type" / "2 types" of plugins not loaded.
std::string types_not_loaded(std::size_t n) { return fmt::format("{} type{}", n, n == 1 ? "" : "s"); }

std::string warning_count(const std::vector<mvdc::Diagnostic>& warnings) {
  return warnings.empty() ? std::string()
                          : fmt::format(", {} warning{}", warnings.size(), warnings.size() == 1 ? "" : "s");
}

int validate(const std::vector<std::string>& files, const std::vector<std::string>& sets, bool werror) {
  int status = 0;
  for (const auto& file : files) {
    try {
      if (is_design_spec(file)) {  // its scenario is read with the spec's own set:, not --set
        std::vector<mvdc::Diagnostic> warnings;
        const mvdc::design::DesignSpec spec = mvdc::design::load_design_spec(file, &warnings);
        report_warnings(warnings, werror);
        std::size_t points = 1;
        for (const auto& p : spec.parameters) points *= p.values().size();
        std::cout << file << ": ok (design spec, " << points << (points == 1 ? " point" : " points")
                  << warning_count(warnings) << ")\n";
      } else if (is_scenario(file)) {
        std::vector<mvdc::Diagnostic> warnings;
        mvdc::sim::ScenarioOptions options;
        options.sets = sets;
        options.warnings = &warnings;
        auto cases = mvdc::sim::load_scenario(file, options);
        mvdc::analysis::append_margin_warnings(cases, sets, warnings);
        report_warnings(warnings, werror);
        const auto unbuilt = std::count_if(cases.begin(), cases.end(), [](const auto& c) { return !c.graph; });
        if (unbuilt > 0) {
          std::cout << file << ": ok without its plugins (scenario, " << cases.size()
                    << (cases.size() == 1 ? " case" : " cases") << "; the controller of " << unbuilt
                    << " uses types of plugins not loaded, not checked)\n";
          continue;
        }
        std::cout << file << ": ok (scenario, " << cases.size() << (cases.size() == 1 ? " case" : " cases")
                  << warning_count(warnings) << ")\n";
      } else {
        std::vector<mvdc::Diagnostic> warnings;
        auto graph = load_graph_with_sets(file, sets, &warnings);
        report_warnings(warnings, werror);
        if (graph)
          std::cout << file << ": ok (graph, " << graph->nodes().size() << " nodes" << warning_count(warnings) << ")\n";
        else
          std::cout << file << ": ok without its plugins (graph; " << types_not_loaded(warnings.size())
                    << " of plugins not loaded, not checked)\n";
      }
    } catch (const mvdc::ConfigError& e) {
      std::cerr << e.what() << '\n';
      status = kExitBadInput;
    }
  }
  return status;
}

int print_graph(const std::string& file, const std::vector<std::string>& sets, bool dot) {
  if (is_scenario(file)) {
    const mvdc::ConfigNode root = mvdc::load_yaml_file(file);
    const auto controller = root.find("controller");
    const std::string hint =
        controller && controller->is_scalar()
            ? fmt::format(": its controller is {} (relative to the scenario's folder)", controller->text())
            : std::string(" (mvdc validate checks a scenario)");
    throw mvdc::ConfigError(
        {mvdc::Diagnostic{mvdc::SourceMark{std::make_shared<const std::string>(file), 0, 0}, "",
                          "a scenario, not a controller graph; mvdc graph prints a graph file" + hint}});
  }
  std::vector<mvdc::Diagnostic> warnings;
  auto graph = load_graph_with_sets(file, sets, &warnings);
  if (!graph) {
    report_warnings(warnings, false);
    std::cout << file << ": not built: " << types_not_loaded(warnings.size()) << " of plugins not loaded\n";
    return 0;
  }
  std::cout << (dot ? mvdc::graph_to_dot(*graph) : mvdc::graph_to_text(*graph));
  return 0;
}

// Fails early, before any run, when the output directory cannot be written.
void check_writable(const std::string& dir) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(fmt::format("cannot create output directory '{}': {}", dir, ec.message()));
  mvdc::sim::AtomicFile probe((fs::path(dir) / ".write-test").string());
}

std::string default_out_dir(const std::string& scenario) {
  return (fs::path("out") / fs::path(scenario).stem()).string();
}

double metric(const mvdc::sim::Metrics& m, const std::string& name) {
  for (const auto& [k, v] : m)
    if (k == name) return v;
  return std::numeric_limits<double>::quiet_NaN();
}

// The (t, f_ext.<axis>) pairs of the rows trace.csv keeps (every `every`-th step), for the comparison
// plot; with a commanded-force column (desired.<axis>), its (t, F_d) pairs too.
class ForceColumn : public mvdc::sim::TraceSink {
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
void write_view(const std::vector<mvdc::sim::ScenarioCase>& cases, const std::string& run_dir, const std::string& title,
                const mvdc::sim::ViewerBundle& bundle, std::string out_file) {
  if (out_file.empty()) out_file = (fs::path(run_dir) / "view.html").string();
  mvdc::sim::write_file_atomically(out_file, mvdc::sim::view_page(cases, run_dir, title, bundle));
  std::cout << "view in " << out_file << '\n';
}

// mvdc view RUN_DIR: the cases of the run's effective.yaml (or of --scenario FILE).
int view(const std::string& run_dir, std::string scenario, const std::string& out_file) {
  if (!fs::is_directory(run_dir)) {
    std::cerr << fmt::format("{}: error: not a folder (give the output directory of mvdc run)\n", run_dir);
    return kExitBadInput;
  }
  const bool from_run = scenario.empty();
  if (from_run) scenario = (fs::path(run_dir) / "effective.yaml").string();
  if (!fs::is_regular_file(scenario)) {
    std::cerr << fmt::format("{}: error: no effective.yaml (mvdc run writes one): give the scenario with --scenario\n",
                             run_dir);
    return kExitBadInput;
  }
  const auto bundle = mvdc::sim::read_viewer_bundle(mvdc::sim::viewer_bundle_dir());
  std::vector<mvdc::Diagnostic> warnings;  // shown when the run was made
  mvdc::sim::ScenarioOptions options;
  options.warnings = &warnings;
  std::vector<mvdc::sim::ScenarioCase> cases;
  try {
    cases = mvdc::sim::load_scenario(scenario, options);
  } catch (const mvdc::ConfigError&) {
    if (from_run) {
      std::cerr << "mvdc view: the run's effective.yaml names its files relative to the scenario's folder: give "
                   "the scenario with --scenario FILE\n";
    }
    throw;
  }
  write_view(cases, run_dir, fs::path(run_dir).filename().string(), bundle, out_file);
  return 0;
}

int run(const std::string& scenario, const std::vector<std::string>& sets, const std::vector<std::string>& cases,
        std::string out_dir, bool no_plot, bool werror, int jobs, bool view_page) {
  if (out_dir.empty()) out_dir = default_out_dir(scenario);
  // --view: the bundle is read before anything runs, so that a missing one stops the run unstarted
  std::optional<mvdc::sim::ViewerBundle> bundle;
  if (view_page) bundle = mvdc::sim::read_viewer_bundle(mvdc::sim::viewer_bundle_dir());
  std::vector<mvdc::Diagnostic> warnings;
  mvdc::sim::ScenarioOptions options{sets, cases};
  options.warnings = &warnings;
  std::string effective;  // from the same parse as the cases
  options.effective_yaml = &effective;
  auto loaded = mvdc::sim::load_scenario(scenario, options);  // every error before any run
  mvdc::analysis::append_margin_warnings(loaded, sets, warnings);
  report_warnings(warnings, werror);
  check_writable(out_dir);
  mvdc::sim::clear_previous_run(out_dir);  // an earlier run's plots and case folders go (docs/scenarios.md)
  mvdc::sim::write_file_atomically((fs::path(out_dir) / "effective.yaml").string(), effective);
  std::vector<mvdc::sim::SweepRun> rows;
  std::vector<mvdc::sim::ComparisonTrace> traces;
  mvdc::sim::ComparisonTrace commanded;  // the first case's commanded force, when its graph says it
  const bool comparison = loaded.size() > 1 && !no_plot && loaded.front().outputs.plot && loaded.front().outputs.trace;
  const auto& metrics_spec = loaded.front().metrics;
  const std::string force_axis =
      metrics_spec.axis >= 0 ? loaded.front().graph->axis_names()[static_cast<std::size_t>(metrics_spec.axis)] : "z";
  // the cases run on `jobs` threads, each with its own world and controller, and each case's plot
  // is drawn while other cases run (gnuplot is its own process), `jobs` at a time; the table and
  // the files are the same for any `jobs`: a case's line is printed once every earlier case's is
  mvdc::sim::PlotQueue plots(jobs);
  std::size_t width = 16;  // the case column fits the longest name
  for (const auto& c : loaded) width = std::max(width, c.name.size());
  fmt::print("{:<{}} {:>10} {:>10} {:>10} {:>10} {:>10}\n", "case", width, "peak [N]", "settle [s]", "ss err [N]",
             "ripple [N]", "late p-p");
  std::fflush(stdout);
  struct Outcome {
    std::unique_ptr<ForceColumn> force;
    mvdc::sim::RunResult result;
    std::string error;  // the case failed while running
  };
  std::vector<Outcome> outcomes(loaded.size());
  std::vector<std::string> failures;
  bool interrupted = false;
  mvdc::sim::run_ordered(
      loaded.size(), jobs,
      [&](std::size_t i) {
        const auto& c = loaded[i];
        Outcome& o = outcomes[i];
        mvdc::sim::RunOptions ro;
        ro.case_dir = (fs::path(out_dir) / c.name).string();
        ro.progress = jobs == 1;  // one progress line at a time
        ro.write_plot = !no_plot;
        ro.cancel = &g_cancel;
        ro.plots = &plots;
        const int desired = mvdc::sim::desired_observable_index(*c.graph, c);
        o.force = std::make_unique<ForceColumn>(
            fmt::format("f_ext.{}", force_axis), c.outputs.trace_every,
            desired >= 0 ? c.graph->observable_names()[static_cast<std::size_t>(desired)] : std::string());
        if (comparison) ro.trace_sink = o.force.get();
        try {
          o.result = mvdc::sim::run_case(c, ro);
        } catch (const std::exception& e) {
          o.error = e.what();  // the other cases still run and keep their outputs
        }
      },
      [&](std::size_t i) {
        const auto& c = loaded[i];
        Outcome& o = outcomes[i];
        if (!o.error.empty()) {
          failures.push_back(fmt::format("case {}: {}", c.name, o.error));
          std::cerr << "mvdc: error: " << failures.back() << '\n';
          return;
        }
        if (!o.result.completed) {
          interrupted = true;
          return;
        }
        if (interrupted) return;
        if (!o.result.plot_note.empty() && !no_plot) std::cerr << "  " << c.name << ": " << o.result.plot_note << '\n';
        fmt::print("{:<{}} {:>10.3f} {:>10.3f} {:>10.4f} {:>10.3f} {:>10.4f}\n", c.name, width,
                   metric(o.result.metrics, "peak_force"), metric(o.result.metrics, "settling_time"),
                   metric(o.result.metrics, "steady_state_error"), metric(o.result.metrics, "ripple"),
                   metric(o.result.metrics, "late_ripple"));
        std::fflush(stdout);
        traces.push_back({c.name, o.force->take()});
        if (commanded.label.empty()) {
          commanded.time_force = o.force->take_desired();
          if (!commanded.time_force.empty()) commanded.label = c.name;
        }
        mvdc::sim::SweepRun row;
        row.index = static_cast<long>(rows.size());
        row.case_name = c.name;
        row.result = std::move(o.result);
        rows.push_back(std::move(row));
      },
      &g_cancel);
  if (interrupted || rows.size() + failures.size() < loaded.size()) {  // a case never started
    std::cerr << "mvdc: interrupted; finished cases are kept in " << out_dir << '\n';
    return kExitInterrupted;
  }
  if (!failures.empty()) {
    // the finished cases' table under a name that cannot pass for the whole run's
    const std::string partial = (fs::path(out_dir) / "summary.partial.csv").string();
    mvdc::sim::write_file_atomically(partial, mvdc::sim::sweep_summary_csv({}, rows, true));
    std::cerr << fmt::format("mvdc: {} of {} cases failed; the {} finished case{} are in {}\n", failures.size(),
                             loaded.size(), rows.size(), rows.size() == 1 ? "" : "s", partial);
    return 1;
  }
  // cases whose reference moves (a trajectory): the force while moving and the path (docs/scenarios.md)
  const auto moving = [](const mvdc::sim::SweepRun& r) {
    return std::isfinite(metric(r.result.metrics, "path_error_rms"));
  };
  if (std::any_of(rows.begin(), rows.end(), moving)) {
    fmt::print("\nwhile the reference moves:\n{:<{}} {:>14} {:>14} {:>14} {:>8} {:>13}\n", "case", width,
               "F rms err [N]", "F max err [N]", "path rms [mm]", "losses", "friction [N]");
    for (const auto& r : rows) {
      if (!moving(r)) continue;
      fmt::print("{:<{}} {:>14.4f} {:>14.4f} {:>14.4f} {:>8.0f} {:>13.3f}\n", r.case_name, width,
                 metric(r.result.metrics, "force_rms_error_motion"), metric(r.result.metrics, "force_max_error_motion"),
                 1e3 * metric(r.result.metrics, "path_error_rms"), metric(r.result.metrics, "contact_losses"),
                 metric(r.result.metrics, "friction_force_mean"));
    }
  }
  mvdc::sim::write_file_atomically((fs::path(out_dir) / "summary.csv").string(),
                                   mvdc::sim::sweep_summary_csv({}, rows, true));
  if (comparison) {
    plots.submit("comparison plot", [&] {
      std::string error;
      mvdc::sim::plot_force_comparison(traces, force_axis, metrics_spec.desired_force,
                                       fs::path(scenario).filename().string(),
                                       (fs::path(out_dir) / "comparison.png").string(), error, commanded);
      return error;
    });
  }
  for (const auto& note : plots.wait()) std::cerr << "  " << note << '\n';
  std::cout << "outputs in " << out_dir << '\n';
  if (bundle) write_view(loaded, out_dir, fs::path(scenario).filename().string(), *bundle, "");
  return 0;
}

// --sample N --seed S --dist PATH=NAME(ARGS)... of `mvdc sweep` (docs/cluster.md)
struct MonteCarloArgs {
  long samples = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> dists;
  std::string criterion;
};

int sweep(const std::string& scenario, const std::vector<std::string>& params, const std::vector<std::string>& sets,
          const std::vector<std::string>& cases, int jobs, const std::string& shard, std::string out_dir, bool traces,
          const MonteCarloArgs& monte_carlo, bool werror) {
  if (out_dir.empty()) out_dir = (fs::path("out") / (fs::path(scenario).stem().string() + "_sweep")).string();
  mvdc::sim::SweepOptions o;
  for (const auto& p : params) o.params.push_back(mvdc::sim::parse_sweep_param(p));
  o.scenario = {sets, cases};
  o.jobs = jobs;
  if (!shard.empty()) std::tie(o.shard, o.shards) = mvdc::sim::parse_shard(shard);
  o.out_dir = out_dir;
  o.traces = traces;
  o.samples = monte_carlo.samples;
  o.seed = monte_carlo.seed;
  for (const auto& d : monte_carlo.dists) o.dists.push_back(mvdc::sim::parse_distribution(d));
  if (!monte_carlo.criterion.empty()) {
    o.criterion = mvdc::Expression::parse(monte_carlo.criterion,
                                          mvdc::ExpressionSource::command_line("--criterion", monte_carlo.criterion));
  }
  o.cancel = &g_cancel;
  // after every run is validated, before the first starts
  o.on_warnings = [werror, out_dir](const std::vector<mvdc::Diagnostic>& warnings) {
    report_warnings(warnings, werror);
    check_writable(out_dir);
  };
  std::vector<mvdc::sim::SweepRun> runs;
  try {
    runs = mvdc::sim::run_sweep(scenario, o);
  } catch (const mvdc::sim::SweepFailure& e) {
    std::cerr << "mvdc: error: " << e.what() << '\n';
    return 1;
  }
  auto count = [](std::size_t n) { return fmt::format("{} run{}", n, n == 1 ? "" : "s"); };
  if (g_cancel.load()) {
    std::cerr << "mvdc: interrupted; the " << count(runs.size()) << " finished are in "
              << (fs::path(out_dir) / "summary.partial.csv").string() << '\n';
    return kExitInterrupted;
  }
  std::cout << count(runs.size()) << "; summary in " << (fs::path(out_dir) / "summary.csv").string() << '\n';
  if (o.criterion && o.shards == 1) {
    std::cout << "criterion: " << o.criterion->text() << '\n'
              << mvdc::sim::pass_rate_text(mvdc::sim::pass_rate_csv(
                     mvdc::sim::sweep_summary_csv(o.params, runs, true, o.dists, true), o.params.size()));
  }
  return 0;
}

// mvdc replay (docs/replay.md): the graph of a graph file, or of a scenario's one (or --case) case.
std::shared_ptr<const mvdc::Graph> replay_graph(const std::string& file, const std::vector<std::string>& sets,
                                                const std::vector<std::string>& cases) {
  if (!is_scenario(file)) {
    if (!cases.empty()) {
      throw mvdc::ConfigError({mvdc::Diagnostic{mvdc::SourceMark{std::make_shared<const std::string>(file), 0, 0}, "",
                                                "a graph file has no cases (--case is for a scenario file)"}});
    }
    return load_graph_with_sets(file, sets);
  }
  std::vector<mvdc::Diagnostic> warnings;
  mvdc::sim::ScenarioOptions options{sets, cases};
  options.warnings = &warnings;
  const auto loaded = mvdc::sim::load_scenario(file, options);
  report_warnings(warnings, false);
  if (loaded.size() > 1) {
    std::string names;
    for (const auto& c : loaded) names += (names.empty() ? "" : ", ") + c.name;
    throw mvdc::ConfigError(
        {mvdc::Diagnostic{mvdc::SourceMark{std::make_shared<const std::string>(file), 0, 0}, "",
                          fmt::format("{} cases ({}): choose one with --case", loaded.size(), names)}});
  }
  const mvdc::sim::ScenarioCase& c = loaded.front();
  for (const auto& e : c.events) {
    if (e.action != mvdc::sim::EventSpec::Action::kSet) continue;
    std::cerr << fmt::format(
        "{}: warning: case {}: its set: events (the first at t = {} s) are not in a log: replay does not apply them\n",
        file, c.name, e.time);
    break;
  }
  return c.graph;
}

int replay(const LogGraphOptions& o, std::string out_dir, const double* tolerance) {
  const std::string& log_file = o.log;
  const auto graph = replay_graph(o.graph, o.sets, o.cases);
  const mvdc::sim::ReplayLog log = mvdc::sim::ReplayLog::read(log_file, *graph);
  for (const std::string& warning : log.warnings()) std::cerr << warning << '\n';
  if (tolerance && !log.has_torque() && !log.has_position()) {
    throw mvdc::sim::LogError(fmt::format(
        "{}:1: error: --tolerance needs the recorded commands, tau.<j> or q_cmd.<j>: the log has neither", log_file));
  }
  if (out_dir.empty()) out_dir = (fs::path(log_file).parent_path() / "replay").string();
  const mvdc::sim::ReplayResult result = mvdc::sim::replay(log, graph, out_dir);
  std::cout << mvdc::sim::replay_summary(result) << '\n' << "replay.csv in " << out_dir << '\n';
  if (!tolerance) return 0;
  if (result.compared.empty()) {
    std::cerr << fmt::format("mvdc: error: --tolerance: the graph commands joint {}, and the log has no {}.<j>\n",
                             result.position ? "positions" : "torques", result.position ? "q_cmd" : "tau");
    return kExitBadInput;
  }
  if (result.largest_difference > *tolerance) {
    std::cerr << fmt::format("replay: the largest difference {:.3g} exceeds --tolerance {}\n",
                             result.largest_difference, *tolerance);
    return 1;
  }
  return 0;
}

// mvdc identify-tool (docs/hardware.md): the tool's mass, centre of mass and the sensor bias.
int identify_tool(const LogGraphOptions& o) {
  std::shared_ptr<const mvdc::Graph> graph;
  if (!o.graph.empty()) graph = replay_graph(o.graph, o.sets, o.cases);
  const auto result = mvdc::sim::identify_tool_from_log(o.log, graph.get());
  std::cout << mvdc::sim::tool_identification_report(o.log, result);
  return 0;
}

// mvdc check-signs (docs/hardware.md): does the conditioned force follow a push by hand on each axis?
// Exit status 1 when a pushed axis is wrong (or none was pushed).
int check_signs(const LogGraphOptions& o) {
  const auto graph = replay_graph(o.graph, o.sets, o.cases);
  const mvdc::sim::ReplayLog log = mvdc::sim::ReplayLog::read(o.log, *graph);
  const mvdc::sim::SignCheck check = mvdc::sim::check_signs(log, graph);
  std::cout << mvdc::sim::sign_check_report(o.log, check);
  return check.right() ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  // `mvdc --version` alone answers before the command line is set up (docs/performance.md)
  const std::string version = fmt::format("mvdc {} (plugin ABI {})", MVDC_VERSION, mvdc::kPluginAbiVersion);
  if (argc == 2 && std::string_view(argv[1]) == "--version") return std::puts(version.c_str()) < 0 ? 1 : 0;
#if defined(__GLIBC__)
  // Every case builds and frees a Bullet world and a few MB of buffers: keep freed memory in the
  // process for the next case (and the other worker threads) rather than unmapping it and faulting
  // it in again (about 10 % of a short `mvdc run`, docs/performance.md).
  mallopt(M_MMAP_THRESHOLD, 32 << 20);
  mallopt(M_TRIM_THRESHOLD, 256 << 20);
#endif
  CLI::App app{"mvdc: force control with multiple virtual dynamics"};
  app.require_subcommand(1);
  app.set_version_flag("--version", version, "print the version and the plugin ABI version, and exit");
  bool werror = false;
  PluginFlags plugin_flags;

  std::vector<std::string> validate_files;
  auto* validate_cmd =
      app.add_subcommand("validate", "check graph and scenario files; every error as FILE:LINE:COL, exit status 2");
  validate_cmd->add_option("files", validate_files, "YAML files")->required();
  validate_cmd->add_flag("--werror", werror, "treat warnings as errors (exit status 2)");
  std::vector<std::string> validate_sets;
  validate_cmd->add_option("--set", validate_sets, "override PATH=VALUE before validation, in every file (repeatable)");
  plugin_flags.add_to(validate_cmd, true);

  std::string graph_file;
  bool dot = false;
  auto* graph_cmd = app.add_subcommand("graph", "print the resolved graph in evaluation order with every parameter");
  graph_cmd->add_option("file", graph_file, "graph YAML file")->required();
  graph_cmd->add_flag("--dot", dot, "print Graphviz dot instead");
  std::vector<std::string> graph_sets;
  graph_cmd->add_option("--set", graph_sets, "override PATH=VALUE before building (repeatable)");
  plugin_flags.add_to(graph_cmd, true);

  auto* reference_cmd = app.add_subcommand(
      "reference", "print the YAML reference (Markdown): graph and scenario keys, every built-in type");
  reference_cmd->add_flag("--no-plugins", plugin_flags.no_plugins, "load no plugin library (it never loads one)");

  std::string scenario, out_dir, shard;
  std::vector<std::string> sets, cases, params;
  bool no_plot = false, traces = false;
  int jobs = 1;
  int run_jobs = static_cast<int>(std::clamp(std::thread::hardware_concurrency(), 1U, 256U));  // the machine's cores
  auto* run_cmd = app.add_subcommand("run", "simulate a scenario: DIR/<case>/trace.csv, summary.json, trace.png");
  run_cmd->add_option("scenario", scenario, "scenario YAML file")->required();
  run_cmd->add_option("--set", sets, "override PATH=VALUE before validation (repeatable)");
  run_cmd->add_option("--case", cases, "run only this case (repeatable)");
  run_cmd->add_option("--out", out_dir, "output directory (default out/<scenario>)");
  run_cmd->add_flag("--no-plot", no_plot, "skip the PNG plots");
  bool run_view = false;
  run_cmd->add_flag("--view", run_view, "also write DIR/view.html, the page of mvdc view");
  run_cmd->add_flag("--werror", werror, "treat warnings as errors (exit status 2, nothing run)");
  run_cmd->add_option("--jobs,-j", run_jobs, "cases (and plots) at a time; the outputs are the same for any value")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();

  std::string view_dir, view_scenario, view_out;
  auto* view_cmd = app.add_subcommand(
      "view", "write one self-contained HTML page of a run: a 3-D replay with linked time plots (docs/viewer.md)");
  view_cmd->add_option("run_dir", view_dir, "the output directory of mvdc run")->required();
  view_cmd->add_option("--out", view_out, "the HTML file (default RUN_DIR/view.html)");
  view_cmd->add_option("--scenario", view_scenario,
                       "the scenario the run was made from (default RUN_DIR/effective.yaml)");

  auto* sweep_cmd = app.add_subcommand("sweep", "run a parameter grid in parallel: DIR/summary.csv, one row per run");
  sweep_cmd->add_option("scenario", scenario, "scenario YAML file")->required();
  sweep_cmd->add_option("--param", params, "PATH=v1,v2,... one axis of the grid (repeatable)");
  sweep_cmd->add_option("--set", sets, "override PATH=VALUE for every run (repeatable)");
  sweep_cmd->add_option("--case", cases, "sweep only this case (repeatable)");
  sweep_cmd->add_option("--jobs,-j", jobs, "threads")->check(CLI::Range(1, 256));
  sweep_cmd->add_option("--shard", shard, "K/N: run the K-th of N equal slices of the grid (cluster job arrays)");
  sweep_cmd->add_option("--out", out_dir, "output directory (default out/<scenario>_sweep)");
  sweep_cmd->add_flag("--traces", traces, "also write every run's trace, summary and plot under DIR/runs/<run>/");
  sweep_cmd->add_flag("--werror", werror, "treat warnings as errors (exit status 2, nothing run)");
  MonteCarloArgs monte_carlo;
  sweep_cmd->add_option("--sample", monte_carlo.samples, "Monte Carlo: N draws of the --dist parameters per grid point")
      ->check(CLI::Range(1L, 100000000L));
  sweep_cmd->add_option("--seed", monte_carlo.seed,
                        "Monte Carlo: the seed (default 1); draws depend only on it and the sample number");
  sweep_cmd->add_option(
      "--dist", monte_carlo.dists,
      "PATH=uniform(a,b)|loguniform(a,b)|normal(mu,sigma)|lognormal(mu,sigma)|choice(v1,v2,...) (repeatable)");
  sweep_cmd->add_option(
      "--criterion", monte_carlo.criterion,
      "a condition over the metrics, e.g. 'settling_time < 1 and abs(steady_state_error) < 0.1': a pass column and pass rates");

  std::vector<std::string> merge_dirs;
  auto* merge_cmd = app.add_subcommand(
      "merge",
      "join the shard folders of one sweep, stability map or design: the whole table (map PNG, finished design)");
  merge_cmd->add_option("dirs", merge_dirs, "shard folders (DIR/shard.yaml of mvdc sweep / stability-map / design)")
      ->required();
  merge_cmd->add_option("--out", out_dir, "output directory")->required();
  merge_cmd->add_option("--jobs,-j", jobs, "threads (a design's comparison runs)")->check(CLI::Range(1, 256));

  mvdc::design::DesignCommand design_opts;
  auto* design_cmd = app.add_subcommand(
      "design",
      "choose parameters that meet requirements with a probability: screen, simulate, certify (docs/design.md)");
  design_cmd->add_option("spec", design_opts.spec, "design spec YAML file")->required()->check(CLI::ExistingFile);
  design_cmd->add_option("--out", design_opts.out_dir, "output directory (default out/<spec>_design)");
  design_cmd->add_option("--jobs,-j", design_opts.jobs, "threads")->check(CLI::Range(1, 256));
  design_cmd->add_option("--shard", design_opts.shard,
                         "K/N: the K-th of N equal slices of the grid (mvdc merge finishes)");
  design_cmd->add_option("--seed", design_opts.seed, "the Monte Carlo seed (default 1)");
  design_cmd->add_flag("--werror", design_opts.werror, "treat warnings as errors (exit status 2, nothing run)");

  mvdc::analysis::AnalyzeCommand analyze_opts;
  auto* analyze_cmd = app.add_subcommand(
      "analyze", "linearize the in-contact loop: poles, damping and delay margin per axis (docs/analysis.md)");
  analyze_cmd->add_option("scenario", scenario, "scenario YAML file")->required();
  analyze_cmd->add_option("--case", cases, "analyse only this case (repeatable)");
  analyze_cmd->add_option("--set", sets, "override PATH=VALUE before validation (repeatable)");
  analyze_cmd->add_option("--format", analyze_opts.format, "text or json")->check(CLI::IsMember({"text", "json"}));
  analyze_cmd->add_option("--at", analyze_opts.at, mvdc::analysis::kAtHelp);
  analyze_cmd->add_flag("--werror", analyze_opts.werror, "treat warnings as errors (exit status 2, nothing analysed)");

  mvdc::analysis::StabilityMapCommand map_opts;
  auto* map_cmd = app.add_subcommand(
      "stability-map", "grid of (parameter, dead time) -> predicted (and --simulate: simulated) stability; CSV + PNG");
  map_cmd->add_option("scenario", scenario, "scenario YAML file")->required();
  map_cmd
      ->add_option("--param", map_opts.param, "PATH=v1,v2,... the parameter axis (case=a,b,...: the scenario's cases)")
      ->required();
  map_cmd->add_option("--delay", map_opts.delay, "FROM:TO:STEP force-sensor dead times, s")->required();
  map_cmd->add_flag("--simulate", map_opts.simulate,
                    "also simulate every cell and judge it by the envelope-growth criterion (docs/analysis.md)");
  map_cmd->add_option("--case", cases, "the case to map (default: the first)");
  map_cmd->add_option("--set", sets, "override PATH=VALUE for every cell (repeatable)");
  map_cmd->add_option("--jobs,-j", map_opts.jobs, "threads for --simulate")->check(CLI::Range(1, 256));
  map_cmd->add_option(
      "--shard", map_opts.shard,
      "K/N: compute the K-th of N equal slices of the cells (cluster job arrays; mvdc merge joins them)");
  map_cmd->add_option("--out", map_opts.out_dir, "output directory (default out/<scenario>_stability_map)");
  map_cmd->add_option("--at", map_opts.at, mvdc::analysis::kAtHelp);
  map_cmd->add_flag("--werror", map_opts.werror, "treat warnings as errors (exit status 2, no map)");

  mvdc::expect::TestCommand test_opts;
  auto* test_cmd = app.add_subcommand(
      "test",
      "run scenarios and check their expect: conditions; a PASS/FAIL line each, exit 1 on a failure (docs/testing.md)");
  test_cmd->add_option("scenarios", test_opts.scenarios, "scenario YAML files")->required()->check(CLI::ExistingFile);
  test_cmd->add_option("--case", test_opts.cases, "test only this case, in every scenario that has it (repeatable)");
  test_cmd->add_option("--set", test_opts.sets, "override PATH=VALUE in every scenario (repeatable)");
  test_cmd->add_option("--junit", test_opts.junit, "also write JUnit XML to this file");
  test_cmd->add_option("--jobs,-j", test_opts.jobs, "threads")->check(CLI::Range(1, 256));

  LogGraphOptions replay_opts;
  std::string replay_out;
  double tolerance = 0.0;
  auto* replay_cmd = app.add_subcommand(
      "replay",
      "drive a graph from a recorded log (robot states, sensed forces): DIR/replay.csv, compared with the "
      "log's commands (docs/replay.md)");
  replay_opts.add_to(replay_cmd, "the log, CSV (a trace.csv of a run with outputs.robot_state: true)", true,
                     "the graph file, or a scenario file (its controller)");
  replay_cmd->add_option("--out", replay_out, "output directory (default: replay/ beside the log)");
  auto* tolerance_opt = replay_cmd->add_option(
      "--tolerance", tolerance, "exit status 1 when a command differs from the log's by more than this (N*m or rad)");
  tolerance_opt->check(CLI::NonNegativeNumber);

  LogGraphOptions identify_opts;
  auto* identify_cmd = app.add_subcommand(
      "identify-tool",
      "estimate the tool's mass, centre of mass and the sensor bias from wrist readings at >= 3 static "
      "orientations; prints the sensor: lines to paste (docs/hardware.md)");
  identify_opts.add_to(identify_cmd, "the log, CSV: wrench.fx .. wrench.tz, orientation.w .x .y .z", false,
                       "the graph (or scenario) whose sensor: section gives the sign, frame and gravity");

  LogGraphOptions signs_opts;
  auto* signs_cmd = app.add_subcommand(
      "check-signs",
      "replay a log of pushing the tool by hand through a graph: per axis, does the force it uses follow the push "
      "(sign, frame)? exit 1 when not (docs/hardware.md)");
  signs_opts.add_to(signs_cmd, "the log, CSV, with the columns mvdc replay reads (docs/replay.md)", true,
                    "the graph file, or a scenario file (its controller)");

  mvdc::sim::RtCheckOptions rt_opts;
  auto* rt_cmd = app.add_subcommand(
      "rt-check",
      "run a graph's controller against a synthetic plant through the real-time loop (SCHED_FIFO, mlockall, "
      "pinned): wake-up latency and step time percentiles, missed deadlines, page faults; DIR/rt_check.json "
      "(docs/realtime-api.md)");
  rt_cmd->add_option("graph", rt_opts.graph_file, "the graph file")->required();
  rt_cmd->add_option("--seconds", rt_opts.seconds, "measured seconds, after a 0.5 s warm-up (default 60)");
  rt_cmd->add_option("--period", rt_opts.period, "s, a whole multiple of the graph's control_period (default it)");
  rt_cmd->add_flag("--load", rt_opts.load, "stress-ng --cpu N on the other CPUs meanwhile");
  rt_cmd->add_option("--cyclictest-seconds", rt_opts.cyclictest_seconds,
                     "the cyclictest baseline's duration when cyclictest is installed; 0: none (default 5)");
  rt_cmd->add_option("--out", rt_opts.out_dir, "output directory (default out/rt_check)");

  for (CLI::App* command : {run_cmd, sweep_cmd, analyze_cmd, map_cmd, test_cmd, replay_cmd, design_cmd})
    plugin_flags.add_to(command, false);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);
    return code == 0 ? 0 : kExitBadInput;
  }
  // before any file is read: every graph of this process is built with it
  mvdc::set_default_plugin_policy(plugin_flags.policy());
  std::signal(SIGINT, on_sigint);
  try {
    if (*validate_cmd) return validate(validate_files, validate_sets, werror);
    if (*graph_cmd) return print_graph(graph_file, graph_sets, dot);
    if (*reference_cmd) {
      std::cout << mvdc::yaml_reference_markdown(
          mvdc::builtin_registry(),
          {mvdc::sim::scenario_keys::reference_part(), mvdc::design::design_keys::reference_part()});
      return 0;
    }
    if (*run_cmd) return run(scenario, sets, cases, out_dir, no_plot, werror, run_jobs, run_view);
    if (*view_cmd) return view(view_dir, view_scenario, view_out);
    if (*sweep_cmd) return sweep(scenario, params, sets, cases, jobs, shard, out_dir, traces, monte_carlo, werror);
    if (*merge_cmd) return mvdc::design::run_merge_command(merge_dirs, out_dir, jobs);
    if (*design_cmd) return mvdc::design::run_design_command(design_opts, &g_cancel);
    if (*analyze_cmd) return mvdc::analysis::analyze_command(scenario, sets, cases, analyze_opts);
    if (*map_cmd) return mvdc::analysis::stability_map_command(scenario, sets, cases, map_opts, &g_cancel);
    if (*test_cmd) return mvdc::expect::run_test_command(test_opts, &g_cancel);
    if (*rt_cmd) return mvdc::sim::rt_check(rt_opts, std::cout);
    if (*signs_cmd) return check_signs(signs_opts);
    if (*identify_cmd) return identify_tool(identify_opts);
    if (*replay_cmd) return replay(replay_opts, replay_out, tolerance_opt->count() ? &tolerance : nullptr);
  } catch (const mvdc::ConfigError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const mvdc::sim::RtCheckError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const mvdc::sim::LogError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const mvdc::sim::ViewError& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const mvdc::IllPosedPoses& e) {
    std::cerr << e.what() << '\n';
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "mvdc: error: " << e.what() << '\n';
    return 1;
  }
  return 0;
}
