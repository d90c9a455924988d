#include "virtual_forces/force_error_integral.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

namespace mvdc {

namespace {

// State layout, n axes: nine blocks of n, then the override flag and the periods since reset.
enum Block : std::size_t {
  kIntegral,
  kActive,
  kDesired,
  kGain,
  kOverride,
  kRampStart,
  kRampElapsed,
  kLost,   // 1 after the axis's first contact loss (its switch-on is debounced from then on)
  kAbove,  // consecutive periods above enable_above while off
  kBlocks
};

enum Input : int { kInputDesiredForce, kInputGain };

}  // namespace

ForceErrorIntegral::ForceErrorIntegral(Params params, std::vector<std::string> axis_names)
    : p_(std::move(params)), axis_names_(std::move(axis_names)) {
  if (p_.ramp_time > 0.0) ramp_periods_ = std::max(1L, std::lround(p_.ramp_time / p_.period));
  reenable_periods_ = std::round(p_.reenable_after / p_.period);
}

std::vector<std::string> ForceErrorIntegral::observable_names() const {
  std::vector<std::string> names;
  for (const auto& a : axis_names_) names.push_back("integral." + a);
  for (const auto& a : axis_names_) names.push_back("active." + a);
  for (const auto& a : axis_names_) names.push_back("desired." + a);
  return names;
}

// the observables are the first three blocks of the state
void ForceErrorIntegral::observe(std::span<const double> state, std::span<double> out) const {
  std::copy(state.begin(), state.begin() + static_cast<std::ptrdiff_t>(3 * axis_names_.size()), out.begin());
}

void ForceErrorIntegral::reset(std::span<double> state) const {
  const std::size_t n = axis_names_.size();
  std::fill(state.begin(), state.end(), 0.0);
  for (std::size_t i = 0; i < n; ++i) state[kGain * n + i] = p_.gain[static_cast<Eigen::Index>(i)];
  for (std::size_t i = 0; i < n; ++i) state[kDesired * n + i] = desired_now(i, state);
}

double ForceErrorIntegral::scheduled(int a, double t) const {
  const auto& times = p_.schedule_times;
  const auto next = std::upper_bound(times.begin(), times.end(), t);
  if (next == times.begin()) return p_.schedule_forces.front()[a];
  if (next == times.end()) return p_.schedule_forces.back()[a];
  const auto k = static_cast<std::size_t>(next - times.begin());
  const double t0 = times[k - 1], t1 = times[k];
  const double f0 = p_.schedule_forces[k - 1][a], f1 = p_.schedule_forces[k][a];
  return f0 + (t - t0) / (t1 - t0) * (f1 - f0);
}

double ForceErrorIntegral::desired_now(std::size_t i, std::span<const double> state) const {
  const std::size_t n = axis_names_.size();
  const auto a = static_cast<Eigen::Index>(i);
  if (state[kBlocks * n] != 0.0) return state[kOverride * n + i];
  if (!p_.schedule_times.empty()) {
    return scheduled(static_cast<int>(a), state[kBlocks * n + 1] * p_.period);
  }
  if (ramp_periods_ > 0 && state[kActive * n + i] != 0.0) {
    const double s = std::min(1.0, state[kRampElapsed * n + i] / static_cast<double>(ramp_periods_));
    const double start = state[kRampStart * n + i];
    return start + s * (p_.desired_force[a] - start);
  }
  return p_.desired_force[a];
}

void ForceErrorIntegral::compute_raw(const double* sensed_force, double dt, std::span<double> state,
                                     double* force) const {
  const std::size_t n = axis_names_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = static_cast<Eigen::Index>(i);
    double& integral = state[kIntegral * n + i];
    double& active = state[kActive * n + i];
    const double sensed = sensed_force[a];
    double desired = desired_now(i, state);
    const double sign = desired < 0.0 ? -1.0 : 1.0;
    const double contact = sign * sensed;
    double& above = state[kAbove * n + i];
    above = active == 0.0 && contact > p_.enable_above ? above + 1.0 : 0.0;
    // after a contact loss, the contact must hold for reenable_after first (a debounce)
    const double needed = state[kLost * n + i] != 0.0 ? reenable_periods_ + 1.0 : 1.0;
    if (active == 0.0 && above >= needed) {
      active = 1.0;
      above = 0.0;
      // a ramp starts at the force sensed now, so the force error starts at 0
      state[kRampStart * n + i] = sensed;
      state[kRampElapsed * n + i] = 0.0;
      desired = desired_now(i, state);
    }
    if (active != 0.0 && p_.reset_on_contact_loss && contact < p_.disable_below) {
      active = 0.0;
      integral = 0.0;
      state[kLost * n + i] = 1.0;
    }
    if (active != 0.0) {
      integral += state[kGain * n + i] * (sensed - desired) * dt;
      if (p_.has_clamp) integral = std::clamp(integral, -p_.clamp[a], p_.clamp[a]);
      state[kRampElapsed * n + i] += 1.0;
    }
    state[kDesired * n + i] = desired;
    force[a] = integral;
  }
  state[kBlocks * n + 1] += 1.0;
}

