// `virtual_dynamics`: a virtual mass-spring-damper relative to its reference (paper eqs 1, 3):
//
//   M (x'' - x_ref'') + D (x' - x_ref') + K (x - x_ref) = sum of its virtual forces
//
// State: the relative position e = x - x_ref and velocity e' (2 x axes doubles). The relative
// dynamics do not depend on the reference's motion, so e is integrated on its own and
// x = x_ref + e after the reference has advanced.
#pragma once

#include "framework/msd_integrator.h"
#include "framework/registry.h"

namespace mvdc {

class VirtualDynamics final : public Node {
 public:
  enum class Start { kTool, kReference };
  VirtualDynamics(MsdIntegrator integrator, Start start, int axes, AxisMatrix damping)
      : integrator_(std::move(integrator)), start_(start), axes_(axes), damping_(std::move(damping)) {}
  /// Declares M and K for linear_model() (the integrator holds them only in its own form).
  void set_linear_model(AxisMatrix mass, AxisMatrix stiffness) {
    mass_ = std::move(mass);
    stiffness_ = std::move(stiffness);
  }

  std::size_t state_size() const override { return 2 * static_cast<std::size_t>(axes_); }
  void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const override;
  void advance(const NodeMotion* reference, const AxisVector& force, double dt, NodeMotion& self,
               std::span<double> state) const override;
  unsigned limit(const LimitContext& context, NodeMotion& self, std::span<double> state) const override;
  std::vector<std::pair<std::string, std::string>> derived_values() const override {
    return {{"damping", format_matrix(damping_) + " N*s/m"}};
  }
  std::optional<NodeLinearModel> linear_model() const override;

 private:
  MsdIntegrator integrator_;
  Start start_;
  int axes_;
  AxisMatrix damping_;           ///< resolved D, N*s/m
  AxisMatrix mass_, stiffness_;  ///< M (kg), K (N/m)
};

NodeType virtual_dynamics_type();

}  // namespace mvdc
