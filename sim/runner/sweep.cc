#include "sim/runner/sweep.h"

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>
#include <mutex>
#include <thread>

#include <fmt/format.h>

#include "sim/runner/atomic_file.h"
#include "sim/runner/expectations.h"
#include "sim/runner/pass_rate.h"
#include "sim/runner/shard_file.h"

namespace mvdc::sim {

namespace {

ConfigError argument_error(const std::string& flag, const std::string& argument, const std::string& message) {
  return ConfigError({Diagnostic{
      SourceMark{std::make_shared<const std::string>(argument.empty() ? flag : flag + " " + argument), 1, 1}, "",
      message}});
}

// what defines the grid, for shard.yaml: equal in every shard of one study
// (`effective`: effective_scenario_yaml(scenario, o.scenario.sets))
YAML::Node sweep_study(const std::string& scenario, const SweepOptions& o, const std::vector<std::string>& cases,
                       const std::string& effective) {
  YAML::Node study;
  study["kind"] = "sweep";
  study["scenario"] = scenario;
  study["scenario_hash"] = content_hash(effective);
  study["sets"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& s : o.scenario.sets) study["sets"].push_back(s);
  study["cases"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& c : cases) study["cases"].push_back(c);
  study["params"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& p : o.params) {
    YAML::Node param;
    param["path"] = p.path;
    param["values"] = YAML::Node(YAML::NodeType::Sequence);
    for (const auto& v : p.values) param["values"].push_back(v);
    study["params"].push_back(param);
  }
  study["sample"] = o.samples;
  study["seed"] = o.seed;
  study["dists"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& d : o.dists) study["dists"].push_back(d.text);
  study["criterion"] = o.criterion ? o.criterion->text() : std::string();
  return study;
}

// a run's metrics as the values of a criterion (NaN: no value)
class MetricsContext : public ExpressionContext {
 public:
  explicit MetricsContext(const Metrics& metrics) : metrics_(metrics) {}
  std::optional<double> value(std::string_view name) const override {
    for (const auto& [key, v] : metrics_) {
      if (key == name) return std::isnan(v) ? std::nullopt : std::optional<double>(v);
    }
    return std::nullopt;
  }

