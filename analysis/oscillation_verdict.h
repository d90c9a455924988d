// The simulated stability verdict of one run (`stability-map --simulate`, docs/analysis.md): does
// the oscillation of the force error grow or persist above the noise floor of the same run, judged
// in a window in contact without scheduled events?
#pragma once

#include <string>
#include <vector>

#include "runner/metrics.h"

namespace mvdc::analysis {

/// The envelope-growth criterion. The judged window starts when the contact is first made and
/// ends at the next scheduled event (a removal, an insertion, the start of a sensor fault) or at
/// the end of the run. The envelope of a stretch is the standard deviation of the sensed force
/// about its mean there, less the noise floor (in quadrature). The noise floor is the standard
/// deviation of the sensed force in free motion before the contact (the true force is 0 there:
/// what the sensor reads is its noise). Unstable: the true force is non-finite anywhere, or the
/// envelope of the last third of the window exceeds `noise_factor` x the noise floor (and
/// `resolution` x |F_d|) and either is at least `growth_ratio` x the envelope of the middle third
/// (the oscillation does not decay) or the contact opens in that third (a bouncing limit cycle,
/// whose amplitude wanders). Cannot judge: no contact, a window shorter than `min_window`, too
/// little free motion to measure the noise floor, or no contact at all over the last third.
struct OscillationCriterion {
  double min_window = 0.75;        ///< s, a shorter judged window cannot be judged
  double min_noise_window = 0.05;  ///< s of free motion before contact (after the dead time) to measure the noise floor
  double noise_factor = 5.0;       ///< the envelope must exceed this many noise-floor standard deviations
  double resolution = 1e-3;        ///< and this fraction of |F_d| (the floor of a noiseless run), N/N
  double growth_ratio = 0.8;       ///< late envelope / middle envelope at or above this: not decaying
};

/// The name the outputs give the criterion (CSV column `criterion`, the printed map, the legend).
inline constexpr const char* kOscillationCriterionName = "envelope_growth";

struct SimulatedVerdict {
  enum class Kind { kStable, kUnstable, kCannotJudge } kind = Kind::kCannotJudge;
  std::string reason;             ///< why it cannot be judged, or what made it unstable
  double window_from = 0.0;       ///< s, the judged window
  double window_to = 0.0;         ///< s
  double noise_floor = 0.0;       ///< N, sensed-force standard deviation in free motion
  double earlier_envelope = 0.0;  ///< N, the middle third of the window
  double late_envelope = 0.0;     ///< N, the last third
  bool unstable() const { return kind == Kind::kUnstable; }
};

/// "stable", "unstable" or "cannot_judge" (the CSV's simulated_verdict).
const char* verdict_name(SimulatedVerdict::Kind kind);

/// A scheduled event as the interval it disturbs the run, s (an object event: from == to).
struct EventInterval {
  double from = 0.0, to = 0.0;
};

struct JudgedRun {
  const sim::MetricSeries* series = nullptr;  ///< t, force (true) and sensed_force on the metrics axis
  double desired_force = 0.0;                 ///< N (its sign: the pressing direction)
  double dead_time = 0.0;                     ///< s, the force sensor's (it reads nothing new before)
  std::vector<EventInterval> events;
};

SimulatedVerdict judge_oscillation(const JudgedRun& run, const OscillationCriterion& criterion = {});

}  // namespace mvdc::analysis
