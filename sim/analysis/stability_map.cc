#include "sim/analysis/stability_map.h"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "framework/controller.h"
#include "sim/analysis/analyze.h"
#include "sim/runner/atomic_file.h"
#include "sim/runner/plot.h"
#include "sim/runner/robot_spec.h"
#include "sim/runner/shard_file.h"
#include "sim/simulation.h"

namespace mvdc::analysis {

namespace {

namespace fs = std::filesystem;
using sim::write_file_atomically;

ConfigError argument_error(const std::string& flag, const std::string& argument, const std::string& message) {
  return ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>(flag + " " + argument), 1, 1}, "", message}});
}

double peak_to_peak(const std::vector<double>& f, std::size_t from, std::size_t to) {
  double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
  for (std::size_t i = from; i < to && i < f.size(); ++i) { hi = std::max(hi, f[i]); lo = std::min(lo, f[i]); }
  return hi >= lo ? hi - lo : 0.0;
}

std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

bool draw_stability_map(const std::string& param_path, const std::vector<std::string>& values, const std::vector<double>& delays,
                        const std::vector<MapCell>& cells, bool simulated, const std::string& png, std::string& note) {
  if (!sim::gnuplot_available()) {
    note = "gnuplot is not installed (apt-get install gnuplot-nox); no PNG";
    return false;
  }
  const std::string base = fmt::format("{}.tmp-{}", png, ::getpid());
  const std::size_t nv = values.size(), nd = delays.size();
  auto cell = [&](std::size_t i, std::size_t j) -> const MapCell& { return cells[i * nd + j]; };
  std::string grid, pred, sim_stable, sim_unstable, sim_boundary;
  double top = delays.back() * 1e3;
  for (std::size_t i = 0; i < nv; ++i) {
    for (std::size_t j = 0; j < nd; ++j) {
      const MapCell& c = cell(i, j);
      grid += fmt::format("{} {} {}\n", i, c.dead_time * 1e3, c.predicted_stable ? 1 : 0);
      if (simulated) (c.verdict.unstable ? sim_unstable : sim_stable) += fmt::format("{} {}\n", i, c.dead_time * 1e3);
    }
    grid += "\n";
    const double m = cell(i, 0).margin;
    pred += std::isfinite(m) ? fmt::format("{} {}\n", i, std::min(m * 1e3, top * 1.05)) : fmt::format("{} {}\n", i, top * 1.05);
    if (simulated) {
      for (std::size_t j = 0; j < nd; ++j) {
        if (!cell(i, j).verdict.unstable) continue;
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
  script += fmt::format("set title {}\n", quoted(fmt::format("stability map: {} vs force-sensor dead time", param_path)));
  script += fmt::format("set xlabel {}\nset ylabel 'dead time T (ms)'\n", quoted(param_path));
  script += fmt::format("set xrange [-0.5:{}]\nset yrange [{}:{}]\n", static_cast<double>(nv) - 0.5, delays.front() * 1e3 - half_step,
                        delays.back() * 1e3 + half_step);
  script += "set xtics (";
  for (std::size_t i = 0; i < nv; ++i) script += fmt::format("{}{} {}", i ? ", " : "", quoted(values[i]), i);
  script += ")\n";
  script += "set palette defined (0 '#f4c7b8', 1 '#cfe6c9')\nset cbrange [0:1]\nunset colorbox\n\n";
  // the key in its own band under the x label, one entry per line (gnuplot's `below` key can
  // overlap the label)
  const int entries = simulated ? 4 : 1;
  script += fmt::format("set bmargin {}\nset key at screen 0.5, 0.01 center bottom vertical Left reverse samplen 3\n", 4 + entries);
  script += fmt::format("plot {} using 1:2:3 with image notitle, ", quoted(base + ".grid"));
  script += fmt::format("{} using 1:2 with linespoints lw 2 pt 7 lc 'black' title 'predicted margin (shaded: predicted stable / unstable)'", quoted(base + ".pred"));
  if (simulated) {
    write_file_atomically(base + ".ss", sim_stable.empty() ? "nan nan\n" : sim_stable);
    write_file_atomically(base + ".su", sim_unstable.empty() ? "nan nan\n" : sim_unstable);
    write_file_atomically(base + ".sb", sim_boundary.empty() ? "nan nan\n" : sim_boundary);
    script += fmt::format(", {} using 1:2 with points pt 6 ps 1.2 lc 'dark-green' title 'simulated: decays'", quoted(base + ".ss"));
    script += fmt::format(", {} using 1:2 with points pt 2 ps 1.2 lc 'red' title 'simulated: sustained oscillation'", quoted(base + ".su"));
    script += fmt::format(", {} using 1:2 with linespoints lw 2 dt 2 pt 5 lc 'red' title 'simulated boundary'", quoted(base + ".sb"));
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
  for (const char* ext : {".grid", ".pred", ".ss", ".su", ".sb", ".gp"}) fs::remove(base + ext, ec);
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

SimulatedVerdict simulate_and_judge(const sim::ScenarioCase& c, const OscillationCriterion& k, const std::atomic<bool>* cancel) {
  const Graph& graph = *c.graph;
  sim::SimulationConfig config;
  config.control_dt = c.control_period;
  config.substeps = c.physics_substeps;
  config.gravity = c.gravity;
  config.force_sensor = c.force_sensor;
  sim::Simulation simulation(config, sim::robot_factory(c.robot));
  std::vector<sim::Environment::ObjectId> ids;
  for (const sim::ObjectSpec& o : c.objects) {
    const auto id = o.kind == sim::ObjectSpec::Kind::kBox ? simulation.environment().add_box(o.center, o.half_extents, o.contact)
                                                          : simulation.environment().add_plane(o.normal, o.offset, o.contact);
    if (!o.present) simulation.environment().remove(id);
    ids.push_back(id);
  }
  for (const sim::ProximitySpec& p : c.proximity) simulation.add_proximity_sensor(p.direction, p.range);
  const int joints = simulation.robot().dof();
  simulation.set_joint_state(sim::initial_joint_positions(simulation.robot(), c.robot), JointVector::Zero(joints));
  RobotState robot;
  robot.resize(graph.axes(), joints);
  simulation.fill_state(robot);
  Controller controller(c.graph, joints);
  controller.reset(robot);
  const int axis = c.metrics.axis >= 0 ? c.metrics.axis : graph.axes() - 1;
  const long steps = std::lround(c.duration / c.control_period);
  std::vector<double> f;
  f.reserve(static_cast<std::size_t>(steps));
  std::size_t next_event = 0;
  SimulatedVerdict v;
  for (long s = 0; s < steps; ++s) {
    if (cancel && cancel->load(std::memory_order_relaxed)) return v;
    const double t = static_cast<double>(s) * c.control_period;
    while (next_event < c.events.size() && c.events[next_event].time <= t + 1e-9) {
      const sim::EventSpec& e = c.events[next_event++];
      const auto id = ids[static_cast<std::size_t>(e.object_index)];
      if (e.action == sim::EventSpec::Action::kRemove) simulation.environment().remove(id);
      else simulation.environment().insert(id);
    }
    simulation.fill_state(robot);
    const ControlOutput& out = controller.step(robot, simulation.sensed(), c.control_period);
    f.push_back(simulation.true_force()[axis]);
    if (!std::isfinite(f.back())) {
      v.unstable = true;
      v.late_p2p = v.earlier_p2p = std::numeric_limits<double>::infinity();
      return v;
    }
    simulation.advance(out.torque);
  }
  const auto w = static_cast<std::size_t>(std::lround(k.window / c.control_period));
  const auto g = static_cast<std::size_t>(std::lround(k.gap / c.control_period));
  const std::size_t n = f.size();
  v.late_p2p = peak_to_peak(f, n > w ? n - w : 0, n);
  v.earlier_p2p = n > w + g ? peak_to_peak(f, n - w - g, n - g) : v.late_p2p;
  for (std::size_t i = n > w ? n - w : 0; i < n; ++i) v.contact_opened = v.contact_opened || f[i] == 0.0;
  v.unstable = v.late_p2p > k.floor && (v.late_p2p >= k.ratio * v.earlier_p2p || v.contact_opened);
  return v;
}

std::vector<double> parse_delay_range(const std::string& argument) {
  double from = 0.0, to = 0.0, step = 0.0;
  char extra = 0;
  if (std::sscanf(argument.c_str(), "%lf:%lf:%lf%c", &from, &to, &step, &extra) != 3 || !(step > 0.0) || from < 0.0 || to < from) {
    throw argument_error("--delay", argument, "expected FROM:TO:STEP in s with 0 <= FROM <= TO and STEP > 0, e.g. 0:0.04:0.002");
  }
  std::vector<double> out;
  const long count = std::lround(std::floor((to - from) / step + 1e-9)) + 1;
  if (count > 10000) throw argument_error("--delay", argument, fmt::format("{} dead times: at most 10000", count));
  for (long i = 0; i < count; ++i) out.push_back(from + static_cast<double>(i) * step);
  return out;
}

std::string stability_map_csv(const std::string& param_path, const std::vector<MapCell>& cells, bool header) {
  std::string out = !header ? std::string() : fmt::format("{},dead_time_s,predicted_margin_s,continuous_margin_s,predicted_stable,simulated,simulated_stable,late_p2p_N,earlier_p2p_N\n",
                                param_path.find(',') != std::string::npos ? "\"" + param_path + "\"" : param_path);
  auto num = [](double v) { return std::isfinite(v) ? fmt::format("{:.9g}", v) : std::string(v > 0 ? "inf" : ""); };
  for (const MapCell& c : cells) {
    out += fmt::format("{},{},{},{},{},{},{},{},{}\n", c.value.find(',') != std::string::npos ? "\"" + c.value + "\"" : c.value,
                       num(c.dead_time), num(c.margin), num(c.continuous_margin), c.predicted_stable ? 1 : 0, c.simulated ? 1 : 0,
                       c.simulated ? (c.verdict.unstable ? "0" : "1") : "", c.simulated ? num(c.verdict.late_p2p) : "",
                       c.simulated ? num(c.verdict.earlier_p2p) : "");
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
    // the value (quoted when it has commas), then eight plain fields
    std::vector<std::string> f(1);
    bool quoted = false;
    for (char c : line) {
      if (c == '"') quoted = !quoted;
      else if (c == ',' && !quoted) f.emplace_back();
      else f.back() += c;
    }
    if (f.size() != 9) continue;
    MapCell c;
    c.value = f[0];
    c.dead_time = number(f[1]);
    c.margin = number(f[2]);
    c.continuous_margin = number(f[3]);
    c.predicted_stable = f[4] == "1";
    c.simulated = f[5] == "1";
    c.verdict.unstable = c.simulated && f[6] == "0";
    c.verdict.late_p2p = number(f[7]);
    c.verdict.earlier_p2p = number(f[8]);
    cells.push_back(c);
  }
  return cells;
}

namespace {

// what defines the map, for shard.yaml: equal in every shard of one study
YAML::Node map_study(const std::string& scenario, const StabilityMapOptions& o, const std::string& case_name) {
  YAML::Node study;
  study["kind"] = "stability-map";
  study["scenario"] = scenario;
  study["scenario_hash"] = sim::content_hash(sim::effective_scenario_yaml(scenario, o.scenario.sets));
  study["sets"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& s : o.scenario.sets) study["sets"].push_back(s);
  study["case"] = case_name;
  study["param"]["path"] = o.param.path;
  study["param"]["values"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& v : o.param.values) study["param"]["values"].push_back(v);
  study["delays"] = YAML::Node(YAML::NodeType::Sequence);
  for (double T : o.delays) study["delays"].push_back(fmt::format("{}", T));
  study["simulate"] = o.simulate;
  study["oscillation"]["window"] = fmt::format("{}", o.criterion.window);
  study["oscillation"]["gap"] = fmt::format("{}", o.criterion.gap);
  study["oscillation"]["floor"] = fmt::format("{}", o.criterion.floor);
  study["oscillation"]["ratio"] = fmt::format("{}", o.criterion.ratio);
  return study;
}

}  // namespace

std::vector<MapCell> stability_map(const std::string& scenario, const StabilityMapOptions& o, std::string& plot_note) {
  if (o.delays.empty()) throw argument_error("--delay", "", "no dead times");
  const double cell_count = static_cast<double>(o.param.values.size()) * static_cast<double>(o.delays.size());
  if (cell_count > static_cast<double>(sim::kMaxSweepRuns)) {
    throw argument_error("--param", o.param.shown().substr(8),
                         fmt::format("{} values x {} dead times = {:.4g} cells; a map has at most {} (each cell is loaded and "
                                     "validated before the first is simulated)",
                                     o.param.values.size(), o.delays.size(), cell_count, sim::kMaxSweepRuns));
  }
  std::vector<std::string> cases = o.scenario.cases.empty() ? sim::scenario_case_names(scenario) : o.scenario.cases;
  const std::string case_name = cases.front();
  const std::size_t nd = o.delays.size();
  const long total = static_cast<long>(o.param.values.size() * nd);
  if (o.shards > total) {
    throw argument_error("--shard", fmt::format("{}/{}", o.shard, o.shards), fmt::format("the map has {} cells: at most {} shards", total, total));
  }
  const sim::ShardSlice slice = sim::shard_slice(o.shard, o.shards, total);
  const YAML::Node study = map_study(scenario, o, case_name);
  // the prediction per parameter value (the margin does not depend on the configured dead time)
  std::vector<MapCell> cells;
  std::vector<sim::ScenarioCase> to_run;
  for (std::size_t i = 0; i < o.param.values.size(); ++i) {
    const std::string& value = o.param.values[i];
    const long first = static_cast<long>(i * nd), last = static_cast<long>((i + 1) * nd);
    if (last <= slice.begin || first >= slice.end) continue;  // no cell of this value in the slice
    sim::ScenarioOptions so = o.scenario;
    so.cases = {case_name};
    if (o.param.path == "case") so.cases = {value};  // --param case=a,b: the scenario's own cases
    else so.params.emplace_back(o.param.shown(), o.param.path + "=" + value);
    auto loaded = sim::load_scenario(scenario, so);
    // every dead time a whole number of the case's control periods (the sensor delays by samples)
    const double period = loaded.front().control_period;
    for (double T : o.delays) {
      const double samples = T / period;
      if (std::abs(samples - std::round(samples)) > 1e-9 * std::max(1.0, samples)) {
        throw argument_error("--delay", o.delay_argument,
                             fmt::format("{:g} s is not a multiple of the control period {:g} s: FROM and STEP must be multiples of it",
                                         T, period));
      }
    }
    const AnalysisReport r = analyze_case(loaded.front());
    for (std::size_t j = 0; j < nd; ++j) {
      const long index = first + static_cast<long>(j);
      if (index < slice.begin || index >= slice.end) continue;
      const double T = o.delays[j];
      MapCell c;
      c.value = value;
      c.dead_time = T;
      c.margin = r.sampled.margin;
      c.continuous_margin = r.continuous.margin;
      c.predicted_stable = T < c.margin;
      cells.push_back(c);
      if (o.simulate) {
        sim::ScenarioOptions run = so;
        run.params.emplace_back("--delay " + o.delay_argument, fmt::format("sensors.force.dead_time={:.9g}", T));
        to_run.push_back(std::move(sim::load_scenario(scenario, run).front()));  // every error before any run
      }
    }
  }
  if (o.simulate) {
    std::atomic<std::size_t> next{0}, done{0};
    std::mutex mutex;
    std::exception_ptr failure;
    auto worker = [&] {
      for (std::size_t i = next++; i < to_run.size(); i = next++) {
        if (o.cancel && o.cancel->load()) return;
        try {
          cells[i].verdict = simulate_and_judge(to_run[i], o.criterion, o.cancel);
          cells[i].simulated = !(o.cancel && o.cancel->load());
        } catch (...) {
          std::lock_guard<std::mutex> lock(mutex);
          if (!failure) failure = std::current_exception();
          return;
        }
        const std::size_t finished = ++done;
        if (o.progress) {
          std::lock_guard<std::mutex> lock(mutex);
          if (::isatty(STDERR_FILENO) || finished == to_run.size() || finished % std::max<std::size_t>(1, to_run.size() / 10) == 0)
            std::fprintf(stderr, "%s  simulated %zu/%zu cells%s", ::isatty(STDERR_FILENO) ? "\r" : "", finished, to_run.size(),
                         ::isatty(STDERR_FILENO) && finished != to_run.size() ? "" : "\n");
        }
      }
    };
    std::vector<std::thread> pool;
    const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(to_run.size())));
    for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
    for (auto& t : pool) t.join();
    if (failure) std::rethrow_exception(failure);
    if (o.cancel && o.cancel->load()) return {};
  }
  if (!o.out_dir.empty()) {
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
  return cells;
}

}  // namespace mvdc::analysis
