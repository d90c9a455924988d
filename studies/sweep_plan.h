// A sweep's plan: its flags checked together, the grid of its runs (cases x each --param's values x
// samples) and this shard's slice of it, and each run's scenario options with the study's values
// as parsed overrides. Internal to the sweep (sweep.cc); cheap and serial, before anything is loaded.
#pragma once

#include <string>
#include <vector>

#include "scenario/scenario.h"
#include "studies/grid.h"
#include "studies/shard_file.h"
#include "studies/sweep.h"

namespace mvdc::sim {

/// The flags that must go together, and the criterion's names; throws ConfigError.
void check_sweep_options(const SweepOptions& o);

struct SweepGrid {
  studies::Grid points;  ///< cases x every param's values x samples (1 without Monte Carlo), in run order
  ShardSlice slice;      ///< this shard's runs of the whole study
};

/// The grid, refused before anything is loaded when this shard would hold too many runs.
SweepGrid sweep_grid(const SweepOptions& o, std::size_t case_count);

/// The runs of this shard and their scenario options.
struct SweepPlan {
  std::vector<SweepRun> runs;
  std::vector<ScenarioOptions> options;  ///< one per run: --set, its case, its draws and values
};

SweepPlan plan_runs(const SweepOptions& o, const std::vector<std::string>& cases, const SweepGrid& g);

}  // namespace mvdc::sim
