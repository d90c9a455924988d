#include "tools/cli/log_commands.h"

#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "tools/check_signs.h"
#include "tools/cli/graph_commands.h"
#include "tools/identify_tool.h"
#include "tools/replay.h"
#include "tools/rt_check.h"

#if MVDC_WITH_SIMULATOR
#include "scenario/scenario.h"
#endif

namespace mvdc::cli {

namespace {

namespace fs = std::filesystem;

#if MVDC_WITH_SIMULATOR
// The controller of a scenario's one (or --case) case.
std::shared_ptr<const Graph> scenario_graph(const std::string& file, const std::vector<std::string>& sets,
                                            const std::vector<std::string>& cases) {
  std::vector<Diagnostic> warnings;
  sim::ScenarioOptions options{parse_set_arguments(sets), cases};
  options.warnings = &warnings;
  const auto loaded = sim::load_scenario(file, options);
  report_warnings(warnings, false);
  if (loaded.size() > 1) {
    std::string names;
    for (const auto& c : loaded) names += (names.empty() ? "" : ", ") + c.name;
    throw_file_error(file, fmt::format("{} cases ({}): choose one with --case", loaded.size(), names));
  }
  const sim::ScenarioCase& c = loaded.front();
  for (const auto& e : c.events) {
    if (e.action != sim::EventSpec::Action::kSet) continue;
    std::cerr << fmt::format(
        "{}: warning: case {}: its set: events (the first at t = {} s) are not in a log: replay does not apply them\n",
        file, c.name, e.time);
    break;
  }
  return c.graph;
}
#else
std::shared_ptr<const Graph> scenario_graph(const std::string& file, const std::vector<std::string>&,
                                            const std::vector<std::string>&) {
  throw_file_error(file, without_simulator("scenario"));
}
#endif

// The graph of a graph file, or of a scenario's one (or --case) case (docs/replay.md).
std::shared_ptr<const Graph> replay_graph(const std::string& file, const std::vector<std::string>& sets,
                                          const std::vector<std::string>& cases) {
  if (is_scenario(file)) return scenario_graph(file, sets, cases);
  if (!cases.empty()) throw_file_error(file, "a graph file has no cases (--case is for a scenario file)");
  return load_graph_with_sets(file, sets);
}

class Replay : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags& plugin_flags) override {
    auto* cmd = app.add_subcommand(
        "replay",
        "drive a graph from a recorded log (robot states, sensed forces): DIR/replay.csv, compared with the "
        "log's commands (docs/replay.md)");
    opts_.add_to(cmd, "the log, CSV (a trace.csv of a run with outputs.robot_state: true)", true,
                 "the graph file, or a scenario file (its controller)");
    cmd->add_option("--out", out_dir_, "output directory (default: replay/ beside the log)");
    tolerance_opt_ =
        cmd->add_option("--tolerance", tolerance_,
                        "exit status 1 when a command differs from the log's by more than this (N*m or rad)");
    tolerance_opt_->check(CLI::NonNegativeNumber);
    plugin_flags.add_to(cmd, false);
    return cmd;
  }
  int run() override {
    const std::string& log_file = opts_.log;
    const auto graph = replay_graph(opts_.graph, opts_.sets, opts_.cases);
    const sim::ReplayLog log = sim::ReplayLog::read(log_file, *graph);
    for (const std::string& warning : log.warnings()) std::cerr << warning << '\n';
    const bool tolerance = tolerance_opt_->count() > 0;
    if (tolerance && !log.has_torque() && !log.has_position()) {
      throw sim::LogError(fmt::format(
          "{}:1: error: --tolerance needs the recorded commands, tau.<j> or q_cmd.<j>: the log has neither", log_file));
    }
    const std::string out_dir = out_dir_.empty() ? (fs::path(log_file).parent_path() / "replay").string() : out_dir_;
    const sim::ReplayResult result = sim::replay(log, graph, out_dir);
    std::cout << sim::replay_summary(result) << '\n' << "replay.csv in " << out_dir << '\n';
    if (!tolerance) return 0;
    if (result.compared.empty()) {
      std::cerr << fmt::format("mvdc: error: --tolerance: the graph commands joint {}, and the log has no {}.<j>\n",
                               result.position ? "positions" : "torques", result.position ? "q_cmd" : "tau");
      return kExitBadInput;
    }
    if (result.largest_difference > tolerance_) {
      std::cerr << fmt::format("replay: the largest difference {:.3g} exceeds --tolerance {}\n",
                               result.largest_difference, tolerance_);
      return 1;
    }
    return 0;
  }

