#include "sim/runner/sweep.h"

#include <unistd.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "sim/runner/atomic_file.h"

namespace mvdc::sim {

namespace {

ConfigError argument_error(const std::string& flag, const std::string& argument, const std::string& message) {
  return ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>(flag + " " + argument), 1, 1}, "", message}});
}

}  // namespace

SweepParam parse_sweep_param(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == argument.size()) {
    throw argument_error("--param", argument, "expected PATH=v1,v2,... e.g. controller.nodes.admittance.damping_ratio=1,2,3");
  }
  SweepParam p;
  p.given = argument;
  p.path = argument.substr(0, eq);
  std::string current;
  int depth = 0;
  for (char c : argument.substr(eq + 1)) {
    if (c == '[' || c == '{') ++depth;
    if (c == ']' || c == '}') --depth;
    if (c == ',' && depth == 0) {
      p.values.push_back(current);
      current.clear();
    } else {
      current += c;
    }
  }
  p.values.push_back(current);
  for (const auto& v : p.values) {
    if (v.empty()) throw argument_error("--param", argument, "empty value in the list");
  }
  return p;
}

std::string SweepParam::shown() const {
  if (!given.empty()) return "--param " + given;
  std::string out = "--param " + path + "=";
  for (std::size_t i = 0; i < values.size(); ++i) out += (i ? "," : "") + values[i];
  return out;
}

std::pair<int, int> parse_shard(const std::string& argument) {
  int k = 0, n = 0;
  char extra = 0;
  if (std::sscanf(argument.c_str(), "%d/%d%c", &k, &n, &extra) != 2 || n < 1 || k < 1 || k > n) {
    throw argument_error("--shard", argument, "expected K/N with 1 <= K <= N, e.g. 2/4");
  }
  return {k, n};
}

std::string sweep_summary_csv(const std::vector<SweepParam>& params, const std::vector<SweepRun>& runs, bool header) {
  std::string out;
  if (header) {
    out += "run,case";
    for (const auto& p : params) out += "," + p.path;
    if (!runs.empty()) for (const auto& [name, value] : runs.front().result.metrics) out += "," + name;
    out += "\n";
  }
  for (const SweepRun& r : runs) {
    out += fmt::format("{},{}", r.index, r.case_name);
    for (const auto& v : r.values) out += "," + (v.find(',') != std::string::npos ? "\"" + v + "\"" : v);
    // 9 significant digits, as summary.json: what the simulation resolves, without float noise
    for (const auto& [name, value] : r.result.metrics) out += std::isfinite(value) ? fmt::format(",{:.9g}", value) : std::string(",");
    out += "\n";
  }
  return out;
}

