#include "virtual_forces/force_error_integral.h"

#include <algorithm>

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

VirtualForceType force_error_integral_type() {
  VirtualForceType t;
  t.name = "force_error_integral";
  t.summary = "the integrated force error k_i * integral(F_sensed - F_d) dt, switched on at contact and reset on contact loss (paper eq 3, sec IV-A)";
  t.params = {
      required(non_negative(axis_vector_param("gain", "1/s", "integral gain k_i per axis"))),
      required(axis_vector_param("desired_force", "N", "desired force F_d (force of the environment on the tool)")),
      with_default(non_negative(number_param("enable_above", "N", "an axis switches on when its contact force rises above this")), 1.0),
      with_default(non_negative(number_param("disable_below", "N", "contact loss: below this an active axis resets and switches off")), 0.5),
      with_default(bool_param("reset_on_contact_loss", "reset and switch off on contact loss (the paper's remedy)"), true),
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
