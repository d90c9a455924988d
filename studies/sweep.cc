#include "studies/sweep.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <thread>

#include <fmt/format.h>

#include "runner/atomic_file.h"
#include "scenario/expectations.h"
#include "scenario/overrides.h"
#include "studies/executor.h"
#include "studies/grid.h"
#include "studies/merge.h"
#include "studies/pass_rate.h"
#include "studies/progress.h"
#include "studies/shard_file.h"
#include "studies/sweep_plan.h"

namespace mvdc::sim {

namespace {

// what defines the grid, for shard.yaml: equal in every shard of one study
// (`effective`: effective_scenario_yaml(scenario, o.scenario.sets))
YAML::Node sweep_study(const std::string& scenario, const SweepOptions& o, const std::vector<std::string>& cases,
                       const std::string& effective) {
  YAML::Node study;
  study["kind"] = "sweep";
  study["scenario"] = scenario;
  study["scenario_hash"] = content_hash(effective);
  study["sets"] = YAML::Node(YAML::NodeType::Sequence);
  for (const auto& s : o.scenario.sets) study["sets"].push_back(s.argument);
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

struct LoadedRun {
  std::unique_ptr<ScenarioCase> scenario_case;  ///< freed by the worker that ran it
  std::vector<Diagnostic> errors, warnings;
  std::exception_ptr failure;  ///< anything else, rethrown as a serial load would have thrown it
};

struct LoadedRuns {
  std::vector<LoadedRun> cases;      ///< one per run
  std::string effective;             ///< the study's effective scenario (shard.yaml's hash)
  std::exception_ptr study_failure;  ///< thrown where a serial sweep would have computed the study
};

// Loads and validates every run of this shard before running any, on `jobs` threads (the calling
// one with `own_source`), each parsing the file once and freeing it when it has no more to load;
// the last job is the study's effective scenario.
LoadedRuns load_runs(const std::string& scenario, const SweepOptions& o, std::vector<ScenarioOptions>& run_options,
                     std::optional<ScenarioSource>& own_source, int jobs) {
  LoadedRuns out;
  out.cases.resize(run_options.size());
  const std::size_t count = run_options.size() + 1;
  std::vector<std::optional<ScenarioSource>> sources(static_cast<std::size_t>(studies::worker_count(count, jobs)));
  auto source_of = [&](int worker) -> std::optional<ScenarioSource>& {
    return worker == 0 ? own_source : sources[static_cast<std::size_t>(worker)];
  };
  auto parsed = [&](int worker) -> ScenarioSource& {
    std::optional<ScenarioSource>& source = source_of(worker);
    if (!source) source.emplace(scenario);
    return *source;
  };
  studies::WorkerHooks hooks;
  hooks.on_end = [&](int worker) {
    if (worker != 0) sources[static_cast<std::size_t>(worker)].reset();  // freed on its own thread
  };
  studies::execute(
      count, jobs,
      [&](std::size_t i, int worker) {
        if (i == run_options.size()) {
          try {
            out.effective = parsed(worker).effective_yaml(o.scenario.sets);
          } catch (...) {
            out.study_failure = std::current_exception();
          }
          return;
        }
        LoadedRun& l = out.cases[i];
        ScenarioOptions& so = run_options[i];
        so.warnings = &l.warnings;
        try {
          auto scenario_case = parsed(worker).load(so);
          l.scenario_case = std::make_unique<ScenarioCase>(std::move(scenario_case.front()));
        } catch (const ConfigError& e) {
          l.errors = e.diagnostics();
        } catch (...) {
          l.failure = std::current_exception();
        }
      },
      [](std::size_t) {}, nullptr, hooks);
  return out;
}

// every error of every run, in run order as if loaded one after another (each once), then the
// warnings to on_warnings
void report_loads(const LoadedRuns& loaded, const SweepOptions& o) {
  std::vector<Diagnostic> errors, warnings;
  for (const LoadedRun& l : loaded.cases) {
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
  if (loaded.study_failure) std::rethrow_exception(loaded.study_failure);
}

// one run on the calling worker: its result and the criterion's verdict in `run`
void run_one(SweepRun& run, const ScenarioCase& scenario_case, const SweepOptions& o) {
  RunOptions ro;
  if (o.traces && !o.out_dir.empty())
    ro.case_dir = (std::filesystem::path(o.out_dir) / "runs" / std::to_string(run.index)).string();
  ro.cancel = o.cancel;
  for (std::size_t p = 0; p < o.params.size(); ++p) {
    ro.title_note += fmt::format("{}{}={}", p ? ", " : "", o.params[p].path, run.values[p]);
  }
  run.result = run_case(scenario_case, ro);
  if (o.criterion) {
    try {
      run.pass = o.criterion->evaluate(MetricsContext(run.result.metrics)) != 0.0 ? 1 : 0;
    } catch (const ExpressionError&) {
      run.pass = 0;  // it reads a metric without a value
    }
  }
}

// A file whose text is known before the runs (shard.yaml): written at once and fsynced on a thread
// of its own while the runs run, so that after the last run it is only renamed (the whole process
// waited for one more fsync there, 0.6 ms on an idle disk, tens of ms while another process
// writes). Until commit() it is a temporary file, removed if the sweep does not get there.
class SyncedEarly {
 public:
  SyncedEarly(const std::string& path, const std::string& text) : file_(path) {
    file_.write(text);
    sync_ = std::thread([this] { file_.sync(); });
  }
  ~SyncedEarly() {
    if (sync_.joinable()) sync_.join();
  }
  SyncedEarly(const SyncedEarly&) = delete;
  SyncedEarly& operator=(const SyncedEarly&) = delete;
  void commit() {
    sync_.join();
    file_.commit();
  }

 private:
  AtomicFile file_;
  std::thread sync_;
};

// Runs every loaded run on `jobs` threads (each run owns its world and controller; the calling
// thread is one of them, its heap warm from the loads); returns each run's failure message
// (empty: none). What the runs leave is freed on the threads, not after them: each case when it
// has run, the calling thread's parsed file while the others start.
std::vector<std::string> execute_runs(std::vector<SweepRun>& runs, std::vector<LoadedRun>& loaded,
                                      std::optional<ScenarioSource>& own_source, const SweepOptions& o, int jobs) {
  std::vector<std::string> failures(runs.size());
  studies::Progress progress(o.progress);
  progress.begin(static_cast<long>(runs.size()),
                 [](long done, long total) { return studies::progress_bar(done, total) + " runs"; });
  studies::WorkerHooks hooks;
  hooks.on_start = [&](int worker) {
    if (worker == 0) own_source.reset();
  };
  studies::execute(
      runs.size(), jobs,
      [&](std::size_t i, int) {
        try {
          run_one(runs[i], *loaded[i].scenario_case, o);
        } catch (const std::exception& e) {
          // this run failed; the others go on, and the finished ones are kept
          failures[i] = e.what();
          runs[i].result.completed = false;
        }
        loaded[i].scenario_case.reset();
      },
      [&](std::size_t) { progress.step(); }, o.cancel, hooks);
  return failures;
}

// The outputs of the finished runs: summary.csv, pass_rate.csv and shard.yaml (last) when every
// run completed; otherwise summary.partial.csv (shard.yaml is not written), and SweepFailure when
// some run failed.
std::vector<SweepRun> finish_sweep(std::vector<SweepRun> runs, const std::vector<std::string>& failures,
                                   SyncedEarly* shard_file, const SweepOptions& o) {
  namespace fs = std::filesystem;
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
    shard_file->commit();
  }
  return runs;
}

}  // namespace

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

namespace {

// a merged sweep with a criterion: its pass rates
std::vector<ReducedFile> reduce_sweep(const ConfigNode& study, const std::string& table) {
  std::vector<ReducedFile> files;
  const auto criterion = study.find("criterion");
  if (criterion && !criterion->text().empty()) {
    const auto params = study.find("params");
    files.push_back({"pass_rate.csv", pass_rate_csv(table, params ? params->size() : 0)});
  }
  return files;
}

// after a merge: the criterion and its pass rates printed
int report_merged_sweep(const MergedStudy& merged, const MergeContext& context) {
  if (!merged.reduced.empty()) {
    std::fprintf(context.out, "criterion: %s\n", merged.study.find("criterion")->text().c_str());
    std::fputs(pass_rate_text(merged.reduced.front().text).c_str(), context.out);
  }
  return 0;
}

}  // namespace

const StudyKind& sweep_study_kind() {
  static const StudyKind kind{
      .name = "sweep",
      .table = "summary.csv",
      .items = "runs",
      .numbered_rows = true,
      .reduce = reduce_sweep,
      .finish = report_merged_sweep,
  };
  return kind;
}

std::vector<SweepRun> run_sweep(const std::string& scenario, const SweepOptions& o) {
  // the grid: cases outermost, then the params, first param slowest; the file parsed here is
  // the calling thread's for loading its share of the runs
  std::optional<ScenarioSource> own_source;
  if (o.scenario.cases.empty()) own_source.emplace(scenario);
  const std::vector<std::string> cases = own_source ? own_source->case_names() : o.scenario.cases;
  check_sweep_options(o);
  const SweepGrid grid = sweep_grid(o, cases.size());
  SweepPlan plan = plan_runs(o, cases, grid);
  const int jobs = std::max(1, std::min<int>(o.jobs, static_cast<int>(std::max<std::size_t>(1, plan.runs.size()))));
  LoadedRuns loaded = load_runs(scenario, o, plan.options, own_source, jobs);
  report_loads(loaded, o);
  std::optional<SyncedEarly> shard_file;
  if (!o.out_dir.empty()) {
    std::filesystem::create_directories(o.out_dir);
    remove_shard_file(o.out_dir);
    shard_file.emplace((std::filesystem::path(o.out_dir) / kShardFileName).string(),
                       shard_file_text(sweep_study(scenario, o, cases, loaded.effective), grid.slice));
  }
  const std::vector<std::string> failures = execute_runs(plan.runs, loaded.cases, own_source, o, jobs);
  return finish_sweep(std::move(plan.runs), failures, shard_file ? &*shard_file : nullptr, o);
}

}  // namespace mvdc::sim
