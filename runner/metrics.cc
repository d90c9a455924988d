#include "runner/metrics.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <fmt/format.h>

#include "runner/metric_schema.h"

namespace mvdc::sim {

namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// s: a force falls over an edge within a few control periods (5 ms in graphs/tasks/step_down.yaml);
// one below the settle band for longer before the loss was not pressing at F_d there
constexpr double kMaxFallTime = 0.05;

// The end (exclusive) of the pressing phase before the loss at step `loss`: the fall of f (along
// the pressing direction `sign`) is walked back over the steps below `floor` (N) to the last step
// at or above it; `loss` itself when there is none within kMaxFallTime before the loss.
std::size_t pressing_end(const MetricSeries& s, double sign, double floor, std::size_t loss) {
  std::size_t end = loss;
  while (end > 0 && !(sign * s.force[end - 1] >= floor)) {
    if (s.t[loss] - s.t[end - 1] > kMaxFallTime + 1e-12) return loss;
    --end;
  }
  return end > 0 ? end : loss;
}

// The run as the metrics see it: the force along the pressing direction, the judged window.
struct Judged {
  const MetricSeries& s;
  std::size_t n;     // steps in the run
  double fd;         // N, the desired force
  double sign;       // the pressing direction
  double band;       // N, the settle band
  double loss_time;  // s, the first contact loss (-1: none)
  std::size_t loss;  // its step, n without one
  std::size_t end;   // the judged window's end (exclusive)
  std::size_t index_at(double time) const {
    return static_cast<std::size_t>(std::lower_bound(s.t.begin(), s.t.end(), time - 1e-12) - s.t.begin());
  }
  double f(std::size_t i) const { return sign * s.force[i]; }  // f along the pressing direction
};

// The judged window ends at the first contact loss, or at the end of the run; a loss found in the
// force (not a scheduled removal) ends a fall (a tool wiping over an edge): then the window ends
// where the fall leaves the settle band, so that it judges the pressing phase only.
Judged judged_window(const MetricSeries& s, const MetricsInput& input, double loss_time) {
  const std::size_t n = s.t.size();
  const double fd = input.desired_force;
  const double sign = fd < 0.0 ? -1.0 : 1.0;
  Judged j{s, n, fd, sign, input.settle_band * std::abs(fd), loss_time, n, n};
  j.loss = loss_time >= 0.0 ? j.index_at(loss_time) : n;
  const bool found = input.loss_time < 0.0 && j.loss < n && fd != 0.0;
  j.end = found ? pressing_end(s, sign, std::abs(fd) - j.band, j.loss) : j.loss;
  return j;
}

// The first steps of contact, of reaching F_d and of the integral switched on (n: none), the peak
// force and whether the window is finite.
struct FirstSteps {
  double peak = 0.0;
  std::size_t first_contact, reach, on;
  bool finite = true;
};
FirstSteps first_steps(const Judged& j) {
  const MetricSeries& s = j.s;
  const std::size_t n = j.n;
  FirstSteps r{0.0, n, n, n, true};
  for (std::size_t i = 0; i < j.end; ++i) {
    if (!std::isfinite(s.force[i]) || !std::isfinite(s.position[i])) r.finite = false;
    r.peak = std::max(r.peak, j.f(i));
    if (r.first_contact == n && j.f(i) > 0.0) r.first_contact = i;
    if (r.reach == n && j.fd != 0.0 && j.f(i) >= std::abs(j.fd)) r.reach = i;
    if (r.on == n && !s.active.empty() && s.active[i] != 0.0) r.on = i;
  }
  return r;
}

// The peak force over the first 0.1 s of contact (NaN without contact), N.
double impact_force(const Judged& j, std::size_t first_contact) {
  if (first_contact >= j.n) return kNaN;
  double impact = 0.0;
  const std::size_t stop = std::min(j.end, j.index_at(j.s.t[first_contact] + 0.1));
  for (std::size_t i = first_contact; i < stop; ++i) impact = std::max(impact, j.f(i));
  return impact;
}

// Overshoot (%) and ripple (N) from the first time f reaches F_d; a force that converges from
// below never reaches it: then from the first time it enters the settle band (overshoot 0).
std::pair<double, double> overshoot_and_ripple(const Judged& j, std::size_t reach) {
  const MetricSeries& s = j.s;
  std::size_t ripple_from = reach;
  if (reach == j.n && j.fd != 0.0) {
    for (std::size_t i = 0; i < j.end && ripple_from == j.n; ++i)
      if (std::abs(s.force[i] - j.fd) <= j.band) ripple_from = i;
  }
  if (ripple_from >= j.end) return {kNaN, kNaN};
  double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
  for (std::size_t i = ripple_from; i < j.end; ++i) {
    hi = std::max(hi, j.f(i));
    lo = std::min(lo, j.f(i));
  }
  return {100.0 * std::max(0.0, hi - std::abs(j.fd)) / std::abs(j.fd), hi - lo};
}

// The time from the integral's switch-on to the last exit from the settle band, s (NaN: never settles).
double settling_time(const Judged& j, std::size_t on) {
  const MetricSeries& s = j.s;
  if (!(on < j.end && j.fd != 0.0)) return kNaN;
  std::size_t last_out = j.n;
  for (std::size_t i = on; i < j.end; ++i)
    if (std::abs(s.force[i] - j.fd) > j.band) last_out = i;
  if (last_out == j.n) return 0.0;
  if (last_out + 1 < j.end) return s.t[last_out + 1] - s.t[on];
  return kNaN;
}

// The mean force error over the window's last 0.3 s and the force's range over its last 0.5 s, N.
std::pair<double, double> steady_state(const Judged& j) {
  const MetricSeries& s = j.s;
  const std::size_t end = j.end;
  if (end == 0) return {kNaN, kNaN};
  const double t_end = s.t[end - 1];
  const std::size_t from = j.index_at(t_end - 0.3 + 1e-9);
  double sum = 0.0;
  for (std::size_t i = from; i < end; ++i) sum += s.force[i] - j.fd;
  const double steady = sum / static_cast<double>(end - from);
  const std::size_t late = j.index_at(t_end - 0.5 + 1e-9);
  double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
  for (std::size_t i = late; i < end; ++i) {
    hi = std::max(hi, s.force[i]);
    lo = std::min(lo, s.force[i]);
  }
  return {steady, hi - lo};
}

// After contact loss: motion along the pressing direction, + = away from the environment, m.
struct LossExcursion {
  double toward = kNaN, away = kNaN, moved_50ms = kNaN;
};
LossExcursion loss_excursion(const Judged& j) {
  const MetricSeries& s = j.s;
  const std::size_t n = j.n;
  LossExcursion r;
  if (!(j.loss_time >= 0.0 && j.loss < n)) return r;
  const double z0 = s.position[j.loss];
  const std::size_t stop = std::min(n, j.index_at(j.loss_time + 0.5 + 1e-9));
  r.toward = 0.0;
  r.away = 0.0;
  for (std::size_t i = j.loss; i < stop; ++i) {
    const double d = j.sign * (s.position[i] - z0);
    r.away = std::max(r.away, d);
    r.toward = std::max(r.toward, -d);
  }
  const std::size_t i50 = std::min(n - 1, j.index_at(j.loss_time + 0.05));
  r.moved_50ms = j.sign * (s.position[i50] - z0);
  return r;
}

// Contact lost: the true force along the pressing direction falls from > 0 to 0, anywhere in the
// run (a bounce at impact and a scheduled removal count alike).
double contact_losses(const Judged& j) {
  double losses = 0.0;
  for (std::size_t i = 1; i < j.n; ++i)
    if (j.f(i - 1) > 0.0 && !(j.f(i) > 0.0)) losses += 1.0;
  return losses;
}

// How far the tool is from the reference the graph starts from, over the whole run: max and rms, m.
std::pair<double, double> tracking_error(const MetricSeries& s) {
  if (s.tracking_error.empty()) return {kNaN, kNaN};
  double sum2 = 0.0, tracking_max = 0.0;
  for (double e : s.tracking_error) {
    tracking_max = std::max(tracking_max, e);
    sum2 += e * e;
  }
  return {tracking_max, std::sqrt(sum2 / static_cast<double>(s.tracking_error.size()))};
}

// While the reference moves (and the tool is in contact): force error, tangential path error, friction.
struct MotionMetrics {
  double force_rms = kNaN, force_max = kNaN, path_rms = kNaN, friction_mean = kNaN;
};
MotionMetrics motion_metrics(const Judged& j) {
  const MetricSeries& s = j.s;
  const std::size_t n = j.n;
  MotionMetrics r;
  if (s.reference_speed.size() != n) return r;
  double force_sum2 = 0.0, force_max = 0.0, path_sum2 = 0.0, friction_sum = 0.0;
  std::size_t moving = 0, pressing = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!(s.reference_speed[i] > kMovingSpeed)) continue;
    ++moving;
    if (s.path_error.size() == n) path_sum2 += s.path_error[i] * s.path_error[i];
    if (!(j.f(i) > 0.0)) continue;
    ++pressing;
    // against the force commanded at that step, when the graph says it (a profile, a ramp)
    const double e = std::abs(s.force[i] - (s.desired_force.size() == n ? s.desired_force[i] : j.fd));
    force_sum2 += e * e;
    force_max = std::max(force_max, e);
    if (s.friction_force.size() == n) friction_sum += s.friction_force[i];
  }
  if (moving > 0 && s.path_error.size() == n) r.path_rms = std::sqrt(path_sum2 / static_cast<double>(moving));
  if (pressing > 0) {
    r.force_rms = std::sqrt(force_sum2 / static_cast<double>(pressing));
    r.force_max = force_max;
    if (s.friction_force.size() == n) r.friction_mean = friction_sum / static_cast<double>(pressing);
  }
  return r;
}

}  // namespace

