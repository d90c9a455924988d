#include "sim/runner/metrics.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>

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
  const std::size_t n = s.t.size();
  // the scheduled loss, or the one found after metrics.loss_after: the rest treats both alike
  MetricsInput in = input;
  in.loss_time = judged_loss_time(s, input);
  const double fd = in.desired_force;
  const double sign = fd < 0.0 ? -1.0 : 1.0;
  const double band = in.settle_band * std::abs(fd);
  auto index_at = [&](double time) {
    return static_cast<std::size_t>(std::lower_bound(s.t.begin(), s.t.end(), time - 1e-12) - s.t.begin());
  };
  // f along the pressing direction
  auto f = [&](std::size_t i) { return sign * s.force[i]; };
  // the judged window ends at the first contact loss, or at the end of the run; a loss found in
  // the force (not a scheduled removal) ends a fall (a tool wiping over an edge): then the window
  // ends where the fall leaves the settle band, so that it judges the pressing phase only
  const std::size_t loss = in.loss_time >= 0.0 ? index_at(in.loss_time) : n;
  const bool found = input.loss_time < 0.0 && loss < n && fd != 0.0;
  const std::size_t end = found ? pressing_end(s, sign, std::abs(fd) - band, loss) : loss;

  double peak = 0.0;
  std::size_t first_contact = n, reach = n, on = n;
  bool finite = true;
  for (std::size_t i = 0; i < end; ++i) {
    if (!std::isfinite(s.force[i]) || !std::isfinite(s.position[i])) finite = false;
    peak = std::max(peak, f(i));
    if (first_contact == n && f(i) > 0.0) first_contact = i;
    if (reach == n && fd != 0.0 && f(i) >= std::abs(fd)) reach = i;
    if (on == n && !s.active.empty() && s.active[i] != 0.0) on = i;
  }
  double impact = kNaN;
  if (first_contact < n) {
    impact = 0.0;
    const std::size_t stop = std::min(end, index_at(s.t[first_contact] + 0.1));
    for (std::size_t i = first_contact; i < stop; ++i) impact = std::max(impact, f(i));
  }
  // overshoot and ripple from the first time f reaches F_d; a force that converges from below
  // never reaches it: then from the first time it enters the settle band (overshoot 0)
  std::size_t ripple_from = reach;
  if (reach == n && fd != 0.0) {
    for (std::size_t i = 0; i < end && ripple_from == n; ++i)
      if (std::abs(s.force[i] - fd) <= band) ripple_from = i;
  }
  double overshoot = kNaN, ripple = kNaN;
  if (ripple_from < end) {
    double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
    for (std::size_t i = ripple_from; i < end; ++i) {
      hi = std::max(hi, f(i));
      lo = std::min(lo, f(i));
    }
    overshoot = 100.0 * std::max(0.0, hi - std::abs(fd)) / std::abs(fd);
    ripple = hi - lo;
  }
  double settling = kNaN;
  if (on < end && fd != 0.0) {
    std::size_t last_out = n;
    for (std::size_t i = on; i < end; ++i)
      if (std::abs(s.force[i] - fd) > band) last_out = i;
    if (last_out == n) settling = 0.0;
    else if (last_out + 1 < end) settling = s.t[last_out + 1] - s.t[on];
  }
  double steady = kNaN, late_ripple = kNaN;
  if (end > 0) {
    const double t_end = s.t[end - 1];
    const std::size_t from = index_at(t_end - 0.3 + 1e-9);
    double sum = 0.0;
    for (std::size_t i = from; i < end; ++i) sum += s.force[i] - fd;
    steady = sum / static_cast<double>(end - from);
    const std::size_t late = index_at(t_end - 0.5 + 1e-9);
    double hi = -std::numeric_limits<double>::infinity(), lo = std::numeric_limits<double>::infinity();
    for (std::size_t i = late; i < end; ++i) {
      hi = std::max(hi, s.force[i]);
      lo = std::min(lo, s.force[i]);
    }
    late_ripple = hi - lo;
  }
  // after contact loss: motion along the pressing direction, + = away from the environment
  double toward = kNaN, away = kNaN, moved_50ms = kNaN;
  if (in.loss_time >= 0.0 && loss < n) {
    const double z0 = s.position[loss];
    const std::size_t stop = std::min(n, index_at(in.loss_time + 0.5 + 1e-9));
    toward = 0.0;
    away = 0.0;
    for (std::size_t i = loss; i < stop; ++i) {
      const double d = sign * (s.position[i] - z0);
      away = std::max(away, d);
      toward = std::max(toward, -d);
    }
    const std::size_t i50 = std::min(n - 1, index_at(in.loss_time + 0.05));
    moved_50ms = sign * (s.position[i50] - z0);
  }
  // contact lost: the true force along the pressing direction falls from > 0 to 0, anywhere in
  // the run (a bounce at impact and a scheduled removal count alike)
  double losses = 0.0;
  for (std::size_t i = 1; i < n; ++i)
    if (f(i - 1) > 0.0 && !(f(i) > 0.0)) losses += 1.0;
  // how far the tool is from the reference the graph starts from, over the whole run
  double tracking_max = kNaN, tracking_rms = kNaN;
  if (!s.tracking_error.empty()) {
    double sum2 = 0.0;
    tracking_max = 0.0;
    for (double e : s.tracking_error) {
      tracking_max = std::max(tracking_max, e);
      sum2 += e * e;
    }
    tracking_rms = std::sqrt(sum2 / static_cast<double>(s.tracking_error.size()));
  }
  // while the reference moves (and the tool is in contact): force error, tangential path error, friction
  double motion_rms = kNaN, motion_max = kNaN, path_rms = kNaN, friction_mean = kNaN;
  if (s.reference_speed.size() == n) {
    double force_sum2 = 0.0, force_max = 0.0, path_sum2 = 0.0, friction_sum = 0.0;
    std::size_t moving = 0, pressing = 0;
    for (std::size_t i = 0; i < n; ++i) {
      if (!(s.reference_speed[i] > kMovingSpeed)) continue;
      ++moving;
      if (s.path_error.size() == n) path_sum2 += s.path_error[i] * s.path_error[i];
      if (!(f(i) > 0.0)) continue;
      ++pressing;
      // against the force commanded at that step, when the graph says it (a profile, a ramp)
      const double e = std::abs(s.force[i] - (s.desired_force.size() == n ? s.desired_force[i] : fd));
      force_sum2 += e * e;
      force_max = std::max(force_max, e);
      if (s.friction_force.size() == n) friction_sum += s.friction_force[i];
    }
    if (moving > 0 && s.path_error.size() == n) path_rms = std::sqrt(path_sum2 / static_cast<double>(moving));
    if (pressing > 0) {
      motion_rms = std::sqrt(force_sum2 / static_cast<double>(pressing));
      motion_max = force_max;
      if (s.friction_force.size() == n) friction_mean = friction_sum / static_cast<double>(pressing);
    }
  }
  return {
      {"desired_force", fd},
      {"peak_force", peak},
      {"overshoot_percent", overshoot},
      {"settling_time", settling},
      {"steady_state_error", steady},
      {"ripple", ripple},
      {"late_ripple", late_ripple},
      {"peak_impact_force", impact},
      {"contact_time", first_contact < n ? s.t[first_contact] : kNaN},
      {"integral_on_time", on < n ? s.t[on] : kNaN},
      {"loss_excursion_toward", toward},
      {"loss_excursion_away", away},
      {"loss_displacement_50ms", moved_50ms},
      {"finite", finite ? 1.0 : 0.0},
      {"contact_losses", losses},
      {"tracking_error_max", tracking_max},
      {"tracking_error_rms", tracking_rms},
      {"force_rms_error_motion", motion_rms},
      {"force_max_error_motion", motion_max},
      {"path_error_rms", path_rms},
      {"friction_force_mean", friction_mean},
  };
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
