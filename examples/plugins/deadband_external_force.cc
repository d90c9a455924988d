// Example plugin (docs/plugins.md): the virtual force type `deadband_external_force`.
//
// The sensed external force through a deadband, optionally low-pass filtered first, per axis:
//
//   f_i = f_i + alpha (F_sensed,i - f_i)        alpha = 1 - exp(-dt / time_constant) (1 for none)
//   F_i = gain_i (f_i - clamp(f_i, -width_i, width_i))
//
// so |f_i| <= width_i gives no force at all and above it the force grows from 0 (no jump). Put
// it in place of `delayed_external_force` on an admittance layer and sensor noise, bias drift or
// light brushes below `width` no longer move the virtual object; pressing harder still does.
//
// State: the filtered force f per axis (N), observable as "filtered.<axis>".
//
// Capability (docs/plugins.md, docs/analysis.md): linear_model() linearises it at the operating
// point, so `mvdc analyze` and `mvdc stability-map` work on graphs that use it. At rest f equals
// the sensed force there; outside the deadband (and everywhere for width 0) the slope is the gain,
// inside it is 0.
#include <cmath>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "framework/plugin_api.h"

namespace {

class DeadbandExternalForce final : public mvdc::VirtualForce {
 public:
  DeadbandExternalForce(mvdc::AxisVector width, mvdc::AxisVector gain, double alpha,
                        std::vector<std::string> axis_names)
      : width_(std::move(width)), gain_(std::move(gain)), alpha_(alpha), axis_names_(std::move(axis_names)) {}

  // The framework allocates this many doubles once and hands them to reset/compute/observe.
  std::size_t state_size() const override { return axis_names_.size(); }

  // Default reset() zeroes the state: the filter starts at 0 N.

  std::vector<std::string> observable_names() const override {
    std::vector<std::string> names;
    for (const auto& axis : axis_names_) names.push_back("filtered." + axis);
    return names;
  }

  void observe(std::span<const double> state, std::span<double> out) const override {
    for (std::size_t i = 0; i < state.size(); ++i) out[i] = state[i];
  }

  // Not real-time: called by the analysis. s is the sensed force, v the node's velocity:
  //   f' = (s - f) / tau     F = slope f + f0   (continuous; one period: f+ = (1 - alpha) f + alpha s)
  std::optional<mvdc::ForceLinearModel> linear_model(const mvdc::ForceOperatingPoint& point) const override {
    const int n = static_cast<int>(axis_names_.size());
    mvdc::AxisVector slope(n), offset(n);
    for (int a = 0; a < n; ++a) {
      const double s = point.sensed_force[a];
      // a zero width is no deadband: the slope is the gain even where the force is 0 (no kink there)
      slope[a] = width_[a] == 0.0 || std::abs(s) > width_[a] ? gain_[a] : 0.0;
      offset[a] = -slope[a] * (s > 0.0 ? width_[a] : -width_[a]);  // F = g (f - w) above, g (f + w) below
    }
    if (alpha_ == 1.0) {
      mvdc::ForceLinearModel m = mvdc::ForceLinearModel::stateless(n);
      m.Ds = slope.asDiagonal();
      m.f0 = offset;
      return m;
    }
    mvdc::ForceLinearModel m = mvdc::ForceLinearModel::with_states(n, n);
    m.f0 = offset;
    const double tau = -point.dt / std::log1p(-alpha_);
    const auto I = Eigen::MatrixXd::Identity(n, n);
    m.A = -I / tau;
    m.Bs = I / tau;
    m.Ad = (1.0 - alpha_) * I;
    m.Bsd = alpha_ * I;
    m.C = slope.asDiagonal();
    for (int a = 0; a < n; ++a) {
      m.state_axis[static_cast<std::size_t>(a)] = a;
      m.state_names[static_cast<std::size_t>(a)] = "filtered";
    }
    return m;
  }

 protected:
  // Real-time: no allocation, no lock, no I/O, no exceptions. `force` is sized and zeroed.
  void do_compute(const mvdc::ForceContext& context, std::span<double> state, mvdc::AxisVector& force) const override {
    for (std::size_t i = 0; i < state.size(); ++i) {
      const auto a = static_cast<Eigen::Index>(i);
      double& filtered = state[i];
      filtered += alpha_ * (context.sensed_force[a] - filtered);
      const double w = width_[a];
      const double outside = filtered > w ? filtered - w : (filtered < -w ? filtered + w : 0.0);
      force[a] = gain_[a] * outside;
    }
  }

 private:
  mvdc::AxisVector width_;  // N
  mvdc::AxisVector gain_;
  double alpha_;  // filter coefficient per control period
  std::vector<std::string> axis_names_;
};

mvdc::VirtualForceType deadband_external_force_type() {
  using namespace mvdc;
  VirtualForceType t;
  t.name = "deadband_external_force";
  t.summary =
      "the sensed external force through a per-axis deadband (no force while |F| <= width), optionally low-pass filtered first";
  t.params = {
      required(non_negative(axis_vector_param("width", "N", "half-width of the deadband per axis"))),
      with_default(axis_vector_param("gain", "", "per-axis gain (0 deselects an axis)"), 1.0),
      with_default(non_negative(number_param("time_constant", "s",
                                             "first-order low-pass time constant before the deadband; 0 = no filter")),
                   0.0),
  };
  // Not real-time: runs once when the graph is built. Parameters arrive validated (kinds, sizes,
  // bounds); checks that need more than one of them report through ctx.error (file:line:col).
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<VirtualForce> {
    const double tau = ctx.params.number("time_constant");
    if (tau > 0.0 && tau < ctx.control_period) {
      ctx.error("time_constant", "must be 0 (no filter) or at least the control period");
      return nullptr;
    }
    const double alpha = tau > 0.0 ? 1.0 - std::exp(-ctx.control_period / tau) : 1.0;
    return std::make_unique<DeadbandExternalForce>(ctx.params.vector("width"), ctx.params.vector("gain"), alpha,
                                                   ctx.axis_names);
  };
  return t;
}

}  // namespace

MVDC_PLUGIN_ABI_EXPORT

MVDC_PLUGIN_REGISTER(mvdc::Registry& registry) { registry.add_virtual_force_type(deadband_external_force_type()); }