 private:
  LogGraphOptions opts_;
  std::string out_dir_;
  double tolerance_ = 0.0;
  CLI::Option* tolerance_opt_ = nullptr;
};

// mvdc identify-tool (docs/hardware.md): the tool's mass, centre of mass and the sensor bias.
class IdentifyTool : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags&) override {
    auto* cmd = app.add_subcommand(
        "identify-tool",
        "estimate the tool's mass, centre of mass and the sensor bias from wrist readings at >= 3 static "
        "orientations; prints the sensor: lines to paste (docs/hardware.md)");
    opts_.add_to(cmd, "the log, CSV: wrench.fx .. wrench.tz, orientation.w .x .y .z", false,
                 "the graph (or scenario) whose sensor: section gives the sign, frame and gravity");
    return cmd;
  }
  int run() override {
    std::shared_ptr<const Graph> graph;
    if (!opts_.graph.empty()) graph = replay_graph(opts_.graph, opts_.sets, opts_.cases);
    const auto result = sim::identify_tool_from_log(opts_.log, graph.get());
    std::cout << sim::tool_identification_report(opts_.log, result);
    return 0;
  }

 private:
  LogGraphOptions opts_;
};

// mvdc check-signs (docs/hardware.md): does the conditioned force follow a push by hand on each axis?
// Exit status 1 when a pushed axis is wrong (or none was pushed).
class CheckSigns : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags&) override {
    auto* cmd = app.add_subcommand(
        "check-signs",
        "replay a log of pushing the tool by hand through a graph: per axis, does the force it uses follow the push "
        "(sign, frame)? exit 1 when not (docs/hardware.md)");
    opts_.add_to(cmd, "the log, CSV, with the columns mvdc replay reads (docs/replay.md)", true,
                 "the graph file, or a scenario file (its controller)");
    return cmd;
  }
  int run() override {
    const auto graph = replay_graph(opts_.graph, opts_.sets, opts_.cases);
    const sim::ReplayLog log = sim::ReplayLog::read(opts_.log, *graph);
    const sim::SignCheck check = sim::check_signs(log, graph);
    std::cout << sim::sign_check_report(opts_.log, check);
    return check.right() ? 0 : 1;
  }

 private:
  LogGraphOptions opts_;
};

class RtCheck : public Command {
 public:
  CLI::App* add(CLI::App& app, PluginFlags&) override {
    auto* cmd = app.add_subcommand(
        "rt-check",
        "run a graph's controller against a synthetic plant through the real-time loop (SCHED_FIFO, mlockall, "
        "pinned): wake-up latency and step time percentiles, missed deadlines, page faults; DIR/rt_check.json "
        "(docs/realtime-api.md)");
    cmd->add_option("graph", opts_.graph_file, "the graph file")->required();
    cmd->add_option("--seconds", opts_.seconds, "measured seconds, after a 0.5 s warm-up (default 60)");
    cmd->add_option("--period", opts_.period, "s, a whole multiple of the graph's control_period (default it)");
    cmd->add_flag("--load", opts_.load, "stress-ng --cpu N on the other CPUs meanwhile");
    cmd->add_option("--cyclictest-seconds", opts_.cyclictest_seconds,
                    "the cyclictest baseline's duration when cyclictest is installed; 0: none (default 5)");
    cmd->add_option("--out", opts_.out_dir, "output directory (default out/rt_check)");
    return cmd;
  }
  int run() override { return sim::rt_check(opts_, std::cout); }

 private:
  sim::RtCheckOptions opts_;
};

}  // namespace

std::unique_ptr<Command> replay_command() { return std::make_unique<Replay>(); }
std::unique_ptr<Command> identify_tool_command() { return std::make_unique<IdentifyTool>(); }
std::unique_ptr<Command> check_signs_command() { return std::make_unique<CheckSigns>(); }
std::unique_ptr<Command> rt_check_command() { return std::make_unique<RtCheck>(); }

}  // namespace mvdc::cli
