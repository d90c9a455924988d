// `delayed_external_force`: the sensed external force through an extra dead time, an optional
// first-order low-pass and a per-axis gain (paper eq 1: F_ext(t - T)):
//
//   u(k) = F_sensed(k - n), n = dead_time / period;  y += (1 - exp(-2 pi f_c dt)) (u - y);  F = g * y
//
// The delay of a real sensor belongs to the sensor (the simulator's force sensor has its own dead
// time); this dead time is for aligning or emulating extra delay, 0 by default. Before n samples
// have arrived the delayed value is 0 (no contact before the start). State: a ring of n + 1
// samples, the filter output, the write index.
#pragma once

#include "framework/direct_kernels.h"
#include "framework/registry.h"

namespace mvdc {

class DelayedExternalForce final : public VirtualForce, public DirectForce {
 public:
  DelayedExternalForce(int axes, int delay_samples, double filter_alpha, AxisVector gain)
      : axes_(axes), delay_(delay_samples), alpha_(filter_alpha), gain_(std::move(gain)) {}

  std::size_t state_size() const override;
  int delay_samples() const { return delay_; }
  std::optional<ForceLinearModel> linear_model(const ForceOperatingPoint& point) const override;
  ForceKernel force_kernel(int axes) const override;

 protected:
  void do_compute(const ForceContext& context, std::span<double> state, AxisVector& force) const override;

 private:
  template <int N>
  void compute_n(const double* sensed, double* state, double* force) const;
  template <int N>
  static void kernel_n(const VirtualForce& force, const ForceKernelArgs& args);
  int axes_;
  int delay_;     ///< dead time in control periods
  double alpha_;  ///< low-pass step gain, 1 = no filter
  AxisVector gain_;
};

VirtualForceType delayed_external_force_type();

}  // namespace mvdc
