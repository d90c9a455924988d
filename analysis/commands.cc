#include "analysis/commands.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "analysis/analyze.h"
#include "analysis/margin_warnings.h"
#include "analysis/stability_map.h"

namespace mvdc::analysis {

namespace {

// As validate and run: the warnings on stderr, or with --werror all of them as errors (exit 2).
void report_warnings(const std::vector<Diagnostic>& warnings, bool werror) {
  if (werror && !warnings.empty()) {
    std::vector<Diagnostic> errors = warnings;
    for (auto& e : errors) e.warning = false;
    throw ConfigError(errors);
  }
  for (const auto& w : warnings) std::cerr << w.to_string() << '\n';
}

}  // namespace

int analyze_command(const std::string& scenario, const std::vector<std::string>& sets,
                    const std::vector<std::string>& cases, const AnalyzeCommand& command) {
  if (command.format != "text" && command.format != "json") {
    throw ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>("--format " + command.format), 1, 1},
                                  "", "expected text or json"}});
  }
  const AnalysisPoint at = parse_analysis_point(command.at);
  std::vector<Diagnostic> warnings;
  sim::ScenarioOptions options{parse_set_arguments(sets), cases};
  options.warnings = &warnings;
  auto loaded = sim::load_scenario(scenario, options);
  append_margin_warnings(loaded, options.sets, warnings);
  report_warnings(warnings, command.werror);
  std::vector<AnalysisReport> reports;
  for (const auto& c : loaded) reports.push_back(analyze_case(c, at));  // every case, or the first error
  std::cout << (command.format == "json" ? report_json(reports) : report_text(reports));
  return 0;
}

int stability_map_command(const std::string& scenario, const std::vector<std::string>& sets,
                          const std::vector<std::string>& cases, const StabilityMapCommand& command,
                          const std::atomic<bool>* cancel) {
  namespace fs = std::filesystem;
  StabilityMapOptions o;
  o.param = sim::parse_sweep_param(command.param);
  o.delays = parse_delay_range(command.delay);
  o.delay_argument = command.delay;
  o.at = parse_analysis_point(command.at);
  o.scenario = {parse_set_arguments(sets), cases};
  if (cases.size() > 1 || (o.param.path == "case" && !cases.empty())) {
    throw ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>("--case"), 1, 1}, "",
                                  "a stability map is drawn for one case"}});
  }
  {  // the warnings of validate for the mapped case, before any cell
    std::vector<Diagnostic> warnings;
    sim::ScenarioOptions options{o.scenario.sets, o.param.path == "case" ? o.param.values : cases};
    options.warnings = &warnings;
    auto loaded = sim::load_scenario(scenario, options);
    if (o.param.path != "case") loaded.resize(1);  // the mapped case: --case, else the first
    append_margin_warnings(loaded, o.scenario.sets, warnings);
    report_warnings(warnings, command.werror);
  }
  o.simulate = command.simulate;
  o.jobs = command.jobs;
  if (!command.shard.empty()) std::tie(o.shard, o.shards) = sim::parse_shard(command.shard);
  o.out_dir = command.out_dir.empty()
                  ? (fs::path("out") / (fs::path(scenario).stem().string() + "_stability_map")).string()
                  : command.out_dir;
  o.cancel = cancel;
  std::string note;
  auto cells = stability_map(scenario, o, note);
  // a cancelled map returns no cell and wrote nothing; an interrupt after the map was written
  // (or during a prediction-only map, which never stops) finds the cells and their files complete
  if (cells.empty() && cancel && cancel->load()) {
    std::cerr << "mvdc: interrupted; no map written\n";
    return 130;
  }
  if (o.shards > 1) {
    fmt::print("shard {}/{}: {} cells; rows in {} (mvdc merge joins the shards)\n", o.shard, o.shards, cells.size(),
               (fs::path(o.out_dir) / "stability_map.csv").string());
    return 0;
  }
  // a compact table: margin per value, and the simulated boundary
  fmt::print("{:<24} {:>14} {:>14} {:>18}\n", o.param.path.size() > 24 ? "value" : o.param.path, "margin [ms]",
             "contin. [ms]", o.simulate ? "sim. boundary [ms]" : "");
  const std::size_t nd = o.delays.size();
  for (std::size_t i = 0; i < o.param.values.size(); ++i) {
    const MapCell& first = cells[i * nd];
    std::string boundary;
    if (o.simulate) {
      boundary = "none in range";
      for (std::size_t j = 0; j < nd; ++j) {
        if (!cells[i * nd + j].verdict.unstable()) continue;
        boundary = fmt::format("{:.1f}..{:.1f}", j ? cells[i * nd + j - 1].dead_time * 1e3 : 0.0,
                               cells[i * nd + j].dead_time * 1e3);
        break;
      }
    }
    auto ms = [](double v) { return std::isfinite(v) ? fmt::format("{:.2f}", v * 1e3) : std::string("inf"); };
    std::size_t unjudged = 0;
    for (std::size_t j = 0; o.simulate && j < nd; ++j)
      unjudged += cells[i * nd + j].verdict.kind == SimulatedVerdict::Kind::kCannotJudge;
    if (unjudged) boundary += fmt::format(" ({} cannot judge)", unjudged);
    fmt::print("{:<24} {:>14} {:>14} {:>18}\n", first.value, ms(first.margin), ms(first.continuous_margin), boundary);
  }
  if (o.simulate) {
    fmt::print(
        "simulated verdict: {} (growth of the sensed-force oscillation envelope over the noise floor, in contact "
        "before the next event; docs/analysis.md)\n",
        kOscillationCriterionName);
  }
  std::cout << "map in " << (fs::path(o.out_dir) / "stability_map.csv").string();
  if (note.empty()) std::cout << " and " << (fs::path(o.out_dir) / "stability_map.png").string();
  std::cout << '\n';
  if (!note.empty()) std::cerr << "  " << note << '\n';
  return 0;
}

}  // namespace mvdc::analysis
