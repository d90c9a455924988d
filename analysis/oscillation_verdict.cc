#include "analysis/oscillation_verdict.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

namespace mvdc::analysis {

namespace {

// sensed-force variance over samples with from <= t < to (finite samples only), and their count
struct Spread {
  double variance = 0.0;
  std::size_t count = 0;
};

Spread spread(const sim::MetricSeries& s, double from, double to) {
  double sum = 0.0, sum2 = 0.0;
  std::size_t n = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    if (s.t[i] < from - 1e-12 || s.t[i] >= to - 1e-12 || !std::isfinite(s.sensed_force[i])) continue;
    sum += s.sensed_force[i];
    sum2 += s.sensed_force[i] * s.sensed_force[i];
    ++n;
  }
  if (n < 2) return {0.0, n};
  const double mean = sum / static_cast<double>(n);
  return {std::max(0.0, sum2 / static_cast<double>(n) - mean * mean), n};
}

}  // namespace

const char* verdict_name(SimulatedVerdict::Kind kind) {
  switch (kind) {
    case SimulatedVerdict::Kind::kStable: return "stable";
    case SimulatedVerdict::Kind::kUnstable: return "unstable";
    case SimulatedVerdict::Kind::kCannotJudge: break;
  }
  return "cannot_judge";
}

SimulatedVerdict judge_oscillation(const JudgedRun& run, const OscillationCriterion& k) {
  const sim::MetricSeries& s = *run.series;
  SimulatedVerdict v;
  const std::size_t n = s.t.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(s.force[i])) {
      v.kind = SimulatedVerdict::Kind::kUnstable;
      v.reason = fmt::format("the contact force is non-finite at t = {:.3f} s", s.t[i]);
      v.late_envelope = v.earlier_envelope = std::numeric_limits<double>::infinity();
      return v;
    }
  }
  if (n < 2) {
    v.reason = "the run has no steps";
    return v;
  }
  const double period = s.t[1] - s.t[0];
  const double end = s.t.back() + period;
  const double sign = run.desired_force < 0.0 ? -1.0 : 1.0;
  // the window: from the first contact (and after any event still disturbing it) to the next event
  std::size_t contact = n;
  for (std::size_t i = 0; i < n && contact == n; ++i)
    if (sign * s.force[i] > 0.0) contact = i;
  if (contact == n) {
    v.reason = "no contact in the run";
    return v;
  }
  double from = s.t[contact];
  for (const EventInterval& e : run.events)
    if (e.from <= from && e.to >= from) from = e.to + period;
  double to = end;
  for (const EventInterval& e : run.events)
    if (e.from > from) to = std::min(to, e.from);
  v.window_from = from;
  v.window_to = to;
  if (to - from < k.min_window) {
    v.reason = fmt::format("the window in contact without events, {:.3f}..{:.3f} s, is shorter than {:g} s", from, to,
                           k.min_window);
    return v;
  }
  // the noise floor: free motion before the contact, after the sensor's dead time, before any event
  double noise_to = s.t[contact];
  for (const EventInterval& e : run.events) noise_to = std::min(noise_to, e.from);
  const double noise_from = run.dead_time + period;
  if (noise_to - noise_from < k.min_noise_window) {
    v.reason =
        fmt::format("{:.3f} s of free motion before contact: at least {:g} s are needed to measure the noise floor",
                    std::max(0.0, noise_to - noise_from), k.min_noise_window);
    return v;
  }
  const double noise = spread(s, noise_from, noise_to).variance;
  v.noise_floor = std::sqrt(noise);
  // the last third: in contact at all (else the tool left for good), and does the contact open there
  const double third = (to - from) / 3.0;
  bool touches_late = false;
  int openings_late = 0;
  for (std::size_t i = 1; i < n; ++i) {
    if (s.t[i] < to - third - 1e-12 || s.t[i] >= to - 1e-12) continue;
    touches_late = touches_late || sign * s.force[i] > 0.0;
    if (sign * s.force[i - 1] > 0.0 && !(sign * s.force[i] > 0.0)) ++openings_late;
  }
  if (!touches_late) {
    v.reason =
        fmt::format("the tool is out of contact over the last third of the window ({:.3f}..{:.3f} s)", to - third, to);
    return v;
  }
  auto envelope = [&](double a, double b) { return std::sqrt(std::max(0.0, spread(s, a, b).variance - noise)); };
  v.earlier_envelope = envelope(from + third, to - third);
  v.late_envelope = envelope(to - third, to);
  const double floor = std::max({k.noise_factor * v.noise_floor, k.resolution * std::abs(run.desired_force), 1e-9});
  const bool above_floor = v.late_envelope > floor;
  const bool not_decaying = v.late_envelope >= k.growth_ratio * v.earlier_envelope;
  // a limit cycle: the oscillation grew until the (unilateral) contact opens; its amplitude wanders
  const bool bouncing = openings_late > 0;
  v.kind =
      above_floor && (not_decaying || bouncing) ? SimulatedVerdict::Kind::kUnstable : SimulatedVerdict::Kind::kStable;
  if (v.unstable()) {
    v.reason = fmt::format("envelope {:.4g} N in the last third, {:.4g} N before (floor {:.4g} N){}", v.late_envelope,
                           v.earlier_envelope, floor,
                           bouncing ? fmt::format("; the contact opens {} times there", openings_late) : std::string());
  }
  return v;
}

}  // namespace mvdc::analysis
