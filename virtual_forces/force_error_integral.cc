#include "virtual_forces/force_error_integral.h"

#include <algorithm>
#include <cmath>

namespace mvdc {

std::vector<std::string> ForceErrorIntegral::observable_names() const {
  std::vector<std::string> names;
  for (const auto& a : axis_names_) names.push_back("integral." + a);
  for (const auto& a : axis_names_) names.push_back("active." + a);
  return names;
}

// layout: [integral axes][active axes]
void ForceErrorIntegral::observe(std::span<const double> state, std::span<double> out) const {
  std::copy(state.begin(), state.end(), out.begin());
}

void ForceErrorIntegral::do_compute(const ForceContext& context, std::span<double> state, AxisVector& force) const {
  const std::size_t n = axis_names_.size();
  for (std::size_t i = 0; i < n; ++i) {
    const auto a = static_cast<Eigen::Index>(i);
    double& integral = state[i];
    double& active = state[n + i];
    const double sensed = context.sensed_force[a];
    const double sign = p_.desired_force[a] < 0.0 ? -1.0 : 1.0;
    const double contact = sign * sensed;
    if (active == 0.0 && contact > p_.enable_above) active = 1.0;
    if (active != 0.0 && p_.reset_on_contact_loss && contact < p_.disable_below) {
      active = 0.0;
      integral = 0.0;
    }
    if (active != 0.0) {
      integral += p_.gain[a] * (sensed - p_.desired_force[a]) * context.dt;
      if (p_.has_clamp) integral = std::clamp(integral, -p_.clamp[a], p_.clamp[a]);
    }
    force[a] = integral;
  }
}

// One integrator state per axis that is on at the point: I' = k (s - F_d), F = I. An axis is on
// when its contact measure exceeds enable_above, or stays on (it was on at the previous estimate
// of the point) while it is at least disable_below. The clamp is not modelled.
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

VirtualForceType force_error_integral_type() {
  VirtualForceType t;
  t.name = "force_error_integral";
  t.summary =
      "the integrated force error k_i * integral(F_sensed - F_d) dt, switched on at contact and reset on contact loss (paper eq 3, sec IV-A)";
  t.params = {
      required(non_negative(axis_vector_param("gain", "1/s", "integral gain k_i per axis"))),
      required(axis_vector_param("desired_force", "N", "desired force F_d (force of the environment on the tool)")),
      with_default(non_negative(number_param("enable_above", "N",
                                             "an axis switches on when its contact force rises above this")),
                   1.0),
      with_default(non_negative(number_param("disable_below", "N",
                                             "contact loss: below this an active axis resets and switches off")),
                   0.5),
      with_default(bool_param("reset_on_contact_loss", "reset and switch off on contact loss (the paper's remedy)"),
                   true),
      positive(axis_vector_param("clamp", "N", "optional bound on |integral| per axis (anti wind-up)")),
  };
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<VirtualForce> {
    ForceErrorIntegral::Params p;
    p.gain = ctx.params.vector("gain");
    p.desired_force = ctx.params.vector("desired_force");
    p.enable_above = ctx.params.number("enable_above");
    p.disable_below = ctx.params.number("disable_below");
    p.reset_on_contact_loss = ctx.params.boolean("reset_on_contact_loss");
    p.has_clamp = ctx.params.has("clamp");
    p.clamp = p.has_clamp ? ctx.params.vector("clamp") : AxisVector::Zero(ctx.axes());
    if (p.disable_below > p.enable_above) {
      ctx.error("disable_below", "must not exceed enable_above (the switch needs hysteresis or none)");
      return nullptr;
    }
    return std::make_unique<ForceErrorIntegral>(std::move(p), ctx.axis_names);
  };
  return t;
}

}  // namespace mvdc
