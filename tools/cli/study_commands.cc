#include "tools/cli/study_commands.h"

#include <cstdint>
#include <filesystem>
#include <iostream>
#include <tuple>

#include <fmt/format.h>

#include "analysis/commands.h"
#include "design/design_command.h"
#include "design/study_kinds.h"
#include "expect/test_command.h"
#include "studies/pass_rate.h"
#include "studies/sweep.h"

namespace mvdc::cli {

namespace {

namespace fs = std::filesystem;

// --sample N --seed S --dist PATH=NAME(ARGS)... of `mvdc sweep` (docs/cluster.md)
struct MonteCarloArgs {
  long samples = 0;
  std::uint64_t seed = 1;
  std::vector<std::string> dists;
  std::string criterion;
};

class Sweep : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
    auto* cmd = app.add_subcommand("sweep", "run a parameter grid in parallel: DIR/summary.csv, one row per run");
    cmd->add_option("scenario", scenario_, "scenario YAML file")->required();
    cmd->add_option("--param", params_, "PATH=v1,v2,... one axis of the grid (repeatable)");
    cmd->add_option("--set", sets_, "override PATH=VALUE for every run (repeatable)");
    cmd->add_option("--case", cases_, "sweep only this case (repeatable)");
    cmd->add_option("--jobs,-j", jobs_, "threads")->check(CLI::Range(1, 256));
    cmd->add_option("--shard", shard_, "K/N: run the K-th of N equal slices of the grid (cluster job arrays)");
    cmd->add_option("--out", out_dir_, "output directory (default out/<scenario>_sweep)");
    cmd->add_flag("--traces", traces_, "also write every run's trace, summary and plot under DIR/runs/<run>/");
    cmd->add_flag("--werror", werror_, "treat warnings as errors (exit status 2, nothing run)");
    cmd->add_option("--sample", monte_carlo_.samples, "Monte Carlo: N draws of the --dist parameters per grid point")
        ->check(CLI::Range(1L, 100000000L));
    cmd->add_option("--seed", monte_carlo_.seed,
                    "Monte Carlo: the seed (default 1); draws depend only on it and the sample number");
    cmd->add_option(
        "--dist", monte_carlo_.dists,
        "PATH=uniform(a,b)|loguniform(a,b)|normal(mu,sigma)|lognormal(mu,sigma)|choice(v1,v2,...) (repeatable)");
    cmd->add_option("--criterion", monte_carlo_.criterion,
                    "a condition over the metrics, e.g. 'settling_time < 1 and abs(steady_state_error) < 0.1': a "
                    "pass column and pass rates");
    plugin_flags.add_to(cmd, false);
    return cmd;
  }

  int run() override {
    if (out_dir_.empty()) out_dir_ = (fs::path("out") / (fs::path(scenario_).stem().string() + "_sweep")).string();
    const sim::SweepOptions o = options();
    std::vector<sim::SweepRun> runs;
    try {
      runs = sim::run_sweep(scenario_, o);
    } catch (const sim::SweepFailure& e) {
      std::cerr << "mvdc: error: " << e.what() << '\n';
      return 1;
    }
    auto count = [](std::size_t n) { return fmt::format("{} run{}", n, n == 1 ? "" : "s"); };
    if (g_cancel.load()) {
      std::cerr << "mvdc: interrupted; the " << count(runs.size()) << " finished are in "
                << (fs::path(out_dir_) / "summary.partial.csv").string() << '\n';
      return kExitInterrupted;
    }
    std::cout << count(runs.size()) << "; summary in " << (fs::path(out_dir_) / "summary.csv").string() << '\n';
    if (o.criterion && o.shards == 1) {
      std::cout << "criterion: " << o.criterion->text() << '\n'
                << sim::pass_rate_text(sim::pass_rate_csv(sim::sweep_summary_csv(o.params, runs, true, o.dists, true),
                                                          o.params.size()));
    }
    return 0;
  }

 private:
  sim::SweepOptions options() const {
    sim::SweepOptions o;
    for (const auto& p : params_) o.params.push_back(sim::parse_sweep_param(p));
    o.scenario.cases = cases_;
    o.jobs = jobs_;
    if (!shard_.empty()) std::tie(o.shard, o.shards) = sim::parse_shard(shard_);
    o.out_dir = out_dir_;
    o.traces = traces_;
    o.samples = monte_carlo_.samples;
    o.seed = monte_carlo_.seed;
    for (const auto& d : monte_carlo_.dists) o.dists.push_back(sim::parse_distribution(d));
    if (!monte_carlo_.criterion.empty()) {
      o.criterion = Expression::parse(monte_carlo_.criterion,
                                      ExpressionSource::command_line("--criterion", monte_carlo_.criterion));
    }
    o.scenario.sets = parse_set_arguments(sets_);
    o.cancel = &g_cancel;
    // after every run is validated, before the first starts
    o.on_warnings = [werror = werror_, out_dir = out_dir_](const std::vector<Diagnostic>& warnings) {
      report_warnings(warnings, werror);
      check_writable(out_dir);
    };
    return o;
  }

  std::string scenario_, shard_, out_dir_;
  std::vector<std::string> params_, sets_, cases_;
  int jobs_ = 1;
  bool traces_ = false, werror_ = false;
  MonteCarloArgs monte_carlo_;
};

class Merge : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags&) override {
    // the kinds as the table of study kinds names them (design/study_kinds.cc)
    const std::string kinds = sim::study_kind_choices(design::study_kinds());
    auto* cmd = app.add_subcommand(
        "merge", fmt::format("join the shard folders of one {}: the whole table (map PNG, finished design)", kinds));
    cmd->add_option("dirs", dirs_, fmt::format("shard folders (DIR/shard.yaml of mvdc {})", kinds))->required();
    cmd->add_option("--out", out_dir_, "output directory")->required();
    cmd->add_option("--jobs,-j", jobs_, "threads (a design's comparison runs)")->check(CLI::Range(1, 256));
    return cmd;
  }
  int run() override { return design::run_merge_command(dirs_, out_dir_, jobs_); }

 private:
  std::vector<std::string> dirs_;
  std::string out_dir_;
  int jobs_ = 1;
};

