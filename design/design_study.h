// `mvdc design SPEC --out DIR [--jobs N] [--shard K/N] [--seed S]` (docs/design.md): every point of
// the spec's grid goes through three stages, each only when it passed the one before:
//
//   1. screen   the analysis at the nominal conditions (cheap); requirements that read only
//               analysis values, parameters and conditions are judged here;
//   2. nominal  one simulation at the nominal conditions; every requirement judged, the objective
//               measured;
//   3. certify  Monte Carlo over the conditions in batches of `batch` samples (sample s draws the
//               same conditions for every point: common random numbers); after each batch a point
//               is certified when the Wilson 95 % lower bound of every requirement's pass rate
//               reaches its probability, rejected when some upper bound falls below it, undecided
//               at `max_samples`.
//
// A point's row depends only on the spec, the seed and the point: a shard (K of N, a contiguous
// slice of the grid) writes its rows and DIR/shard.yaml, and `mvdc merge` of the shards then
// finishes the design exactly as one machine would (the same bytes). Finishing chooses the
// certified point with the best objective (ties: the lower point index), compares it with the
// baseline on `compare_samples` common samples, and writes DIR/design.yaml (the scenario with the
// chosen values applied and the requirements as `expect:`, runnable with `mvdc run`/`mvdc test`),
// DIR/candidates.csv, DIR/report.md and DIR/pareto.png, each atomically.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "design/design_spec.h"

namespace mvdc::design {

enum class Stage { kScreenedOut, kNominalFailed, kRejected, kUndecided, kCertified };

/// The word of a stage in candidates.csv and the report: screened_out, nominal_failed, rejected,
/// undecided, certified.
const char* stage_name(Stage stage);

/// One grid point's row of candidates.csv.
struct Candidate {
  long point = 0;                   ///< index in the grid (the last parameter varies fastest)
  std::vector<std::string> values;  ///< one per parameter, YAML text
  Stage stage = Stage::kScreenedOut;
  std::vector<double> analysis;   ///< analysis_metric_names() at nominal (NaN: none)
  std::vector<double> metrics;    ///< summary_metric_names() of the nominal run (NaN: none or not run)
  double objective = 0.0;         ///< at the nominal run (NaN: not run)
  std::vector<int> nominal_pass;  ///< per requirement: 1, 0, or -1 not judged at this stage
  long samples = 0;               ///< Monte Carlo samples run
  std::vector<long> passed;       ///< per requirement, of `samples`
  int failed_requirement = -1;    ///< the requirement that ended the point (-1: none)
  std::string note;               ///< why a stage failed when no requirement did (the analysis failed, ...)
};

struct DesignOptions {
  int jobs = 1;
  int shard = 1, shards = 1;
  std::uint64_t seed = 1;
  std::string out_dir;
  bool progress = true;  ///< one progress line on stderr
  const std::atomic<bool>* cancel = nullptr;
};

struct DesignResult {
  std::vector<Candidate> candidates;  ///< this shard's rows, in point order
  bool finished = false;              ///< the whole grid was here (not a shard): the design was finished
  long chosen = -1;                   ///< the chosen point (-1: none certified)
  std::string design_yaml;            ///< DIR/design.yaml's text (empty: no feasible point)
  std::string report;                 ///< DIR/report.md's text
  long runs = 0;                      ///< simulations run, all stages and the comparison
  long analyses = 0;                  ///< analyses run
  double core_seconds = 0.0;          ///< CPU time of the workers, s
};

/// Runs the design (or one shard of it). Throws ConfigError for a bad spec or option (before
/// anything is written), std::runtime_error when an output cannot be written. When `cancel` is
/// set the points finished so far go to DIR/candidates.partial.csv (and to `candidates`) instead.
DesignResult run_design(const DesignSpec& spec, const DesignOptions& options);

/// `mvdc merge` of design shards: `candidates_csv` is the merged table; finishes the design into
/// out_dir as run_design does unsharded (spec re-read from the study's `spec:` path, checked
/// against its hash `spec_hash` when given: ConfigError when the file changed).
DesignResult finish_merged_design(const std::string& candidates_csv, const std::string& spec_path, std::uint64_t seed,
                                  const std::string& out_dir, int jobs, const std::string& spec_hash = {});

}  // namespace mvdc::design
