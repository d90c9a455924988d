// The envelope's decay per second of a simulated run below its delay margin against the one the
// sampled model predicts: where the loop is linear, the two agree.
#pragma once

#include <cmath>

#include "analysis/analyze.h"
#include "analysis/stability_map.h"

namespace mvdc::analysis {

struct DecayRates {
  double simulated = 0.0;  ///< the envelope's factor per second, middle to last third of the window
  double predicted = 0.0;  ///< the sampled loop's spectral radius at the dead time, per second
};

/// Simulates `c` (which must not be unstable: check `verdict`) and analyses it.
inline DecayRates decay_rates(const sim::ScenarioCase& c, SimulatedVerdict& verdict) {
  const AnalysisReport r = analyze_case(c);
  verdict = simulate_and_judge(c);
  const double third = (verdict.window_to - verdict.window_from) / 3.0;  // s
  return {std::pow(verdict.late_envelope / verdict.earlier_envelope, 1.0 / third),
          std::pow(r.configured_spectral_radius, 1.0 / c.control_period)};
}

}  // namespace mvdc::analysis
