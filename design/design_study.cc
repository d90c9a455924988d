#include "design/design_study.h"

#include <algorithm>
#include <ctime>
#include <exception>
#include <filesystem>
#include <memory>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "design/design_evaluator.h"
#include "design/design_outputs.h"
#include "design/design_progress.h"
#include "design/design_table.h"
#include "framework/diagnostics.h"
#include "runner/atomic_file.h"
#include "studies/ordered_jobs.h"
#include "studies/shard_file.h"

namespace mvdc::design {

namespace {

namespace fs = std::filesystem;

ConfigError option_error(const std::string& option, const std::string& message) {
  return ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>(option), 1, 1}, "", message}});
}

double cpu_seconds() { return static_cast<double>(std::clock()) / CLOCKS_PER_SEC; }

// the files of a finished design: removed when a run into the folder starts
constexpr const char* kFinishedFiles[] = {"design.yaml", "report.md", "pareto.png", "candidates.partial.csv"};

// the deterministic counts of a grid's evaluations (what evaluate_nominal and the batches made for each row)
void count_rows(const StudyPlan& plan, const std::vector<Candidate>& rows, long& runs, long& analyses) {
  for (const Candidate& c : rows) {
    analyses += 1 + (plan.sample_analysis ? c.samples : 0);
    runs += (c.stage == Stage::kScreenedOut ? 0 : 1) + c.samples;
  }
}

// chooses, compares and writes design.yaml, report.md and pareto.png from the whole table
DesignResult finish(const DesignSpec& spec, std::uint64_t seed, const std::vector<Candidate>& rows,
                    const std::string& out_dir, int jobs, const std::atomic<bool>* cancel, DesignProgress& progress) {
  DesignResult result;
  const double cpu_start = cpu_seconds();
  const StudyPlan plan = make_plan(spec, seed);
  FinishedDesign d;
  d.spec = &spec;
  d.seed = seed;
  d.candidates = &rows;
  count_rows(plan, rows, d.runs, d.analyses);
  for (const Candidate& c : rows) {
    if (c.stage != Stage::kCertified) continue;
    const bool better =
        d.chosen < 0 || (spec.objective.minimize ? c.objective < rows[static_cast<std::size_t>(d.chosen)].objective
                                                 : c.objective > rows[static_cast<std::size_t>(d.chosen)].objective);
    if (better) d.chosen = c.point;
  }
  SourcePool pool(spec.scenario);
  StudyCounters counters;
  if (!spec.baseline.empty()) {
    Candidate baseline;
    bool certify = false;
    if (!evaluate_nominal(plan, pool, -1, spec.baseline, cancel, counters, baseline, certify)) return result;
    d.baseline = baseline;
  }
  const Candidate* chosen = d.chosen >= 0 ? &rows[static_cast<std::size_t>(d.chosen)] : nullptr;
  if (chosen && d.baseline && spec.compare_samples > 0) {
    const auto n = static_cast<std::size_t>(spec.compare_samples);
    std::vector<SampleOutcome> outcomes(2 * n);
    progress.begin("comparison samples", static_cast<long>(2 * n));
    const bool whole = sim::run_ordered_jobs(
        2 * n, jobs,
        [&](std::size_t i) {
          PooledSource source(pool);
          const auto o = evaluate_sample(plan, source.get(), i < n ? chosen->values : spec.baseline,
                                         static_cast<long>(i % n), true, cancel, counters);
          if (o) outcomes[i] = *o;  // else interrupted: run_ordered_jobs says so
        },
        [&](std::size_t) { progress.item(); }, cancel);
    progress.end();
    if (!whole) return result;
    Comparison m;
    m.samples = spec.compare_samples;
    m.chosen_passed.assign(spec.requirements.size(), 0);
    m.baseline_passed.assign(spec.requirements.size(), 0);
    double chosen_sum = 0.0, baseline_sum = 0.0;
    for (std::size_t s = 0; s < n; ++s) {
      const SampleOutcome& mine = outcomes[s];
      const SampleOutcome& theirs = outcomes[n + s];
      bool all = true;
      for (std::size_t r = 0; r < spec.requirements.size(); ++r) {
        m.chosen_passed[r] += mine.pass[r] ? 1 : 0;
        m.baseline_passed[r] += theirs.pass[r] ? 1 : 0;
        all = all && theirs.pass[r];
      }
      if (!all) continue;
      ++m.baseline_ok;
      if (std::isnan(mine.objective) || std::isnan(theirs.objective)) continue;
      ++m.both_measured;
      chosen_sum += mine.objective;
      baseline_sum += theirs.objective;
    }
    if (m.both_measured > 0) {
      m.chosen_mean = chosen_sum / static_cast<double>(m.both_measured);
      m.baseline_mean = baseline_sum / static_cast<double>(m.both_measured);
    }
    d.comparison = m;
  }
  d.runs += counters.runs;
  d.analyses += counters.analyses;

  result.finished = true;
  result.chosen = d.chosen;
  if (chosen) {
    PooledSource source(pool);
    result.design_yaml = design_yaml(
        d, load_point(source.get(), spec, chosen->values, nominal_conditions(spec), "nominal").effective_yaml);
  }
  result.report = design_report(d);
  result.runs = d.runs;
  result.analyses = d.analyses;
  if (!out_dir.empty()) {
    if (chosen) write_file_atomically((fs::path(out_dir) / "design.yaml").string(), result.design_yaml);
    write_file_atomically((fs::path(out_dir) / "report.md").string(), result.report);
    std::string note;
    if (!draw_pareto(d, (fs::path(out_dir) / "pareto.png").string(), note)) progress.note(note);
  }
  result.core_seconds = cpu_seconds() - cpu_start;
  return result;
}

