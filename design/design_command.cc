#include "design/design_command.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <filesystem>
#include <iostream>

#include <fmt/format.h>

#include "design/design_spec.h"
#include "design/design_study.h"
#include "design/study_kinds.h"
#include "framework/diagnostics.h"
#include "studies/merge.h"
#include "studies/sweep.h"

namespace mvdc::design {

namespace {

namespace fs = std::filesystem;

// the stages of a table, the chosen point, the files
void print_summary(const DesignSpec& spec, const DesignResult& r, const std::string& out_dir, bool whole,
                   std::FILE* out) {
  long stages[5] = {0, 0, 0, 0, 0};
  for (const Candidate& c : r.candidates) ++stages[static_cast<int>(c.stage)];
  std::fprintf(out, "%s\n",
               fmt::format("{} points: {} screened out, {} nominal failed, {} rejected, {} undecided, {} certified; "
                           "{} simulation{}, {} analys{}",
                           r.candidates.size(), stages[0], stages[1], stages[2], stages[3], stages[4], r.runs,
                           r.runs == 1 ? "" : "s", r.analyses, r.analyses == 1 ? "is" : "es")
                   .c_str());
  if (!whole) {
    std::fprintf(out, "shard written to %s (mvdc merge joins the shards and finishes the design)\n", out_dir.c_str());
    return;
  }
  if (r.chosen < 0) {
    std::vector<long> ended(spec.requirements.size(), 0);
    for (const Candidate& c : r.candidates)
      if (c.failed_requirement >= 0) ++ended[static_cast<std::size_t>(c.failed_requirement)];
    const auto most = std::max_element(ended.begin(), ended.end());
    std::string which;
    if (most != ended.end() && *most > 0)
      which = fmt::format("; requirement {} ({}) ended {} of the {} points", most - ended.begin() + 1,
                          spec.requirements[static_cast<std::size_t>(most - ended.begin())].name, *most,
                          r.candidates.size());
    std::fprintf(out, "no point meets the requirements%s: see %s\n", which.c_str(),
                 (fs::path(out_dir) / "report.md").c_str());
    return;
  }
  const Candidate& c = r.candidates[static_cast<std::size_t>(r.chosen)];
  std::string values;
  for (std::size_t p = 0; p < spec.parameters.size(); ++p)
    values += fmt::format("{}{} = {}", p ? ", " : "", spec.parameters[p].name, c.values[p]);
  std::fprintf(
      out, "%s\n",
      fmt::format("chosen: point {} ({}), {} = {:.6g}; {} in {}", c.point, values, spec.objective.expression.text(),
                  c.objective, "design.yaml, candidates.csv, report.md", out_dir)
          .c_str());
}

int status_of(const DesignResult& r) { return r.finished && r.chosen < 0 ? 1 : 0; }

}  // namespace

int run_design_command(const DesignCommand& command, const std::atomic<bool>* cancel, std::FILE* out) {
  const auto wall_start = std::chrono::steady_clock::now();
  std::vector<Diagnostic> warnings;
  const DesignSpec spec = load_design_spec(command.spec, &warnings);
  if (command.werror && !warnings.empty()) {
    for (auto& w : warnings) w.warning = false;
    throw ConfigError(std::move(warnings));
  }
  for (const auto& w : warnings) std::cerr << w.to_string() << '\n';
  DesignOptions options;
  options.jobs = command.jobs;
  if (!command.shard.empty()) std::tie(options.shard, options.shards) = sim::parse_shard(command.shard);
  options.seed = command.seed;
  options.out_dir = command.out_dir.empty()
                        ? (fs::path("out") / (fs::path(command.spec).stem().string() + "_design")).string()
                        : command.out_dir;
  options.cancel = cancel;
  const DesignResult result = run_design(spec, options);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
  if (cancel && cancel->load()) {
    if (options.shards == 1 && fs::exists(fs::path(options.out_dir) / "candidates.csv"))
      std::fprintf(out, "interrupted while finishing: %s is whole; `mvdc merge %s --out DIR` finishes the design\n",
                   (fs::path(options.out_dir) / "candidates.csv").c_str(), options.out_dir.c_str());
    else
      std::fprintf(out, "interrupted: the %zu points finished are in %s\n", result.candidates.size(),
                   (fs::path(options.out_dir) / "candidates.partial.csv").c_str());
    return 130;
  }
  print_summary(spec, result, options.out_dir, options.shards == 1, out);
  std::fprintf(out, "wall time %.1f s, %.1f core-seconds (%d job%s)\n", wall, result.core_seconds, command.jobs,
               command.jobs == 1 ? "" : "s");
  return status_of(result);
}

namespace {

// a design's study names its spec: the merged candidates are finished from it
void check_design_study(const ConfigNode& study, long, Diagnostics& d) {
  for (const char* key : {"spec", "seed", "spec_hash"}) {
    if (!study.find(key)) d.error(study.mark(), "study", fmt::format("missing required key '{}'", key));
  }
}

// after a merge: the candidates finished (the stages after the nominal runs) and summarised
int finish_merge(const sim::MergedStudy& merged, const sim::MergeContext& context) {
  auto text = [&](const char* key) { return merged.study.find(key)->text(); };  // check_design_study found them
  const std::string spec_path = text("spec");
  const std::uint64_t seed = std::stoull(text("seed"));
  const DesignResult result =
      finish_merged_design(merged.table, spec_path, seed, context.out_dir, context.jobs, text("spec_hash"));
  const DesignSpec spec = load_design_spec(spec_path);
  print_summary(spec, result, context.out_dir, true, context.out);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - context.started).count();
  std::fprintf(context.out, "wall time %.1f s, %.1f core-seconds (%d job%s)\n", wall, result.core_seconds, context.jobs,
               context.jobs == 1 ? "" : "s");
  return status_of(result);
}

}  // namespace

const sim::StudyKind& design_study_kind() {
  static const sim::StudyKind kind{
      .name = "design",
      .table = "candidates.csv",
      .items = "points",
      .numbered_rows = true,
      .check_study = check_design_study,
      .finish = finish_merge,
  };
  return kind;
}

int run_merge_command(const std::vector<std::string>& dirs, const std::string& out_dir, int jobs, std::FILE* out) {
  const sim::MergeContext context{dirs.size(), out_dir, jobs, out, std::chrono::steady_clock::now()};
  const sim::MergedStudy merged = sim::merge_shards(dirs, out_dir, study_kinds());
  const sim::StudyKind& kind = *merged.study_kind;
  std::fprintf(out, "%zu shards, %ld %s; merged into %s\n", dirs.size(), merged.total, kind.items.c_str(),
               (fs::path(out_dir) / kind.table).c_str());
  return kind.finish ? kind.finish(merged, context) : 0;
}

}  // namespace mvdc::design
