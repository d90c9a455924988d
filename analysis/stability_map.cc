#include "analysis/stability_map.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "analysis/analyze.h"
#include "analysis/sensor_chain.h"
#include "runner/atomic_file.h"
#include "runner/closed_loop.h"
#include "runner/metric_recorder.h"
#include "runner/plot.h"
#include "studies/grid.h"
#include "studies/merge.h"
#include "studies/ordered_jobs.h"
#include "studies/progress.h"
#include "studies/shard_file.h"

namespace mvdc::analysis {

namespace {

namespace fs = std::filesystem;
using sim::write_file_atomically;

ConfigError argument_error(const std::string& flag, const std::string& argument, const std::string& message) {
  return ConfigError(
      {Diagnostic{SourceMark{std::make_shared<const std::string>(flag + " " + argument), 1, 1}, "", message}});
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool draw_stability_map(const std::string& param_path, const std::vector<std::string>& values,
                        const std::vector<double>& delays, const std::vector<MapCell>& cells, bool simulated,
                        const std::string& png, std::string& note) {
  if (!sim::gnuplot_available()) {
    note = "gnuplot is not installed (apt-get install gnuplot-nox); no PNG";
    return false;
  }
  const std::string base = fmt::format("{}.tmp-{}", png, ::getpid());
  const std::size_t nv = values.size(), nd = delays.size();
  auto cell = [&](std::size_t i, std::size_t j) -> const MapCell& { return cells[i * nd + j]; };
  std::string grid, pred, sim_stable, sim_unstable, sim_unjudged, sim_boundary;
  double top = delays.back() * 1e3;
  for (std::size_t i = 0; i < nv; ++i) {
    for (std::size_t j = 0; j < nd; ++j) {
      const MapCell& c = cell(i, j);
      grid += fmt::format("{} {} {}\n", i, c.dead_time * 1e3, c.predicted_stable ? 1 : 0);
      if (simulated) {
        std::string& points = c.verdict.kind == SimulatedVerdict::Kind::kStable     ? sim_stable
                              : c.verdict.kind == SimulatedVerdict::Kind::kUnstable ? sim_unstable
                                                                                    : sim_unjudged;
        points += fmt::format("{} {}\n", i, c.dead_time * 1e3);
      }
    }
    grid += "\n";
    const double m = cell(i, 0).margin;
    pred += std::isfinite(m) ? fmt::format("{} {}\n", i, std::min(m * 1e3, top * 1.05))
                             : fmt::format("{} {}\n", i, top * 1.05);
    if (simulated) {
      for (std::size_t j = 0; j < nd; ++j) {
        if (!cell(i, j).verdict.unstable()) continue;
        const double below = j > 0 ? cell(i, j - 1).dead_time : 0.0;
        sim_boundary += fmt::format("{} {}\n", i, 0.5 * (below + cell(i, j).dead_time) * 1e3);
        break;
      }
    }
  }
  const double half_step = nd > 1 ? 0.5 * (delays[1] - delays[0]) * 1e3 : 0.5;
  write_file_atomically(base + ".grid", grid);
  write_file_atomically(base + ".pred", pred);
  std::string script = "set terminal pngcairo noenhanced size 760,620 font 'Sans,10'\nset output out\n";
  script +=
      fmt::format("set title {}\n", quoted(fmt::format("stability map: {} vs force-sensor dead time", param_path)));
  script += fmt::format("set xlabel {}\nset ylabel 'dead time T (ms)'\n", quoted(param_path));
  script += fmt::format("set xrange [-0.5:{}]\nset yrange [{}:{}]\n", static_cast<double>(nv) - 0.5,
                        delays.front() * 1e3 - half_step, delays.back() * 1e3 + half_step);
  script += "set xtics (";
  for (std::size_t i = 0; i < nv; ++i) script += fmt::format("{}{} {}", i ? ", " : "", quoted(values[i]), i);
  script += ")\n";
  script += "set palette defined (0 '#f4c7b8', 1 '#cfe6c9')\nset cbrange [0:1]\nunset colorbox\n\n";
  // the key in its own band under the x label, one entry per line (gnuplot's `below` key can
  // overlap the label)
  const int entries = simulated ? 5 : 1;
  script += fmt::format("set bmargin {}\nset key at screen 0.5, 0.01 center bottom vertical Left reverse samplen 3\n",
                        4 + entries);
  script += fmt::format("plot {} using 1:2:3 with image notitle, ", quoted(base + ".grid"));
  script += fmt::format(
      "{} using 1:2 with linespoints lw 2 pt 7 lc 'black' title 'predicted margin (shaded: predicted stable / unstable)'",
      quoted(base + ".pred"));
  if (simulated) {
    write_file_atomically(base + ".ss", sim_stable.empty() ? "nan nan\n" : sim_stable);
    write_file_atomically(base + ".su", sim_unstable.empty() ? "nan nan\n" : sim_unstable);
    write_file_atomically(base + ".sb", sim_boundary.empty() ? "nan nan\n" : sim_boundary);
    write_file_atomically(base + ".sn", sim_unjudged.empty() ? "nan nan\n" : sim_unjudged);
    script +=
        fmt::format(", {} using 1:2 with points pt 6 ps 1.2 lc 'dark-green' title 'simulated, envelope growth: decays'",
                    quoted(base + ".ss"));
    script += fmt::format(
        ", {} using 1:2 with points pt 2 ps 1.2 lc 'red' title 'simulated, envelope growth: grows or persists'",
        quoted(base + ".su"));
    script +=
        fmt::format(", {} using 1:2 with points pt 1 ps 1.2 lc 'gray40' title 'simulated: cannot judge (see the CSV)'",
                    quoted(base + ".sn"));
    script += fmt::format(", {} using 1:2 with linespoints lw 2 dt 2 pt 5 lc 'red' title 'simulated boundary'",
                          quoted(base + ".sb"));
  }
  script += "\n";
  write_file_atomically(base + ".gp", script);
  const std::string temp_png = base + ".png";
  const std::string command = fmt::format("gnuplot -e \"out={}\" {} 2>&1", quoted(temp_png), quoted(base + ".gp"));
  std::string output;
  int status = -1;
  if (std::FILE* pipe = ::popen(command.c_str(), "r")) {
    char buf[512];
    while (std::fgets(buf, sizeof buf, pipe)) output += buf;
    status = ::pclose(pipe);
  }
  std::error_code ec;
  for (const char* ext : {".grid", ".pred", ".ss", ".su", ".sn", ".sb", ".gp"}) fs::remove(base + ext, ec);
  if (status != 0 || !fs::exists(temp_png)) {
    fs::remove(temp_png, ec);
    note = "gnuplot failed: " + output;
    return false;
  }
  fs::rename(temp_png, png, ec);
  if (ec) {
    note = ec.message();
    return false;
  }
  return true;
}

SimulatedVerdict simulate_and_judge(const sim::ScenarioCase& c, const OscillationCriterion& criterion,
                                    const std::atomic<bool>* cancel) {
  sim::ClosedLoop loop(c);
  sim::MetricRecorder metrics(loop);
  loop.add_observer(metrics);
  if (!loop.run(cancel)) {
    SimulatedVerdict v;
    v.reason = "cancelled";
    return v;
  }
  JudgedRun run;
  run.series = &metrics.series();
  run.desired_force = c.metrics.desired_force;
  run.dead_time = loop_sensor_dead_time(c);
  for (const sim::EventSpec& e : c.events) {
    run.events.push_back({e.time, e.action == sim::EventSpec::Action::kFault ? e.time + e.duration : e.time});
  }
  return judge_oscillation(run, criterion);
}

std::vector<double> parse_delay_range(const std::string& argument) {
  double from = 0.0, to = 0.0, step = 0.0;
  char extra = 0;
  if (std::sscanf(argument.c_str(), "%lf:%lf:%lf%c", &from, &to, &step, &extra) != 3 || !(step > 0.0) || from < 0.0 ||
      to < from) {
    throw argument_error("--delay", argument,
                         "expected FROM:TO:STEP in s with 0 <= FROM <= TO and STEP > 0, e.g. 0:0.04:0.002");
  }
  std::vector<double> out;
  const long count = std::lround(std::floor((to - from) / step + 1e-9)) + 1;
  if (count > 10000) throw argument_error("--delay", argument, fmt::format("{} dead times: at most 10000", count));
  for (long i = 0; i < count; ++i) out.push_back(from + static_cast<double>(i) * step);
  return out;
}

std::string stability_map_csv(const std::string& param_path, const std::vector<MapCell>& cells, bool header) {
  std::string out =
      !header
          ? std::string()
          : fmt::format(
                "{},dead_time_s,predicted_margin_s,continuous_margin_s,predicted_stable,simulated,criterion,simulated_verdict,"
                "window_from_s,window_to_s,noise_floor_N,earlier_envelope_N,late_envelope_N\n",
                param_path.find(',') != std::string::npos ? "\"" + param_path + "\"" : param_path);
  auto num = [](double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string(v > 0 ? "inf" : ""); };
  for (const MapCell& c : cells) {
    const SimulatedVerdict& v = c.verdict;
    out += fmt::format("{},{},{},{},{},{},", c.value.find(',') != std::string::npos ? "\"" + c.value + "\"" : c.value,
                       num(c.dead_time), num(c.margin), num(c.continuous_margin), c.predicted_stable ? 1 : 0,
                       c.simulated ? 1 : 0);
    if (c.simulated) {
      out += fmt::format("{},{},{},{},{},{},{}\n", kOscillationCriterionName, verdict_name(v.kind), num(v.window_from),
                         num(v.window_to), num(v.noise_floor), num(v.earlier_envelope), num(v.late_envelope));
    } else {
      out += ",,,,,,\n";
    }
  }
  return out;
}

std::vector<MapCell> parse_stability_map_csv(const std::string& csv) {
  std::vector<MapCell> cells;
  std::size_t pos = csv.find('\n');
  auto number = [](const std::string& f) {
    if (f.empty()) return std::numeric_limits<double>::quiet_NaN();
    if (f == "inf") return std::numeric_limits<double>::infinity();
    return std::strtod(f.c_str(), nullptr);
  };
  while (pos != std::string::npos && pos + 1 < csv.size()) {
    const std::size_t next = csv.find('\n', pos + 1);
    const std::string line = csv.substr(pos + 1, next == std::string::npos ? std::string::npos : next - pos - 1);
    pos = next;
    // the value (quoted when it has commas), then twelve plain fields
    std::vector<std::string> f(1);
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) f.emplace_back();
      else f.back() += c;
    }
    if (f.size() != 13) continue;
    MapCell c;
    c.value = f[0];
    c.dead_time = number(f[1]);
    c.margin = number(f[2]);
    c.continuous_margin = number(f[3]);
    c.predicted_stable = f[4] == "1";
    c.simulated = f[5] == "1";
    using Kind = SimulatedVerdict::Kind;
    c.verdict.kind = f[7] == "stable" ? Kind::kStable : f[7] == "unstable" ? Kind::kUnstable : Kind::kCannotJudge;
    c.verdict.window_from = number(f[8]);
    c.verdict.window_to = number(f[9]);
    c.verdict.noise_floor = number(f[10]);
    c.verdict.earlier_envelope = number(f[11]);
    c.verdict.late_envelope = number(f[12]);
    cells.push_back(c);
  }
  return cells;
}

namespace {

// what defines the map, for shard.yaml: equal in every shard of one study
YAML::Node map_study(sim::ScenarioSource& source, const StabilityMapOptions& o, const std::string& case_name) {
  YAML::Node study;
  study["kind"] = "stability-map";
  study["scenario"] = source.path();
  study["scenario_hash"] = sim::content_hash(source.effective_yaml(o.scenario.sets));
  study["sets"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& s : o.scenario.sets) study["sets"].push_back(s.argument);
  study["case"] = case_name;
  study["param"]["path"] = o.param.path;
  study["param"]["values"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& v : o.param.values) study["param"]["values"].push_back(v);
  study["delays"] = YAML::Node(YAML::NodeType::Sequence);
  for (double T : o.delays) study["delays"].push_back(fmt::format("{}", T));
  study["simulate"] = o.simulate;
  study["oscillation"]["criterion"] = kOscillationCriterionName;
  study["oscillation"]["min_window"] = fmt::format("{}", o.criterion.min_window);
  study["oscillation"]["min_noise_window"] = fmt::format("{}", o.criterion.min_noise_window);
  study["oscillation"]["noise_factor"] = fmt::format("{}", o.criterion.noise_factor);
  study["oscillation"]["resolution"] = fmt::format("{}", o.criterion.resolution);
  study["oscillation"]["growth_ratio"] = fmt::format("{}", o.criterion.growth_ratio);
  return study;
}

// The map's cells: parameter values x dead times, the dead time fastest; at most
// sim::kMaxSweepRuns of them (each is loaded and validated before the first runs).
studies::Grid map_grid(const StabilityMapOptions& o) {
  if (o.delays.empty()) throw argument_error("--delay", "", "no dead times");
  try {
    return studies::Grid({static_cast<long>(o.param.values.size()), static_cast<long>(o.delays.size())},
                         sim::kMaxSweepRuns);
  } catch (const studies::GridTooLarge& e) {
    throw argument_error(
        "--param", o.param.shown().substr(8),
        fmt::format("{} values x {} dead times = {:.4g} cells; a map has at most {} (each cell is loaded and "
                    "validated before the first is simulated)",
                    o.param.values.size(), o.delays.size(), e.points(), sim::kMaxSweepRuns));
  }
}

// Every dead time a whole number of the case's control periods (the sensor delays by samples).
void check_delays_in_periods(const StabilityMapOptions& o, double period) {
  for (double T : o.delays) {
    const double samples = T / period;
    if (std::abs(samples - std::round(samples)) > 1e-9 * std::max(1.0, samples)) {
      throw argument_error(
          "--delay", o.delay_argument,
          fmt::format("{:g} s is not a multiple of the control period {:g} s: FROM and STEP must be multiples of it", T,
                      period));
    }
  }
}

// The slice's cells, predicted: per parameter value, one analysis (the margin does not depend on
// the configured dead time); with --simulate, each cell's case loaded (every error before any run)
// into `to_run`, one per cell; every load from the one parse of the file in `source`.
std::vector<MapCell> predict_cells(sim::ScenarioSource& source, const StabilityMapOptions& o,
                                   const std::string& case_name, const studies::Grid& grid,
                                   const sim::ShardSlice& slice, std::vector<sim::ScenarioCase>& to_run) {
  std::vector<MapCell> cells;
  long analysed = -1;  // the value whose case `so`, `loaded` and `r` are
  sim::ScenarioOptions so;
  std::vector<sim::ScenarioCase> loaded;
  AnalysisReport r;
  for (long index = slice.begin; index < slice.end; ++index) {
    const std::vector<long> at = grid.at(index);  // value, dead time
    const std::string& value = o.param.values[static_cast<std::size_t>(at[0])];
    if (at[0] != analysed) {  // the first cell of this value in the slice
      analysed = at[0];
      so = o.scenario;
      so.cases = {case_name};
      if (o.param.path == "case") so.cases = {value};  // --param case=a,b: the scenario's own cases
      else so.params.push_back(parse_override(o.param.path, value, o.param.shown()));  // once per value
      loaded = source.load(so);
      check_delays_in_periods(o, loaded.front().control_period);
      r = analyze_case(loaded.front(), o.at);
    }
    {  // the cell: predicted, and with --simulate its case loaded
      const double T = o.delays[static_cast<std::size_t>(at[1])];
      MapCell c;
      c.value = value;
      c.dead_time = T;
      c.margin = r.sampled.margin;
      c.continuous_margin = r.continuous.margin;
      c.predicted_stable = T < c.margin;
      cells.push_back(c);
      if (o.simulate) {
        sim::ScenarioOptions run = so;
        // the dead time of the sensor the controller reads (the wrist's through a `sensor:` section)
        // {:.9g} text, as the "KEY=T" argument this was: the run's dead time and effective.yaml stay what they were
        run.params.push_back(make_override(loop_dead_time_key(loaded.front()), YAML::Node(fmt::format("{:.9g}", T)),
                                           "--delay " + o.delay_argument));
        to_run.push_back(std::move(source.load(run).front()));  // every error before any run
      }
    }
  }
  return cells;
}

// Every cell simulated and judged (cells[i] from to_run[i]) on --jobs threads, the progress on
// stderr in cell order; each cell's verdict depends on its case only, whichever thread ran it.
// False when cancelled.
bool simulate_cells(const std::vector<sim::ScenarioCase>& to_run, const StabilityMapOptions& o,
                    std::vector<MapCell>& cells) {
  studies::Progress progress(o.progress);
  progress.begin(static_cast<long>(to_run.size()),
                 [](long done, long total) { return fmt::format("  simulated {}/{} cells", done, total); });
  return sim::run_ordered_jobs(
      to_run.size(), o.jobs,
      [&](std::size_t i) {
        cells[i].verdict = simulate_and_judge(to_run[i], o.criterion, o.cancel);
        cells[i].simulated = !(o.cancel && o.cancel->load());
      },
      [&](std::size_t) { progress.step(); }, o.cancel);
}

// stability_map.csv (with its header in the first shard), the PNG of an unsharded map and shard.yaml.
void write_map(const StabilityMapOptions& o, const std::vector<MapCell>& cells, const YAML::Node& study,
               const sim::ShardSlice& slice, std::string& plot_note) {
  fs::create_directories(o.out_dir);
  sim::remove_shard_file(o.out_dir);
  const std::string csv = stability_map_csv(o.param.path, cells, o.shard == 1);
  write_file_atomically((fs::path(o.out_dir) / "stability_map.csv").string(), csv);
  // drawn from the cells as the CSV has them, so that `mvdc merge` draws the same picture
  if (o.shards == 1) {
    draw_stability_map(o.param.path, o.param.values, o.delays, parse_stability_map_csv(csv), o.simulate,
                       (fs::path(o.out_dir) / "stability_map.png").string(), plot_note);
  }
  sim::write_shard_file(o.out_dir, study, slice);
}

}  // namespace

namespace {

// A stability map's axes, which its PNG is drawn with: param.values x delays make the cells.
void check_map_axes(const ConfigNode& study, long total, Diagnostics& d) {
  const auto param = study.find("param");
  const auto values = param && param->is_map() ? param->find("values") : std::nullopt;
  const auto delays = study.find("delays");
  const auto path = param && param->is_map() ? param->find("path") : std::nullopt;
  if (!path || !values || !values->is_sequence() || !delays || !delays->is_sequence() || !study.find("simulate")) {
    d.error(study.mark(), "study", "a stability map's study needs param.path, param.values, delays and simulate");
  } else if (static_cast<long>(values->size() * delays->size()) != total) {
    d.error(study.mark(), "study",
            fmt::format("{} values x {} dead times do not make the {} cells of runs.total", values->size(),
                        delays->size(), total));
  }
}

// After a merge: the PNG from the merged cells, with the axes the study recorded.
int draw_merged_map(const sim::MergedStudy& merged, const sim::MergeContext& context) {
  const ConfigNode param = *merged.study.find("param");  // check_map_axes found them all
  std::vector<std::string> values;
  const ConfigNode value_list = *param.find("values");
  for (std::size_t i = 0; i < value_list.size(); ++i) values.push_back(value_list.at(i).text());
  std::vector<double> delays;
  const ConfigNode delay_list = *merged.study.find("delays");
  for (std::size_t i = 0; i < delay_list.size(); ++i)
    delays.push_back(std::strtod(delay_list.at(i).text().c_str(), nullptr));
  const std::string png = (fs::path(context.out_dir) / "stability_map.png").string();
  std::string note;
  if (draw_stability_map(param.find("path")->text(), values, delays, parse_stability_map_csv(merged.table),
                         merged.study.find("simulate")->text() == "true", png, note)) {
    std::fprintf(context.out, "map in %s\n", png.c_str());
  } else {
    std::fprintf(stderr, "  %s\n", note.c_str());
  }
  return 0;
}

}  // namespace

const sim::StudyKind& stability_map_study_kind() {
  static const sim::StudyKind kind{
      .name = "stability-map",
      .table = "stability_map.csv",
      .items = "cells",
      .numbered_rows = false,
      .check_study = check_map_axes,
      .finish = draw_merged_map,
  };
  return kind;
}

std::vector<MapCell> stability_map(const std::string& scenario, const StabilityMapOptions& o, std::string& plot_note) {
  const studies::Grid grid = map_grid(o);
  // the file parsed once for the whole map (its cases, its hash and every cell's load), as early
  // as the map needed it before
  std::optional<sim::ScenarioSource> source;
  if (o.scenario.cases.empty()) source.emplace(scenario);
  std::vector<std::string> cases = source ? source->case_names() : o.scenario.cases;
  const std::string case_name = cases.front();
  const long total = grid.size();
  if (o.shards > total) {
    throw argument_error("--shard", fmt::format("{}/{}", o.shard, o.shards),
                         fmt::format("the map has {} cells: at most {} shards", total, total));
  }
  const sim::ShardSlice slice = sim::shard_slice(o.shard, o.shards, total);
  if (!source) source.emplace(scenario);
  const YAML::Node study = map_study(*source, o, case_name);
  std::vector<sim::ScenarioCase> to_run;
  std::vector<MapCell> cells = predict_cells(*source, o, case_name, grid, slice, to_run);
  if (o.simulate && !simulate_cells(to_run, o, cells)) return {};
  if (!o.out_dir.empty()) write_map(o, cells, study, slice, plot_note);
  return cells;
}

}  // namespace mvdc::analysis
