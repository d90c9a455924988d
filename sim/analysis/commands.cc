#include "sim/analysis/commands.h"

#include <cmath>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "sim/analysis/analyze.h"
#include "sim/analysis/margin_warnings.h"
#include "sim/analysis/stability_map.h"
#include "sim/runner/merge.h"
#include "sim/runner/pass_rate.h"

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
  if (cancel && cancel->load()) {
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

int merge_command(const std::vector<std::string>& dirs, const std::string& out_dir) {
  return report_merged(sim::merge_shards(dirs, out_dir), dirs.size(), out_dir);
}

int report_merged(const sim::MergedStudy& merged, std::size_t shards, const std::string& out_dir) {
  namespace fs = std::filesystem;
  const std::string table = (fs::path(out_dir) / sim::table_file_name(merged.kind)).string();
  fmt::print("{} shards, {} {}; merged into {}\n", shards, merged.total, merged.kind == "sweep" ? "runs" : "cells",
             table);
  if (merged.kind == "sweep") {
    if (!merged.pass_rate.empty()) {
      fmt::print("criterion: {}\n", merged.study.find("criterion")->text());
      std::cout << sim::pass_rate_text(merged.pass_rate);
    }
    return 0;
  }
  // a stability map: its PNG from the merged cells, with the axes the study recorded
  auto require = [](const ConfigNode& node, const char* key) {
    auto found = node.find(key);
    if (!found)
      throw ConfigError({Diagnostic{node.mark(), node.path(), fmt::format("missing required key '{}'", key)}});
    return *found;
  };
  const ConfigNode param = require(merged.study, "param");
  std::vector<std::string> values;
  const ConfigNode value_list = require(param, "values");
  for (std::size_t i = 0; i < value_list.size(); ++i) values.push_back(value_list.at(i).text());
  std::vector<double> delays;
  const ConfigNode delay_list = require(merged.study, "delays");
  for (std::size_t i = 0; i < delay_list.size(); ++i)
    delays.push_back(std::strtod(delay_list.at(i).text().c_str(), nullptr));
  std::string note;
  if (draw_stability_map(require(param, "path").text(), values, delays, parse_stability_map_csv(merged.table),
                         require(merged.study, "simulate").text() == "true",
                         (fs::path(out_dir) / "stability_map.png").string(), note)) {
    std::cout << "map in " << (fs::path(out_dir) / "stability_map.png").string() << '\n';
  } else {
    std::cerr << "  " << note << '\n';
  }
  return 0;
}

}  // namespace mvdc::analysis