void ForceErrorIntegral::do_compute(const ForceContext& context, std::span<double> state, AxisVector& force) const {
  compute_raw(context.sensed_force.data(), context.dt, state, force.data());
}

void ForceErrorIntegral::kernel(const VirtualForce& force, const ForceKernelArgs& args) {
  const auto& self = static_cast<const ForceErrorIntegral&>(force);
  const std::span<double> state(args.state, self.state_size());
  self.compute_raw(args.sensed_force, args.dt, state, args.force);
  if (args.observables) self.observe(state, std::span<double>(args.observables, 3 * self.axis_names_.size()));
}

ForceKernel ForceErrorIntegral::force_kernel(int) const { return &kernel; }

std::vector<std::pair<std::string, std::string>> ForceErrorIntegral::derived_values() const {
  if (p_.schedule_times.empty()) return {};
  std::string rows;
  for (std::size_t k = 0; k < p_.schedule_times.size(); ++k) {
    std::string row = fmt::format("{:g}", p_.schedule_times[k]);
    for (Eigen::Index a = 0; a < p_.schedule_forces[k].size(); ++a)
      row += fmt::format(", {:g}", p_.schedule_forces[k][a]);
    rows += (k == 0 ? "[" : ", [") + row + "]";
  }
  return {{"desired_force_schedule", "[" + rows + "] s, N"}};
}

std::vector<InputDecl> ForceErrorIntegral::inputs() const {
  const int n = static_cast<int>(axis_names_.size());
  return {
      InputDecl{"desired_force", n, "N", "desired force F_d from now on (replaces the profile)", true},
      InputDecl{"gain", n, "1/s", "integral gain k_i per axis (>= 0)", true, Bound::kNonNegative},
  };
}

void ForceErrorIntegral::read_input(int index, std::span<const double> state, std::span<double> out) const {
  const std::size_t n = axis_names_.size();
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = index == kInputDesiredForce ? desired_now(i, state) : state[kGain * n + i];
  }
}

void ForceErrorIntegral::write_input(int index, std::span<const double> values, std::span<double> state) const {
  const std::size_t n = axis_names_.size();
  if (index == kInputDesiredForce) {
    std::copy(values.begin(), values.end(), state.begin() + static_cast<std::ptrdiff_t>(kOverride * n));
    state[kBlocks * n] = 1.0;
  } else if (index == kInputGain) {
    std::copy(values.begin(), values.end(), state.begin() + static_cast<std::ptrdiff_t>(kGain * n));
  }
}