class Design : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
    auto* cmd = app.add_subcommand(
        "design",
        "choose parameters that meet requirements with a probability: screen, simulate, certify (docs/design.md)");
    cmd->add_option("spec", opts_.spec, "design spec YAML file")->required()->check(CLI::ExistingFile);
    cmd->add_option("--out", opts_.out_dir, "output directory (default out/<spec>_design)");
    cmd->add_option("--jobs,-j", opts_.jobs, "threads")->check(CLI::Range(1, 256));
    cmd->add_option("--shard", opts_.shard, "K/N: the K-th of N equal slices of the grid (mvdc merge finishes)");
    cmd->add_option("--seed", opts_.seed, "the Monte Carlo seed (default 1)");
    cmd->add_flag("--werror", opts_.werror, "treat warnings as errors (exit status 2, nothing run)");
    plugin_flags.add_to(cmd, false);
    return cmd;
  }
  int run() override { return design::run_design_command(opts_, &g_cancel); }

 private:
  design::DesignCommand opts_;
};

class Analyze : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
    auto* cmd = app.add_subcommand(
        "analyze", "linearize the in-contact loop: poles, damping and delay margin per axis (docs/analysis.md)");
    cmd->add_option("scenario", scenario_, "scenario YAML file")->required();
    cmd->add_option("--case", cases_, "analyse only this case (repeatable)");
    cmd->add_option("--set", sets_, "override PATH=VALUE before validation (repeatable)");
    cmd->add_option("--format", opts_.format, "text or json")->check(CLI::IsMember({"text", "json"}));
    cmd->add_option("--at", opts_.at, analysis::kAtHelp);
    cmd->add_flag("--werror", opts_.werror, "treat warnings as errors (exit status 2, nothing analysed)");
    plugin_flags.add_to(cmd, false);
    return cmd;
  }
  int run() override { return analysis::analyze_command(scenario_, sets_, cases_, opts_); }

 private:
  std::string scenario_;
  std::vector<std::string> sets_, cases_;
  analysis::AnalyzeCommand opts_;
};

class StabilityMap : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
    auto* cmd = app.add_subcommand(
        "stability-map",
        "grid of (parameter, dead time) -> predicted (and --simulate: simulated) stability; CSV + PNG");
    cmd->add_option("scenario", scenario_, "scenario YAML file")->required();
    cmd->add_option("--param", opts_.param, "PATH=v1,v2,... the parameter axis (case=a,b,...: the scenario's cases)")
        ->required();
    cmd->add_option("--delay", opts_.delay, "FROM:TO:STEP force-sensor dead times, s")->required();
    cmd->add_flag("--simulate", opts_.simulate,
                  "also simulate every cell and judge it by the envelope-growth criterion (docs/analysis.md)");
    cmd->add_option("--case", cases_, "the case to map (default: the first)");
    cmd->add_option("--set", sets_, "override PATH=VALUE for every cell (repeatable)");
    cmd->add_option("--jobs,-j", opts_.jobs, "threads for --simulate")->check(CLI::Range(1, 256));
    cmd->add_option("--shard", opts_.shard,
                    "K/N: compute the K-th of N equal slices of the cells (cluster job arrays; mvdc merge joins them)");
    cmd->add_option("--out", opts_.out_dir, "output directory (default out/<scenario>_stability_map)");
    cmd->add_option("--at", opts_.at, analysis::kAtHelp);
    cmd->add_flag("--werror", opts_.werror, "treat warnings as errors (exit status 2, no map)");
    plugin_flags.add_to(cmd, false);
    return cmd;
  }
  int run() override { return analysis::stability_map_command(scenario_, sets_, cases_, opts_, &g_cancel); }

 private:
  std::string scenario_;
  std::vector<std::string> sets_, cases_;
  analysis::StabilityMapCommand opts_;
};

class Test : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
    auto* cmd = app.add_subcommand(
        "test",
        "run scenarios and check their expect: conditions; a PASS/FAIL line each, exit 1 on a failure "
        "(docs/testing.md)");
    cmd->add_option("scenarios", opts_.scenarios, "scenario YAML files")->required()->check(CLI::ExistingFile);
    cmd->add_option("--case", opts_.cases, "test only this case, in every scenario that has it (repeatable)");
    cmd->add_option("--set", opts_.sets, "override PATH=VALUE in every scenario (repeatable)");
    cmd->add_option("--junit", opts_.junit, "also write JUnit XML to this file");
    cmd->add_option("--jobs,-j", opts_.jobs, "threads")->check(CLI::Range(1, 256));
    plugin_flags.add_to(cmd, false);
    return cmd;
  }
  int run() override { return expect::run_test_command(opts_, &g_cancel); }

 private:
  expect::TestCommand opts_;
};

}  // namespace

std::unique_ptr<Command> sweep_command() { return std::make_unique<Sweep>(); }
std::unique_ptr<Command> merge_command() { return std::make_unique<Merge>(); }
std::unique_ptr<Command> design_command() { return std::make_unique<Design>(); }
std::unique_ptr<Command> analyze_command() { return std::make_unique<Analyze>(); }
std::unique_ptr<Command> stability_map_command() { return std::make_unique<StabilityMap>(); }
std::unique_ptr<Command> test_command() { return std::make_unique<Test>(); }

}  // namespace mvdc::cli