// The options against the plan: --jobs, --shard K/N; the slice of the grid this shard evaluates.
sim::ShardSlice checked_slice(const DesignSpec& spec, const DesignOptions& o, const StudyPlan& plan) {
  if (plan.grid.size == 0) throw option_error(spec.file, "the design has no point (no parameter)");
  if (o.shards < 1 || o.shard < 1 || o.shard > o.shards)
    throw option_error(fmt::format("--shard {}/{}", o.shard, o.shards), "expected K/N with 1 <= K <= N, e.g. 2/4");
  if (o.shards > plan.grid.size)
    throw option_error(fmt::format("--shard {}/{}", o.shard, o.shards),
                       fmt::format("the design has {} points: at most {} shards", plan.grid.size, plan.grid.size));
  return sim::shard_slice(o.shard, o.shards, plan.grid.size);
}

// The slice's rows as the design goes: which are finished, which still to certify.
struct SliceRows {
  explicit SliceRows(std::size_t count) : rows(count), done(count, 0), to_certify(count, 0) {}
  std::vector<Candidate> rows;
  std::vector<char> done, to_certify;
};

// Every point of the slice through the screen and the nominal run, on `jobs` threads.
void evaluate_points(const StudyPlan& plan, SourcePool& pool, const sim::ShardSlice& slice, const DesignOptions& o,
                     StudyCounters& counters, DesignProgress& progress, SliceRows& s) {
  sim::run_ordered_jobs(
      s.rows.size(), o.jobs,
      [&](std::size_t i) {
        const long point = slice.begin + static_cast<long>(i);
        bool certify = false;
        if (!evaluate_nominal(plan, pool, point, plan.grid.at(point), o.cancel, counters, s.rows[i], certify)) return;
        (certify ? s.to_certify : s.done)[i] = 1;
      },
      [&](std::size_t i) {
        if (s.done[i]) progress.point(s.rows[i]);
      },
      o.cancel);
}

// The survivors' batches, round by round: every sample of a round on `jobs` threads (each point's
// verdicts depend only on its samples, whichever thread ran them).
void certify_points(const DesignSpec& spec, const StudyPlan& plan, SourcePool& pool, const DesignOptions& o,
                    StudyCounters& counters, DesignProgress& progress, SliceRows& s) {
  std::vector<Candidate>& rows = s.rows;
  std::vector<std::size_t> open;
  for (std::size_t i = 0; i < rows.size(); ++i)
    if (s.to_certify[i]) open.push_back(i);
  while (!open.empty() && !(o.cancel && o.cancel->load())) {
    std::vector<std::pair<std::size_t, long>> tasks;  // (row, sample)
    for (std::size_t i : open)
      for (long k = 0; k < next_batch(spec, rows[i]); ++k) tasks.emplace_back(i, rows[i].samples + k);
    std::vector<SampleOutcome> outcomes(tasks.size());
    const bool whole = sim::run_ordered_jobs(
        tasks.size(), o.jobs,
        [&](std::size_t t) {
          PooledSource source(pool);
          auto outcome = evaluate_sample(plan, source.get(), rows[tasks[t].first].values, tasks[t].second, false,
                                         o.cancel, counters);
          if (outcome) outcomes[t] = std::move(*outcome);  // else interrupted: run_ordered_jobs says so
        },
        [&](std::size_t) { progress.sample(); }, o.cancel);
    if (!whole) break;
    std::vector<std::size_t> still_open;
    std::size_t t = 0;
    for (std::size_t i : open) {
      const long n = next_batch(spec, rows[i]);
      const std::vector<SampleOutcome> batch(
          outcomes.begin() + static_cast<std::ptrdiff_t>(t),
          outcomes.begin() + static_cast<std::ptrdiff_t>(t + static_cast<std::size_t>(n)));
      t += static_cast<std::size_t>(n);
      if (add_batch(spec, batch, rows[i])) {
        s.done[i] = 1;
        progress.point(rows[i]);
      } else {
        still_open.push_back(i);
      }
    }
    open = std::move(still_open);
  }
}