// One integrator state per axis that is on at the point: I' = k (s - F_d), F = I, with the YAML
// gain and F_d = desired_force (the constant, the ramp's end, the schedule's last row: the force
// the profile settles at). An axis is on when its contact measure exceeds enable_above, or stays
// on (it was on at the previous estimate of the point) while it is at least disable_below. The
// clamp is not modelled.
std::optional<ForceLinearModel> ForceErrorIntegral::linear_model(const ForceOperatingPoint& point) const {
  const int n = static_cast<int>(axis_names_.size());
  auto was_on = [&](int a) {
    if (!point.previous) return false;
    const auto& axes = point.previous->state_axis;
    return std::find(axes.begin(), axes.end(), a) != axes.end();
  };
  std::vector<int> on;
  std::vector<std::string> notes;
  for (int a = 0; a < n; ++a) {
    if (p_.gain[a] == 0.0) continue;
    const double sign = p_.desired_force[a] < 0.0 ? -1.0 : 1.0;
    const double contact = sign * point.sensed_force[a];
    if (contact > p_.enable_above || (was_on(a) && !(p_.reset_on_contact_loss && contact < p_.disable_below))) {
      on.push_back(a);
    } else if (!was_on(a)) {
      notes.push_back("the force integral on " + axis_names_[static_cast<std::size_t>(a)] +
                      " stays off: the contact force without it never exceeds enable_above");
    }
  }
  ForceLinearModel m = ForceLinearModel::with_states(n, static_cast<int>(on.size()));
  m.notes = std::move(notes);
  for (std::size_t i = 0; i < on.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    const int a = on[i];
    m.Bs(r, a) = p_.gain[a];
    m.c[r] = -p_.gain[a] * p_.desired_force[a];
    m.C(a, r) = 1.0;
    m.Ad(r, r) = 1.0;
    m.Bsd(r, a) = p_.gain[a] * point.dt;
    m.cd[r] = -p_.gain[a] * p_.desired_force[a] * point.dt;
    m.state_axis[i] = a;
    m.state_names[i] = "integral";
    if (p_.has_clamp && std::abs(p_.desired_force[a]) > 0.0) {
      m.notes.push_back("the force integral's clamp on " + axis_names_[static_cast<std::size_t>(a)] +
                        " is not modelled (the analysis treats it as unclamped)");
    }
  }
  return m;
}

namespace {

constexpr const char* kScheduleKey = "desired_force_schedule";

// `desired_force_schedule` from the force's mapping into `p`; false after reporting an error.
bool read_schedule(const BuildContext& ctx, const ConfigNode& node, ForceErrorIntegral::Params& p) {
  const int n = ctx.axes();
  std::string row_text = "[t";
  for (const auto& a : ctx.axis_names) row_text += ", F_" + a;
  row_text += "]";
  if (!node.is_sequence() || node.size() == 0) {
    ctx.diagnostics.error(node.mark(), node.path(),
                          fmt::format("expected a non-empty list of rows {} (s, N), found {}", row_text,
                                      node.is_sequence() ? std::string("an empty list") : node.describe()));
    return false;
  }
  bool ok = true;
  for (std::size_t k = 0; k < node.size(); ++k) {
    const ConfigNode row = node.at(k);
    if (!row.is_sequence() || row.size() != static_cast<std::size_t>(n + 1)) {
      ctx.diagnostics.error(row.mark(), row.path(),
                            fmt::format("expected a row of {} numbers {}, found {}", n + 1, row_text,
                                        row.is_sequence() ? fmt::format("{} numbers", row.size()) : row.describe()));
      ok = false;
      continue;
    }
    std::vector<double> values;
    for (std::size_t j = 0; j < row.size(); ++j) {
      auto v = read_number(row.at(j), ctx.diagnostics);
      if (!v) break;
      values.push_back(*v);
    }
    if (values.size() != row.size()) {
      ok = false;
      continue;
    }
    const double t = values[0];
    if (t < 0.0) {
      ctx.diagnostics.error(row.at(0).mark(), row.at(0).path(),
                            fmt::format("the time must be non-negative, found {:g} s", t));
      ok = false;
      continue;
    }
    if (!p.schedule_times.empty() && !(t > p.schedule_times.back())) {
      ctx.diagnostics.error(row.at(0).mark(), row.at(0).path(),
                            fmt::format("the times must increase: {:g} s follows {:g} s", t, p.schedule_times.back()));
      ok = false;
      continue;
    }
    AxisVector f(n);
    for (int a = 0; a < n; ++a) f[a] = values[static_cast<std::size_t>(a + 1)];
    p.schedule_times.push_back(t);
    p.schedule_forces.push_back(f);
  }
  if (!ok) return false;
  if (p.schedule_forces.back() != p.desired_force) {
    const ConfigNode last = node.at(node.size() - 1);
    ctx.diagnostics.error(last.mark(), last.path(),
                          fmt::format("the last row holds {} N but desired_force is {} N: they must agree "
                                      "(desired_force is the force the schedule ends at, which the metrics and "
                                      "the analysis regulate)",
                                      format_vector(p.schedule_forces.back()), format_vector(p.desired_force)));
    return false;
  }
  return true;
}

}  // namespace

