// `mvdc sweep`: a parameter grid over a scenario's cases, run in parallel, one summary row per run.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/expression.h"
#include "runner/runner.h"
#include "studies/distribution.h"
#include "studies/study_kind.h"

namespace mvdc::sim {

struct SweepParam {
  std::string path;                 ///< dotted key path, as for --set
  std::vector<std::string> values;  ///< YAML texts
  std::string given = {};           ///< the --param argument as given, for messages (empty: PATH=v1,v2,...)

  /// "--param PATH=v1,v2,...": how messages name this parameter.
  std::string shown() const;
};

/// Parses "PATH=v1,v2,..." (commas inside [] or {} do not split). Throws ConfigError.
SweepParam parse_sweep_param(const std::string& argument);
/// Parses "K/N" with 1 <= K <= N. Throws ConfigError.
std::pair<int, int> parse_shard(const std::string& argument);

struct SweepOptions {
  std::vector<SweepParam> params;
  ScenarioOptions scenario;  ///< --set and --case
  int jobs = 1;
  int shard = 1, shards = 1;
  std::string out_dir;
  bool traces = false;  ///< also write each run's trace, summary and plot under out_dir/runs/<run>/
  // Monte Carlo (docs/cluster.md): `samples` draws of `dists` per grid point, the sample index
  // innermost; sample s draws the same values at every grid point (common random numbers)
  long samples = 0;                 ///< --sample N (0: no Monte Carlo)
  std::uint64_t seed = 1;           ///< --seed S
  std::vector<Distribution> dists;  ///< --dist PATH=NAME(ARGS)
  /// --criterion: a condition over the metrics; adds a `pass` column (1/0; a run whose condition
  /// reads a metric without a value, e.g. a settling_time that never came, fails) and, when the
  /// table is whole, out_dir/pass_rate.csv
  std::optional<Expression> criterion;
  bool progress = true;
  const std::atomic<bool>* cancel = nullptr;
  /// Called once with the warnings of every run after validation, before any run (may throw).
  std::function<void(const std::vector<Diagnostic>&)> on_warnings = {};
};

/// The most runs one sweep shard may hold (each is loaded and validated before the first starts).
inline constexpr long kMaxSweepRuns = 100'000;

/// A run that failed while running (its outputs could not be written, say); the message names
/// every failed run, and the finished runs are in out_dir/summary.partial.csv.
class SweepFailure : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct SweepRun {
  long index = 0;  ///< global run number over the whole grid
  std::string case_name;
  std::vector<std::string> values;  ///< one per param
  long sample = -1;                 ///< Monte Carlo sample index (-1: none)
  std::vector<std::string> draws;   ///< one per dist
  RunResult result;
  int pass = -1;  ///< the criterion's verdict (1/0; -1: no criterion)
};

/// Loads and validates every run of this shard first (all errors of all runs before any run), then
/// runs them on `jobs` threads and writes out_dir/summary.csv atomically. A run that fails does
/// not stop the others: the finished ones go to out_dir/summary.partial.csv and SweepFailure is
/// thrown. Shard 1 of N writes the header, the others only rows, so `cat` of the shards in order
/// is the unsharded table. Then out_dir/shard.yaml records the study and the slice (`mvdc merge`
/// checks them). When cancelled,
/// the finished runs go to out_dir/summary.partial.csv instead, and only they are returned.
std::vector<SweepRun> run_sweep(const std::string& scenario, const SweepOptions& options);

/// The sweep as a study kind (`mvdc merge`): summary.csv, one numbered row per run; with a
/// --criterion pass_rate.csv reduced from the merged table and printed.
const StudyKind& sweep_study_kind();

/// summary.csv text for runs (with the header when `header`): run, case, each param, then with
/// Monte Carlo `sample` and each dist's path, then the metrics, then `fault_steps` and `rejected_inputs` when some
/// run has one (not 0), then with a criterion `pass`.
std::string sweep_summary_csv(const std::vector<SweepParam>& params, const std::vector<SweepRun>& runs, bool header,
                              const std::vector<Distribution>& dists = {}, bool criterion = false);

}  // namespace mvdc::sim
