// `proximity`: preemptive impact reduction from a distance signal (after MVDC, Arita et al.,
// T-RO 2023). A damper on the virtual object's approach speed that grows as the distance shrinks:
//
//   v = x' . u                            approach speed of this node along the sensing direction u:
//                                         x' is the node's own ABSOLUTE velocity (world frame, its
//                                         axes), not the tool's and not relative to its reference
//   c(d) = c_max (1 - d / range)^p        for 0 <= d < range, 0 beyond (and for no reading)
//   F = -c(d) max(v, 0) u                 brakes an approach only; zero at rest and when receding
//
// u is the channel's unit direction (normalized at build), d the distance in m from
// SensorSignals::proximity[channel]. No state.
#pragma once

#include "framework/direct_kernels.h"
#include "framework/registry.h"

namespace mvdc {

class ProximityForce final : public VirtualForce, public DirectForce {
 public:
  struct Params {
    int channel = 0;
    AxisVector direction;  ///< unit vector, node axes
    double range = 0.1;    ///< m
    double damping = 0.0;  ///< c_max, N*s/m
    double exponent = 2.0;
  };
  explicit ProximityForce(Params params) : p_(std::move(params)) {}
  /// c(d), N*s/m
  double damping_at(double distance) const;
  /// Linearised at rest: the one-sided damper F = -c(d) max(v . u, 0) u by its describing function
  /// for a small oscillation, the damper -c(d)/2 (u . v) u (half of each cycle brakes).
  std::optional<ForceLinearModel> linear_model(const ForceOperatingPoint& point) const override;
  ForceKernel force_kernel(int axes) const override;

 protected:
  void do_compute(const ForceContext& context, std::span<double> state, AxisVector& force) const override;

 private:
  static void kernel(const VirtualForce& force, const ForceKernelArgs& args);
  Params p_;
};

VirtualForceType proximity_force_type();

}  // namespace mvdc
