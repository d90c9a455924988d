// `force_error_integral`: the integrated force error of the paper's 3rd layer (eq 3), per axis:
//
//   F_i = integral of k_i (F_sensed,i - F_d,i) dt     while the axis is active
//
// Contact measure c_i = s_i F_sensed,i with s_i = sign(F_d,i) (+1 where F_d,i = 0). An axis
// switches on when c_i rises above `enable_above`; while on, when c_i falls below
// `disable_below` (contact loss) its integral resets to 0 and it switches off — the paper's remedy
// for the acceleration after contact loss (`reset_on_contact_loss: false` keeps integrating).
// `clamp` bounds |F_i| against wind-up. State per axis: integral (N), active (0/1).
#pragma once

#include "framework/registry.h"

namespace mvdc {

class ForceErrorIntegral final : public VirtualForce {
 public:
  struct Params {
    AxisVector gain;             ///< k_i, 1/s
    AxisVector desired_force;    ///< F_d, N
    double enable_above = 1.0;   ///< N
    double disable_below = 0.5;  ///< N
    bool reset_on_contact_loss = true;
    bool has_clamp = false;
    AxisVector clamp;  ///< N
  };
  ForceErrorIntegral(Params params, std::vector<std::string> axis_names)
      : p_(std::move(params)), axis_names_(std::move(axis_names)) {}

  std::size_t state_size() const override { return 2 * axis_names_.size(); }
  std::vector<std::string> observable_names() const override;
  void observe(std::span<const double> state, std::span<double> out) const override;
  std::optional<ForceLinearModel> linear_model(const ForceOperatingPoint& point) const override;
  std::optional<ForceRegulation> regulation() const override {
    return ForceRegulation{p_.desired_force, "desired_force"};
  }

 protected:
  void do_compute(const ForceContext& context, std::span<double> state, AxisVector& force) const override;

 private:
  Params p_;
  std::vector<std::string> axis_names_;
};

VirtualForceType force_error_integral_type();

}  // namespace mvdc
