#include "virtual_forces/delayed_external_force.h"

#include <cmath>

#include <fmt/format.h>

#include "framework/axis_kernels.h"

namespace mvdc {

// layout: [ring (delay + 1) x axes][filter axes][write index]
std::size_t DelayedExternalForce::state_size() const {
  return static_cast<std::size_t>((delay_ + 1) * axes_ + axes_ + 1);
}

template <int N>
[[gnu::always_inline]] inline void DelayedExternalForce::compute_n(const double* sensed, double* state,
                                                                   double* force) const {
  const std::size_t slots = static_cast<std::size_t>(delay_ + 1);
  const auto n = static_cast<std::size_t>(kernels::count<N>(axes_));
  double* ring = state;
  double* filter = ring + slots * n;
  double& index = filter[n];
  const auto write = static_cast<std::size_t>(index);
  for (std::size_t a = 0; a < n; ++a) ring[write * n + a] = sensed[a];
  // the oldest slot is the sample of `delay_` periods ago
  const std::size_t read = write + 1 == slots ? 0 : write + 1;  // (write + 1) mod slots, without a division
  for (std::size_t a = 0; a < n; ++a) {
    const double u = ring[read * n + a];
    // without a filter the output is the delayed sample itself, bit for bit
    filter[a] = alpha_ == 1.0 ? u : filter[a] + alpha_ * (u - filter[a]);
    force[a] = gain_[static_cast<Eigen::Index>(a)] * filter[a];
  }
  index = static_cast<double>(read);
}

void DelayedExternalForce::do_compute(const ForceContext& context, std::span<double> state, AxisVector& force) const {
  compute_n<Eigen::Dynamic>(context.sensed_force.data(), state.data(), force.data());
}

template <int N>
void DelayedExternalForce::kernel_n(const VirtualForce& force, const ForceKernelArgs& args) {
  static_cast<const DelayedExternalForce&>(force).compute_n<N>(args.sensed_force, args.state, args.force);
}

ForceKernel DelayedExternalForce::force_kernel(int axes) const {
  return kernels::with_axis_count(axes, [](auto n) -> ForceKernel { return &kernel_n<decltype(n)::value>; });
}

// Linear already: the delay, the low-pass y' = (s - y) / tau (tau = 1 / (2 pi f_c)) and the gain.
std::optional<ForceLinearModel> DelayedExternalForce::linear_model(const ForceOperatingPoint& point) const {
  const AxisMatrix gain = gain_.asDiagonal();
  if (alpha_ == 1.0) {
    ForceLinearModel m = ForceLinearModel::stateless(axes_);
    m.dead_time_samples = delay_;
    m.Ds = gain;
    return m;
  }
  ForceLinearModel m = ForceLinearModel::with_states(axes_, axes_);
  m.dead_time_samples = delay_;
  const double tau = -point.dt / std::log1p(-alpha_);  // alpha = 1 - exp(-dt / tau)
  const auto I = Eigen::MatrixXd::Identity(axes_, axes_);
  m.A = -I / tau;
  m.Bs = I / tau;
  m.Ad = (1.0 - alpha_) * I;
  m.Bsd = alpha_ * I;
  m.C = gain;
  for (int a = 0; a < axes_; ++a) {
    m.state_axis[static_cast<std::size_t>(a)] = a;
    m.state_names[static_cast<std::size_t>(a)] = "filter";
  }
  return m;
}

VirtualForceType delayed_external_force_type() {
  VirtualForceType t;
  t.name = "delayed_external_force";
  t.summary =
      "the sensed external force F_ext(t - T), optionally low-pass filtered, times a per-axis gain (paper eq 1)";
  t.params = {
      with_default(non_negative(number_param("dead_time", "s", "extra dead time T, a multiple of the control period")),
                   0.0),
      with_default(non_negative(number_param("cutoff_frequency", "Hz", "first-order low-pass cutoff; 0 = no filter")),
                   0.0),
      with_default(axis_vector_param("gain", "", "per-axis gain (0 deselects an axis)"), 1.0),
  };
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<VirtualForce> {
    const double dead_time = ctx.params.number("dead_time");
    const double samples = dead_time / ctx.control_period;
    const double rounded = std::round(samples);
    if (std::abs(samples - rounded) > 1e-9 * std::max(1.0, samples)) {
      ctx.error("dead_time",
                fmt::format("{:g} s is not a multiple of the control period {:g} s", dead_time, ctx.control_period));
      return nullptr;
    }
    if (rounded > 1e6) {
      ctx.error("dead_time", fmt::format("{:g} s is more than 1e6 control periods", dead_time));
      return nullptr;
    }
    const double fc = ctx.params.number("cutoff_frequency");
    const double alpha = fc > 0.0 ? 1.0 - std::exp(-2.0 * M_PI * fc * ctx.control_period) : 1.0;
    return std::make_unique<DelayedExternalForce>(ctx.axes(), static_cast<int>(rounded), alpha,
                                                  ctx.params.vector("gain"));
  };
  return t;
}

}  // namespace mvdc