 private:
  const Metrics& metrics_;
};

}  // namespace

SweepParam parse_sweep_param(const std::string& argument) {
  const std::size_t eq = argument.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == argument.size()) {
    throw argument_error("--param", argument,
                         "expected PATH=v1,v2,... e.g. controller.nodes.admittance.damping_ratio=1,2,3");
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

std::string sweep_summary_csv(const std::vector<SweepParam>& params, const std::vector<SweepRun>& runs, bool header,
                              const std::vector<Distribution>& dists, bool criterion) {
  auto field = [](const std::string& v) { return v.find(',') != std::string::npos ? "\"" + v + "\"" : v; };
  // the counts of runs that went wrong, as in summary.json: columns only when some row has one
  const bool faults = std::any_of(runs.begin(), runs.end(), [](const SweepRun& r) { return r.result.fault_steps > 0; });
  const bool rejected =
      std::any_of(runs.begin(), runs.end(), [](const SweepRun& r) { return r.result.rejected_inputs > 0; });
  std::string out;
  if (header) {
    out += "run,case";
    for (const auto& p : params) out += "," + p.path;
    if (!dists.empty()) out += ",sample";
    for (const auto& d : dists) out += "," + d.path;
    if (!runs.empty())
      for (const auto& [name, value] : runs.front().result.metrics) out += "," + name;
    if (faults) out += ",fault_steps";
    if (rejected) out += ",rejected_inputs";
    if (criterion) out += ",pass";
    out += "\n";
  }
  for (const SweepRun& r : runs) {
    out += fmt::format("{},{}", r.index, r.case_name);
    for (const auto& v : r.values) out += "," + field(v);
    if (!dists.empty()) out += fmt::format(",{}", r.sample);
    for (const auto& v : r.draws) out += "," + field(v);
    // 9 significant digits, as summary.json: what the simulation resolves, without float noise
    for (const auto& [name, value] : r.result.metrics)
      out += std::isfinite(value) ? fmt::format(",{:.9g}", value) : std::string(",");
    if (faults) out += fmt::format(",{}", r.result.fault_steps);
    if (rejected) out += fmt::format(",{}", r.result.rejected_inputs);
    if (criterion) out += r.pass == 1 ? ",1" : ",0";
    out += "\n";
  }
  return out;
}

std::vector<SweepRun> run_sweep(const std::string& scenario, const SweepOptions& o) {
  namespace fs = std::filesystem;
  // the grid: cases outermost, then the params, first param slowest; the file parsed here is
  // the calling thread's for loading its share of the runs
  std::optional<ScenarioSource> own_source;
  if (o.scenario.cases.empty()) own_source.emplace(scenario);
  std::vector<std::string> cases = own_source ? own_source->case_names() : o.scenario.cases;
  if (o.samples > 0 && o.dists.empty())
    throw argument_error("--sample", std::to_string(o.samples), "needs at least one --dist PATH=NAME(ARGS)");
  if (o.samples <= 0 && !o.dists.empty())
    throw argument_error("--dist", o.dists.front().text, "needs --sample N (the number of draws)");
  if (o.params.empty() && o.samples <= 0)
    throw argument_error("--param", "", "a sweep needs --param PATH=v1,v2,... or --sample N with --dist");
  for (const auto& d : o.dists) {
    for (const auto& p : o.params) {
      if (p.path == d.path) throw argument_error("--dist", d.text, fmt::format("{} is also a --param", d.path));
    }
  }
  if (o.criterion) {
    Diagnostics d;
    o.criterion->check_names(ExpressionNames{summary_metric_names(), "metric", std::nullopt}, d);
    o.criterion->check_is_condition(d);
    d.throw_if_any();
  }
  const long samples = std::max(1L, o.samples);
  // the grid's size, refused before anything is loaded when this shard would hold too many runs
  double grid_size = static_cast<double>(samples);
  for (const auto& p : o.params) grid_size *= static_cast<double>(p.values.size());
  const double total_size = grid_size * static_cast<double>(cases.size());
  if (total_size / o.shards > static_cast<double>(kMaxSweepRuns)) {
    std::string flags;
    for (const auto& p : o.params) flags += fmt::format("{}{} values", flags.empty() ? "" : " x ", p.values.size());
    if (o.samples > 0) flags += fmt::format("{}{} samples", flags.empty() ? "" : " x ", o.samples);
    throw ConfigError({Diagnostic{
        SourceMark{std::make_shared<const std::string>(o.params.empty() ? "--sample" : "--param"), 0, 0}, "",
        fmt::format("{} case{} x {} = {:.4g} runs, {:.4g} in this shard; a sweep runs at most {} per shard "
                    "(every run is loaded and validated before the first starts): split it with --shard K/N",
                    cases.size(), cases.size() == 1 ? "" : "s", flags, total_size, total_size / o.shards,
                    kMaxSweepRuns)}});
  }
  const long grid = static_cast<long>(grid_size);
  const long total = grid * static_cast<long>(cases.size());
  if (o.shards > total) {
    throw argument_error("--shard", fmt::format("{}/{}", o.shard, o.shards),
                         fmt::format("the study has {} runs: at most {} shards", total, total));
  }
  const ShardSlice slice = shard_slice(o.shard, o.shards, total);
  const long begin = slice.begin, end = slice.end;

  // the runs of this shard and their scenario options (cheap, serial)
  std::vector<SweepRun> runs;
  std::vector<ScenarioOptions> run_options;
  for (long index = begin; index < end; ++index) {
    SweepRun run;
    run.index = index;
    long rest = index % grid;
    run.case_name = cases[static_cast<std::size_t>(index / grid)];
    ScenarioOptions so = o.scenario;
    so.cases = {run.case_name};
    if (o.samples > 0) {
      run.sample = rest % samples;
      rest /= samples;
    }
    std::vector<std::string> values(o.params.size());
    for (std::size_t p = o.params.size(); p-- > 0;) {
      const long count = static_cast<long>(o.params[p].values.size());
      values[p] = o.params[p].values[static_cast<std::size_t>(rest % count)];
      rest /= count;
    }
    // the draws first (as --set would apply them), each shown as its --dist and sample in messages
    for (std::size_t d = 0; d < o.dists.size(); ++d) {
      run.draws.push_back(draw(o.dists[d], o.seed, static_cast<std::uint64_t>(run.sample), d));
      so.params.emplace_back(
          fmt::format("--dist {} sample {} ({}={})", o.dists[d].text, run.sample, o.dists[d].path, run.draws.back()),
          o.dists[d].path + "=" + run.draws.back());
    }
    for (std::size_t p = 0; p < o.params.size(); ++p)
      so.params.emplace_back(o.params[p].shown(), o.params[p].path + "=" + values[p]);
    run.values = values;
    runs.push_back(std::move(run));
    run_options.push_back(std::move(so));
  }
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(1, runs.size()))));

  // load and validate every run of this shard before running any, on the worker threads, each
  // parsing the file once; every error of every run, in run order as if loaded one after another.
  // The last task is the study's effective scenario (shard.yaml's hash).
  struct Loaded {
    std::unique_ptr<ScenarioCase> scenario_case;
    std::vector<Diagnostic> errors, warnings;
    std::exception_ptr failure;  // anything else, rethrown as a serial load would have thrown it
  };
  std::vector<Loaded> loaded(runs.size());
  std::string effective;
  std::exception_ptr study_failure;  // thrown where a serial sweep would have computed the study
  {
    std::atomic<std::size_t> next_load{0};
    auto loader = [&](std::optional<ScenarioSource>& source) {
      auto parsed = [&]() -> ScenarioSource& {
        if (!source) source.emplace(scenario);
        return *source;
      };
      for (std::size_t i = next_load++; i <= runs.size(); i = next_load++) {
        if (i == runs.size()) {
          try {
            effective = parsed().effective_yaml(o.scenario.sets);
          } catch (...) {
            study_failure = std::current_exception();
          }
          continue;
        }
        ScenarioOptions& so = run_options[i];
        so.warnings = &loaded[i].warnings;
        try {
          auto scenario_case = parsed().load(so);
          loaded[i].scenario_case = std::make_unique<ScenarioCase>(std::move(scenario_case.front()));
        } catch (const ConfigError& e) {
          loaded[i].errors = e.diagnostics();
        } catch (...) {
          loaded[i].failure = std::current_exception();
        }
      }
    };
    std::vector<std::thread> loaders;
    for (int j = 1; j < jobs; ++j) {
      loaders.emplace_back([&] {
        std::optional<ScenarioSource> source;
        loader(source);
      });
    }
    loader(own_source);
    for (auto& t : loaders) t.join();
  }
  std::vector<Diagnostic> errors, warnings;
  for (Loaded& l : loaded) {
    if (l.failure) std::rethrow_exception(l.failure);
    for (const Diagnostic& diag : l.errors) {
      const std::string text = diag.to_string();
      if (std::none_of(errors.begin(), errors.end(), [&](const Diagnostic& x) { return x.to_string() == text; }))
        errors.push_back(diag);
    }
    warnings.insert(warnings.end(), l.warnings.begin(), l.warnings.end());
  }
  if (!errors.empty()) throw ConfigError(std::move(errors));
  if (o.on_warnings) o.on_warnings(warnings);
  if (study_failure) std::rethrow_exception(study_failure);
  const YAML::Node study = sweep_study(scenario, o, cases, effective);
  if (!o.out_dir.empty()) {
    fs::create_directories(o.out_dir);
    remove_shard_file(o.out_dir);
  }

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
        if (o.traces && !o.out_dir.empty())
          ro.case_dir = (fs::path(o.out_dir) / "runs" / std::to_string(runs[i].index)).string();
        ro.cancel = o.cancel;
        for (std::size_t p = 0; p < o.params.size(); ++p) {
          ro.title_note += fmt::format("{}{}={}", p ? ", " : "", o.params[p].path, runs[i].values[p]);
        }
        runs[i].result = run_case(*loaded[i].scenario_case, ro);
        if (o.criterion) {
          try {
            runs[i].pass = o.criterion->evaluate(MetricsContext(runs[i].result.metrics)) != 0.0 ? 1 : 0;
          } catch (const ExpressionError&) {
            runs[i].pass = 0;  // it reads a metric without a value
          }
        }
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
          std::fprintf(stderr, "%s[%s%s] %zu/%zu runs%s", tty ? "\r" : "",
                       std::string(static_cast<std::size_t>(filled), '#').c_str(),
                       std::string(static_cast<std::size_t>(width - filled), ' ').c_str(), finished, runs.size(),
                       tty && finished != runs.size() ? "" : "\n");
        }
      }
    }
  };
  // the calling thread is one of the `jobs` (its heap is warm from the loads)
  std::vector<std::thread> pool;
  for (int j = 1; j < jobs; ++j) pool.emplace_back(worker);
  worker();
  for (auto& t : pool) t.join();
  std::string failed;
  for (std::size_t i = 0; i < runs.size(); ++i) {
    if (!failures[i].empty())
      failed +=
          fmt::format("{}run {} ({}): {}", failed.empty() ? "" : "\n", runs[i].index, runs[i].case_name, failures[i]);
  }
  bool complete = true;
  for (const auto& r : runs) complete = complete && r.result.completed;
  if (!complete) {
    // interrupted: the finished runs are kept in summary.partial.csv (never summary.csv, so a
    // partial table cannot pass for the whole one); their own files (--traces) are whole
    std::vector<SweepRun> finished;
    for (auto& r : runs)
      if (r.result.completed) finished.push_back(std::move(r));
    if (!o.out_dir.empty()) {
      write_file_atomically((fs::path(o.out_dir) / "summary.partial.csv").string(),
                            sweep_summary_csv(o.params, finished, true, o.dists, o.criterion.has_value()));
    }
    if (!failed.empty()) {
      throw SweepFailure(fmt::format("{}\nthe {} finished run{} are in {}", failed, finished.size(),
                                     finished.size() == 1 ? "" : "s",
                                     (fs::path(o.out_dir) / "summary.partial.csv").string()));
    }
    return finished;
  }
  if (!o.out_dir.empty()) {
    const std::string table = sweep_summary_csv(o.params, runs, o.shard == 1, o.dists, o.criterion.has_value());
    write_file_atomically((fs::path(o.out_dir) / "summary.csv").string(), table);
    if (o.criterion && o.shards == 1) {
      write_file_atomically((fs::path(o.out_dir) / "pass_rate.csv").string(), pass_rate_csv(table, o.params.size()));
    }
    write_shard_file(o.out_dir, study, slice);
  }
  return runs;
}

}  // namespace mvdc::sim
