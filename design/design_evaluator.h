// One design's evaluations (docs/design.md): a grid point through its stages (screen, nominal,
// certify) and one Monte Carlo sample of a point, each on a case loaded with the point's values
// and the conditions through ScenarioOptions.params, judged by the code `mvdc test` uses.
#pragma once

#include <atomic>
#include <cstdint>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "design/design_grid.h"
#include "design/design_spec.h"
#include "design/design_study.h"
#include "expect/case_check.h"
#include "scenario/scenario.h"

namespace mvdc::design {

/// What every evaluation of one design shares (read-only while the workers run).
struct StudyPlan {
  const DesignSpec* spec = nullptr;
  std::uint64_t seed = 1;
  DesignGrid grid;
  std::vector<bool> screened;       ///< per requirement: judged at the screen (reads no metric, no window)
  bool sample_analysis = false;     ///< a sample runs the analysis (a requirement reads an analysis value)
  bool objective_analysis = false;  ///< the objective reads an analysis value
  bool keep_trace = false;          ///< runs keep their trace (a requirement or the objective has a window)
};

StudyPlan make_plan(const DesignSpec& spec, std::uint64_t seed);

/// Parsed scenarios for the workers: each takes one (parsing the file when none is free) and gives it back.
class SourcePool {
 public:
  explicit SourcePool(std::string path) : path_(std::move(path)) {}
  sim::ScenarioSource take();
  void give_back(sim::ScenarioSource source);

 private:
  std::string path_;
  std::mutex mutex_;
  std::vector<sim::ScenarioSource> free_;
};

/// A source taken from a pool for a scope, given back however the scope ends.
class PooledSource {
 public:
  explicit PooledSource(SourcePool& pool) : pool_(pool), source_(pool.take()) {}
  ~PooledSource() { pool_.give_back(std::move(source_)); }
  PooledSource(const PooledSource&) = delete;
  PooledSource& operator=(const PooledSource&) = delete;
  sim::ScenarioSource& get() { return source_; }

 private:
  SourcePool& pool_;
  sim::ScenarioSource source_;
};

/// Simulations and analyses made, for the progress line.
struct StudyCounters {
  std::atomic<long> runs{0}, analyses{0};
};

/// The conditions' nominal values, in condition order (YAML texts).
std::vector<std::string> nominal_conditions(const DesignSpec& spec);
/// The conditions of Monte Carlo sample `sample`: condition i is sim::draw(dist_i, seed, sample, i).
std::vector<std::string> sample_conditions(const DesignSpec& spec, std::uint64_t seed, long sample);

/// The designed case with `values` (one per parameter) and `conditions` (one per condition)
/// applied after the spec's `set:` (`label`, e.g. "nominal" or "sample 7", names the conditions
/// in messages). Throws ConfigError when the scenario refuses them.
sim::ScenarioCase load_point(sim::ScenarioSource& source, const DesignSpec& spec,
                             const std::vector<std::string>& values, const std::vector<std::string>& conditions,
                             const std::string& label);

/// The value an expression reads for a parameter or condition's YAML text: the number (true 1,
/// false 0), NaN when it is none.
double named_value(const std::string& text);

/// Loads the case with `values` at the nominal conditions and at those of samples 0..samples-1,
/// and throws one ConfigError with every distinct error: the bad input a design can meet before
/// anything runs (a draw the scenario cannot take, e.g. a dead time off the control period's grid).
void check_loads(const StudyPlan& plan, SourcePool& pool, const std::vector<std::string>& values, long samples);

/// Stages 1 and 2 of point `point` with `values` (one per parameter): the screen and the nominal
/// run. `to_certify` is set when the point passed both (its stage is then kUndecided, with no
/// sample yet: certification decides). Throws ConfigError when the case cannot be loaded with
/// these values. False when cancelled.
bool evaluate_nominal(const StudyPlan& plan, SourcePool& pool, long point, const std::vector<std::string>& values,
                      const std::atomic<bool>* cancel, StudyCounters& counters, Candidate& out, bool& to_certify);

/// One Monte Carlo sample of a point: every requirement's verdict and the objective (NaN: none).
struct SampleOutcome {
  std::vector<bool> pass;
  double objective = 0.0;
};

/// Evaluates sample `sample` of the point with `values`. Throws ConfigError as evaluate_nominal.
/// nullopt when cancelled.
std::optional<SampleOutcome> evaluate_sample(const StudyPlan& plan, sim::ScenarioSource& source,
                                             const std::vector<std::string>& values, long sample, bool objective,
                                             const std::atomic<bool>* cancel, StudyCounters& counters);

/// The number of samples of a point's next batch: `batch`, fewer when max_samples comes first.
long next_batch(const DesignSpec& spec, const Candidate& candidate);

/// Adds a batch (one outcome per sample, in sample order) to the point's pass counts and decides
/// it: certified when every requirement's Wilson 95 % lower bound reaches its probability,
/// rejected when some upper bound is below it (failed_requirement: the first), undecided at
/// max_samples. False while undecided before max_samples (another batch is due).
bool add_batch(const DesignSpec& spec, const std::vector<SampleOutcome>& batch, Candidate& candidate);

}  // namespace mvdc::design
