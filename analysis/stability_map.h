// `mvdc stability-map`: (parameter value, dead time) -> predicted stable / unstable and margin;
// optionally every cell simulated and judged by the envelope-growth criterion (oscillation_verdict.h).
// Writes DIR/stability_map.csv and DIR/stability_map.png (docs/analysis.md).
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "analysis/analysis_point.h"
#include "analysis/oscillation_verdict.h"
#include "scenario/scenario.h"
#include "studies/sweep.h"

namespace mvdc::analysis {

/// Runs the case through its closed loop (no files) and judges it (oscillation_verdict.h); the
/// scheduled events bound the judged window. A cancelled run cannot be judged.
SimulatedVerdict simulate_and_judge(const sim::ScenarioCase& scenario, const OscillationCriterion& criterion = {},
                                    const std::atomic<bool>* cancel = nullptr);

/// Parses FROM:TO:STEP (s) into the list of dead times. Throws ConfigError.
std::vector<double> parse_delay_range(const std::string& argument);

struct StabilityMapOptions {
  sim::SweepParam param;          ///< PATH=v1,v2,... (PATH "case": the values name the scenario's cases)
  std::vector<double> delays;     ///< s
  std::string delay_argument;     ///< the --delay argument as given, for messages
  sim::ScenarioOptions scenario;  ///< --set and --case (one case)
  AnalysisPoint at;               ///< --at: where a moving source is held
  bool simulate = false;
  int jobs = 1;
  std::string out_dir;
  OscillationCriterion criterion;
  int shard = 1, shards = 1;  ///< --shard K/N: only the K-th of N contiguous slices of the cells
  bool progress = true;
  const std::atomic<bool>* cancel = nullptr;
};

struct MapCell {
  std::string value;       ///< the parameter's value text
  double dead_time = 0.0;  ///< s
  double margin = 0.0;     ///< s, predicted (sampled loop); inf when delay-independent
  double continuous_margin = 0.0;
  bool predicted_stable = false;
  bool simulated = false;
  SimulatedVerdict verdict;
};

/// Computes the grid (cells value-major: cell i * delays + j), writes the CSV and the PNG (the PNG
/// only when gnuplot is there; `plot_note` says why not) and DIR/shard.yaml. With --shard K/N only
/// that slice of the cells is computed and returned, its CSV rows written (the header in shard 1
/// only, so the shards concatenate into the whole map) and no PNG drawn: `mvdc merge` draws it.
/// Throws ConfigError for bad input.
std::vector<MapCell> stability_map(const std::string& scenario, const StabilityMapOptions& options,
                                   std::string& plot_note);

std::string stability_map_csv(const std::string& param_path, const std::vector<MapCell>& cells, bool header = true);
/// The cells of a stability_map.csv text (with its header), as the PNG is drawn from them.
std::vector<MapCell> parse_stability_map_csv(const std::string& csv);

/// Draws the map PNG from whole-map cells; false (and `note` says why) without gnuplot or on failure.
bool draw_stability_map(const std::string& param_path, const std::vector<std::string>& values,
                        const std::vector<double>& delays, const std::vector<MapCell>& cells, bool simulated,
                        const std::string& png, std::string& note);

/// The stability map as a study kind (`mvdc merge`): stability_map.csv, one row per cell; the
/// study's axes (param.values x delays) must make its cells, and the PNG is drawn from the merged
/// cells.
const sim::StudyKind& stability_map_study_kind();

}  // namespace mvdc::analysis