std::vector<SweepRun> run_sweep(const std::string& scenario, const SweepOptions& o) {
  namespace fs = std::filesystem;
  // the grid: cases outermost, then the params, first param slowest
  std::vector<std::string> cases = o.scenario.cases.empty() ? scenario_case_names(scenario) : o.scenario.cases;
  // the grid's size, refused before anything is loaded when this shard would hold too many runs
  double grid_size = 1.0;
  for (const auto& p : o.params) grid_size *= static_cast<double>(p.values.size());
  const double total_size = grid_size * static_cast<double>(cases.size());
  if (total_size / o.shards > static_cast<double>(kMaxSweepRuns)) {
    std::string flags;
    for (const auto& p : o.params) flags += fmt::format("{}{} values", flags.empty() ? "" : " x ", p.values.size());
    throw ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>("--param"), 0, 0}, "",
                                  fmt::format("{} case{} x {} = {:.4g} runs, {:.4g} in this shard; a sweep runs at most {} per shard "
                                              "(every run is loaded and validated before the first starts): split it with --shard K/N",
                                              cases.size(), cases.size() == 1 ? "" : "s", flags, total_size, total_size / o.shards,
                                              kMaxSweepRuns)}});
  }
  const long grid = static_cast<long>(grid_size);
  const long total = grid * static_cast<long>(cases.size());
  const long begin = total * (o.shard - 1) / o.shards;
  const long end = total * o.shard / o.shards;

  // load and validate every run of this shard before running any; every error of every run
  std::vector<SweepRun> runs;
  std::vector<ScenarioCase> loaded;
  std::vector<Diagnostic> errors, warnings;
  for (long index = begin; index < end; ++index) {
    SweepRun run;
    run.index = index;
    long rest = index % grid;
    run.case_name = cases[static_cast<std::size_t>(index / grid)];
    ScenarioOptions so = o.scenario;
    so.cases = {run.case_name};
    std::vector<std::string> values(o.params.size());
    for (std::size_t p = o.params.size(); p-- > 0;) {
      const long count = static_cast<long>(o.params[p].values.size());
      values[p] = o.params[p].values[static_cast<std::size_t>(rest % count)];
      rest /= count;
    }
    for (std::size_t p = 0; p < o.params.size(); ++p) so.params.emplace_back(o.params[p].shown(), o.params[p].path + "=" + values[p]);
    so.warnings = &warnings;
    run.values = values;
    try {
      auto scenario_case = load_scenario(scenario, so);
      loaded.push_back(std::move(scenario_case.front()));
    } catch (const ConfigError& e) {
      for (const Diagnostic& diag : e.diagnostics()) {
        const std::string text = diag.to_string();
        if (std::none_of(errors.begin(), errors.end(), [&](const Diagnostic& x) { return x.to_string() == text; })) errors.push_back(diag);
      }
    }
    runs.push_back(std::move(run));
  }
  if (!errors.empty()) throw ConfigError(std::move(errors));
  if (o.on_warnings) o.on_warnings(warnings);
  if (!o.out_dir.empty()) fs::create_directories(o.out_dir);

  // run on a pool of threads; each run owns its world and controller
  std::atomic<std::size_t> next{0};
  std::atomic<std::size_t> done{0};
  std::mutex progress_mutex;
  std::vector<std::string> failures(runs.size());
  const bool tty = ::isatty(STDERR_FILENO);
  auto worker = [&] {
    for (std::size_t i = next++; i < runs.size(); i = next++) {
      if (o.cancel && o.cancel->load()) return;
      try {
        RunOptions ro;
        if (o.traces && !o.out_dir.empty()) ro.case_dir = (fs::path(o.out_dir) / "runs" / std::to_string(runs[i].index)).string();
        ro.cancel = o.cancel;
        for (std::size_t p = 0; p < o.params.size(); ++p) {
          ro.title_note += fmt::format("{}{}={}", p ? ", " : "", o.params[p].path, runs[i].values[p]);
        }
        runs[i].result = run_case(loaded[i], ro);
      } catch (const std::exception& e) {
        // this run failed; the others go on, and the finished ones are kept
        failures[i] = e.what();
        runs[i].result.completed = false;
      }
      const std::size_t finished = ++done;
      if (o.progress) {
        std::lock_guard<std::mutex> lock(progress_mutex);
        const int width = 30;
        const int filled = static_cast<int>(static_cast<double>(finished) / static_cast<double>(runs.size()) * width);
        if (tty || finished == runs.size() || finished % std::max<std::size_t>(1, runs.size() / 10) == 0) {
          std::fprintf(stderr, "%s[%s%s] %zu/%zu runs%s", tty ? "\r" : "", std::string(static_cast<std::size_t>(filled), '#').c_str(),
                       std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), finished, runs.size(),
                       tty && finished != runs.size() ? "" : "\n");
        }
      }
    }
  };
  std::vector<std::thread> pool;
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(1, runs.size()))));
  for (int j = 0; j < jobs; ++j) pool.emplace_back(worker);
  for (auto& t : pool) t.join();
  std::string failed;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!failures[i].empty()) failed += fmt::format("{}run {} ({}): {}", failed.empty() ? "" : "\n", runs[i].index, runs[i].case_name, failures[i]);
  }
  bool complete = true;
  for (const auto& r : runs) complete = complete && r.result.completed;
  if (!complete) {
    // interrupted: the finished runs are kept in summary.partial.csv (never summary.csv, so a
    // partial table cannot pass for the whole one); their own files (--traces) are whole
    std::vector<SweepRun> finished;
    for (auto& r : runs) if (r.result.completed) finished.push_back(std::move(r));
    if (!o.out_dir.empty()) {
      write_file_atomically((fs::path(o.out_dir) / "summary.partial.csv").string(), sweep_summary_csv(o.params, finished, true));
    }
    if (!failed.empty()) {
      throw SweepFailure(fmt::format("{}\nthe {} finished run{} are in {}", failed, finished.size(), finished.size() == 1 ? "" : "s",
                                     (fs::path(o.out_dir) / "summary.partial.csv").string()));
    }
    return finished;
  }
  if (!o.out_dir.empty()) {
    write_file_atomically((fs::path(o.out_dir) / "summary.csv").string(), sweep_summary_csv(o.params, runs, o.shard == 1));
  }
  return runs;
}

}  // namespace mvdc::sim