double judged_loss_time(const MetricSeries& s, const MetricsInput& in) {
  if (in.loss_time >= 0.0) return in.loss_time;
  if (in.loss_after < 0.0) return -1.0;
  const double sign = in.desired_force < 0.0 ? -1.0 : 1.0;
  for (std::size_t i = 1; i < s.t.size(); ++i) {
    if (s.t[i] < in.loss_after - 1e-12) continue;
    if (sign * s.force[i - 1] > 0.0 && !(sign * s.force[i] > 0.0)) return s.t[i];
  }
  return -1.0;
}

Metrics compute_metrics(const MetricSeries& s, const MetricsInput& input) {
  // the scheduled loss, or the one found after metrics.loss_after: the rest treats both alike
  const Judged j = judged_window(s, input, judged_loss_time(s, input));
  const std::size_t n = j.n;
  const FirstSteps first = first_steps(j);
  const auto [overshoot, ripple] = overshoot_and_ripple(j, first.reach);
  const auto [steady, late_ripple] = steady_state(j);
  const LossExcursion loss = loss_excursion(j);
  const auto [tracking_max, tracking_rms] = tracking_error(s);
  const MotionMetrics motion = motion_metrics(j);
  namespace ms = metric_schema;
  std::array<double, ms::kSummaryCount> v;
  v.fill(kNaN);
  v[ms::kDesiredForce] = j.fd;
  v[ms::kPeakForce] = first.peak;
  v[ms::kOvershootPercent] = overshoot;
  v[ms::kSettlingTime] = settling_time(j, first.on);
  v[ms::kSteadyStateError] = steady;
  v[ms::kRipple] = ripple;
  v[ms::kLateRipple] = late_ripple;
  v[ms::kPeakImpactForce] = impact_force(j, first.first_contact);
  v[ms::kContactTime] = first.first_contact < n ? s.t[first.first_contact] : kNaN;
  v[ms::kIntegralOnTime] = first.on < n ? s.t[first.on] : kNaN;
  v[ms::kLossExcursionToward] = loss.toward;
  v[ms::kLossExcursionAway] = loss.away;
  v[ms::kLossDisplacement50ms] = loss.moved_50ms;
  v[ms::kFinite] = first.finite ? 1.0 : 0.0;
  v[ms::kContactLosses] = contact_losses(j);
  v[ms::kTrackingErrorMax] = tracking_max;
  v[ms::kTrackingErrorRms] = tracking_rms;
  v[ms::kForceRmsErrorMotion] = motion.force_rms;
  v[ms::kForceMaxErrorMotion] = motion.force_max;
  v[ms::kPathErrorRms] = motion.path_rms;
  v[ms::kFrictionForceMean] = motion.friction_mean;
  if (!s.orientation_error.empty())
    v[ms::kOrientationTrackingErrorMax] = *std::max_element(s.orientation_error.begin(), s.orientation_error.end());
  Metrics out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) out.emplace_back(std::string(ms::summary_metrics()[i].name), v[i]);
  return out;
}

std::string metrics_to_json(const Metrics& metrics, const std::string& case_name) {
  std::string out = fmt::format("{{\n  \"case\": \"{}\"", case_name);
  for (const auto& [name, value] : metrics) {
    if (std::isfinite(value)) out += fmt::format(",\n  \"{}\": {:.9g}", name, value);
    else out += fmt::format(",\n  \"{}\": null", name);
  }
  return out + "\n}\n";
}

}  // namespace mvdc::sim