VirtualForceType force_error_integral_type() {
  VirtualForceType t;
  t.name = "force_error_integral";
  t.summary =
      "the integrated force error k_i * integral(F_sensed - F_d) dt, switched on at contact and reset on contact loss (paper eq 3, sec IV-A); F_d constant, ramped from switch-on or scheduled in time";
  t.params = {
      required(non_negative(axis_vector_param("gain", "1/s", "integral gain k_i per axis"))),
      required(axis_vector_param("desired_force", "N",
                                 "desired force F_d (force of the environment on the tool): the constant, the ramp's "
                                 "end or the schedule's last row")),
      with_default(non_negative(number_param("enable_above", "N",
                                             "an axis switches on when its contact force rises above this")),
                   1.0),
      with_default(non_negative(number_param("disable_below", "N",
                                             "contact loss: below this an active axis resets and switches off")),
                   0.5),
      with_default(bool_param("reset_on_contact_loss", "reset and switch off on contact loss (the paper's remedy)"),
                   true),
      with_default(non_negative(number_param("reenable_after", "s",
                                             "debounce: after a contact loss an axis switches on again only once its "
                                             "contact force has stayed above enable_above this long (rounded to "
                                             "control periods; 0: at once)")),
                   0.0),
      positive(axis_vector_param("clamp", "N", "optional bound on |integral| per axis (anti wind-up)")),
      positive(number_param("desired_force_ramp", "s",
                            "optional: at each switch-on F_d ramps from the sensed force to desired_force over this "
                            "time")),
      custom_param(kScheduleKey, "list of rows [t, F...]", "s, N",
                   "optional: F_d piecewise linear in the time since reset, rows with increasing t, the first held "
                   "before its time and the last (= desired_force) after; exclusive with desired_force_ramp"),
  };
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<VirtualForce> {
    ForceErrorIntegral::Params p;
    p.gain = ctx.params.vector("gain");
    p.desired_force = ctx.params.vector("desired_force");
    p.enable_above = ctx.params.number("enable_above");
    p.disable_below = ctx.params.number("disable_below");
    p.reset_on_contact_loss = ctx.params.boolean("reset_on_contact_loss");
    p.reenable_after = ctx.params.number("reenable_after");
    p.has_clamp = ctx.params.has("clamp");
    p.clamp = p.has_clamp ? ctx.params.vector("clamp") : AxisVector::Zero(ctx.axes());
    p.ramp_time = ctx.params.has("desired_force_ramp") ? ctx.params.number("desired_force_ramp") : 0.0;
    p.period = ctx.control_period;
    bool ok = true;
    if (p.disable_below > p.enable_above) {
      ctx.error("disable_below", "must not exceed enable_above (the switch needs hysteresis or none)");
      ok = false;
    }
    if (const auto schedule = ctx.config.find(kScheduleKey)) {
      if (p.ramp_time > 0.0) {
        ctx.error("desired_force_ramp",
                  "desired_force_ramp and desired_force_schedule are exclusive (a schedule ramps between its rows)");
        ok = false;
      }
      ok = read_schedule(ctx, *schedule, p) && ok;
    }
    if (!ok) return nullptr;
    return std::make_unique<ForceErrorIntegral>(std::move(p), ctx.axis_names);
  };
  return t;
}

}  // namespace mvdc
