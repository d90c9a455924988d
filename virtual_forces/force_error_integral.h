// `force_error_integral`: the integrated force error of the paper's 3rd layer (eq 3), per axis:
//
//   F_i = integral of k_i (F_sensed,i - F_d,i(t)) dt     while the axis is active
//
// Contact measure c_i = s_i F_sensed,i with s_i = sign(F_d,i(t)) of the desired force in force now
// (+1 where it is 0). An axis switches on when c_i rises above `enable_above`; while on, when c_i
// falls below `disable_below` (contact loss) its integral resets to 0 and it switches off — the
// paper's remedy for the acceleration after contact loss (`reset_on_contact_loss: false` keeps
// integrating). After a contact loss, `reenable_after` debounces the next switch-on: c_i must stay
// above `enable_above` for round(reenable_after / period) + 1 consecutive periods (a brief touch,
// such as a bounce at an edge, does not re-arm the integral). `clamp` bounds |F_i| against wind-up.
//
// The desired force F_d(t) follows a profile (docs/tasks.md, "Force profiles"):
//   constant   `desired_force`;
//   ramp       `desired_force_ramp: T`: from the sensed force at each switch-on of the axis to
//              `desired_force`, linearly over round(T / period) periods (bumpless: the force
//              error starts at 0);
//   schedule   `desired_force_schedule: [[t, F...], ...]`: piecewise linear in the time since
//              reset (s), the first row held before its time, the last after; its last row is
//              `desired_force`.
// The inputs `desired_force` (replaces the profile from then on) and `gain` (k_i) set both at run
// time. `desired_force` is the force regulated (regulation(): the metrics, the analysis).
//
// State per axis: integral (N), active (0/1), desired (N, the F_d used in the last period), gain
// (1/s), override value (N), ramp start (N), periods since switch-on, lost (0/1: a contact loss
// happened), periods above enable_above while off; then the override flag and the periods since reset. Observables: integral.AXIS, active.AXIS, desired.AXIS.
#pragma once

#include <vector>

#include "framework/direct_kernels.h"
#include "framework/registry.h"

namespace mvdc {

class ForceErrorIntegral final : public VirtualForce, public DirectForce {
 public:
  struct Params {
    AxisVector gain;             ///< k_i, 1/s
    AxisVector desired_force;    ///< F_d, N: the constant, the ramp's end, the schedule's last row
    double enable_above = 1.0;   ///< N
    double disable_below = 0.5;  ///< N
    bool reset_on_contact_loss = true;
    double reenable_after = 0.0;  ///< s: the debounce of a switch-on after a contact loss
    bool has_clamp = false;
    AxisVector clamp;                         ///< N
    double ramp_time = 0.0;                   ///< s; 0: no ramp
    double period = 0.001;                    ///< control period, s (the profile's clock)
    std::vector<double> schedule_times;       ///< s, increasing; empty: no schedule
    std::vector<AxisVector> schedule_forces;  ///< N, one per time
  };
  ForceErrorIntegral(Params params, std::vector<std::string> axis_names);

  std::size_t state_size() const override { return 9 * axis_names_.size() + 2; }
  void reset(std::span<double> state) const override;
  std::vector<std::string> observable_names() const override;
  void observe(std::span<const double> state, std::span<double> out) const override;
  /// compute(), then observe() into ForceKernelArgs::observables when set.
  ForceKernel force_kernel(int axes) const override;
  std::optional<ForceLinearModel> linear_model(const ForceOperatingPoint& point) const override;
  std::optional<ForceRegulation> regulation() const override {
    return ForceRegulation{p_.desired_force, "desired_force"};
  }
  std::vector<std::pair<std::string, std::string>> derived_values() const override;
  std::vector<InputDecl> inputs() const override;
  void read_input(int index, std::span<const double> state, std::span<double> out) const override;
  void write_input(int index, std::span<const double> values, std::span<double> state) const override;

  /// The schedule's F_d on axis `a` at time `t` (s since reset); requires a schedule.
  double scheduled(int a, double t) const;

 protected:
  void do_compute(const ForceContext& context, std::span<double> state, AxisVector& force) const override;

 private:
  void compute_raw(const double* sensed, double dt, std::span<double> state, double* force) const;
  static void kernel(const VirtualForce& force, const ForceKernelArgs& args);
  /// F_d on axis `a` for the coming period, from the state.
  double desired_now(std::size_t a, std::span<const double> state) const;

  Params p_;
  std::vector<std::string> axis_names_;
  long ramp_periods_ = 0;          ///< round(ramp_time / period), at least 1 with a ramp; 0 without
  double reenable_periods_ = 0.0;  ///< round(reenable_after / period)
};

VirtualForceType force_error_integral_type();

}  // namespace mvdc