// An interrupted design: the finished points (their rows whole), kept apart from candidates.csv.
DesignResult interrupted(const DesignSpec& spec, const DesignOptions& o, const SliceRows& s,
                         const StudyCounters& counters) {
  DesignResult result;
  std::vector<Candidate> finished;
  for (std::size_t i = 0; i < s.rows.size(); ++i)
    if (s.done[i]) finished.push_back(s.rows[i]);
  if (!o.out_dir.empty())
    write_file_atomically((fs::path(o.out_dir) / "candidates.partial.csv").string(),
                          candidates_csv(spec, finished, true));
  result.candidates = std::move(finished);
  result.runs = counters.runs;
  result.analyses = counters.analyses;
  return result;
}

// candidates.csv, then shard.yaml (the table is whole: a merge of this one folder can finish it).
void write_table(const DesignSpec& spec, const DesignOptions& o, const sim::ShardSlice& slice,
                 const std::string& table) {
  write_file_atomically((fs::path(o.out_dir) / "candidates.csv").string(), table);
  YAML::Node study;
  study["kind"] = "design";
  study["spec"] = spec.file;
  study["spec_hash"] = sim::content_hash(spec.text);
  study["seed"] = o.seed;
  sim::write_shard_file(o.out_dir, study, slice);
}

}  // namespace

const char* stage_name(Stage stage) {
  switch (stage) {
    case Stage::kScreenedOut: return "screened_out";
    case Stage::kNominalFailed: return "nominal_failed";
    case Stage::kRejected: return "rejected";
    case Stage::kUndecided: return "undecided";
    case Stage::kCertified: return "certified";
  }
  return "?";
}

DesignResult run_design(const DesignSpec& spec, const DesignOptions& o) {
  const double cpu_start = cpu_seconds();
  if (o.jobs < 1) throw option_error(fmt::format("--jobs {}", o.jobs), "expected at least 1");
  const StudyPlan plan = make_plan(spec, o.seed);
  const sim::ShardSlice slice = checked_slice(spec, o, plan);
  SourcePool pool(spec.scenario);
  // the bad input a design meets most often, before anything is written: the slice's first point
  // at the nominal conditions and the first batch's draws
  check_loads(plan, pool, plan.grid.at(slice.begin), std::min(spec.batch, spec.max_samples));
  if (!o.out_dir.empty()) {
    fs::create_directories(o.out_dir);
    sim::remove_shard_file(o.out_dir);
    std::error_code ec;
    for (const char* f : kFinishedFiles) fs::remove(fs::path(o.out_dir) / f, ec);
  }

  const auto count = static_cast<std::size_t>(slice.end - slice.begin);
  SliceRows s(count);
  StudyCounters counters;
  DesignProgress progress(o.progress);
  progress.begin("points", static_cast<long>(count));
  evaluate_points(plan, pool, slice, o, counters, progress, s);
  certify_points(spec, plan, pool, o, counters, progress, s);
  progress.end();

  DesignResult result;
  if (o.cancel && o.cancel->load()) {
    result = interrupted(spec, o, s, counters);
    result.core_seconds = cpu_seconds() - cpu_start;
    return result;
  }
  const std::string table = candidates_csv(spec, s.rows, o.shard == 1);
  if (!o.out_dir.empty()) write_table(spec, o, slice, table);
  if (o.shards == 1) {
    // finished from the table as a merge finishes it: the same bytes
    result = finish(spec, o.seed, parse_candidates_csv(spec, table, "candidates.csv"), o.out_dir, o.jobs, o.cancel,
                    progress);
  } else {
    result.runs = counters.runs;
    result.analyses = counters.analyses;
  }
  result.candidates = std::move(s.rows);
  result.core_seconds = cpu_seconds() - cpu_start;
  return result;
}

DesignResult finish_merged_design(const std::string& candidates_csv_text, const std::string& spec_path,
                                  std::uint64_t seed, const std::string& out_dir, int jobs,
                                  const std::string& spec_hash) {
  const DesignSpec spec = load_design_spec(spec_path);
  if (!spec_hash.empty() && sim::content_hash(spec.text) != spec_hash) {
    throw ConfigError({Diagnostic{SourceMark{std::make_shared<const std::string>(spec_path), 0, 0}, "",
                                  fmt::format("the spec changed since the shards ran (its hash is {}, the shards' {}): "
                                              "run the design again",
                                              sim::content_hash(spec.text), spec_hash)}});
  }
  const std::vector<Candidate> rows =
      parse_candidates_csv(spec, candidates_csv_text, (fs::path(out_dir) / "candidates.csv").string());
  if (static_cast<long>(rows.size()) != design_grid(spec).size) {
    throw ConfigError({Diagnostic{
        SourceMark{std::make_shared<const std::string>(spec_path), 0, 0}, "",
        fmt::format("the shards hold {} points, the spec's grid has {}", rows.size(), design_grid(spec).size)}});
  }
  DesignProgress progress(true);
  DesignResult result = finish(spec, seed, rows, out_dir, jobs, nullptr, progress);
  result.candidates = rows;
  return result;
}

}  // namespace mvdc::design
