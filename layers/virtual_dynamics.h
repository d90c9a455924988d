// `virtual_dynamics`: a virtual mass-spring-damper relative to its reference (paper eqs 1, 3):
//
//   M (x'' - x_ref'') + D (x' - x_ref') + K (x - x_ref) = sum of its virtual forces
//
// State: the relative position e = x - x_ref and velocity e' (2 x axes doubles), then the gains
// (a GainBlock, layers/gain_inputs.h) and the integrator's coefficients (MsdIntegrator::pack).
// The relative dynamics do not depend on the reference's motion, so e is integrated on its own
// and x = x_ref + e after the reference has advanced; and since e is the state, changing the
// gains at run time moves neither e nor x (only the acceleration changes).
//
// Run-time inputs (diagonal M, K and D only; a node with a full matrix declares none): mass,
// stiffness, damping, damping_ratio, one value per axis (layers/gain_inputs.h: semantics).
#pragma once

#include <optional>

#include "framework/direct_kernels.h"
#include "framework/msd_integrator.h"
#include "framework/registry.h"

namespace mvdc {

class VirtualDynamics final : public Node, public DirectNode {
 public:
  enum class Start { kTool, kReference };
  /// `damping_ratio`: the YAML ratio when the damping follows one, nullopt for a fixed `damping`.
  VirtualDynamics(MsdIntegrator integrator, Start start, AxisMatrix mass, AxisMatrix damping, AxisMatrix stiffness,
                  std::optional<AxisVector> damping_ratio);

  std::size_t state_size() const override;
  void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const override;
  void advance(const NodeMotion* reference, const AxisVector& force, double dt, NodeMotion& self,
               std::span<double> state) const override;
  unsigned limit(const LimitContext& context, NodeMotion& self, std::span<double> state) const override;
  /// advance() then, with limits, limit(), size-specialised.
  AdvanceKernel advance_kernel(int axes) const override;
  std::vector<std::pair<std::string, std::string>> derived_values() const override {
    return {{"damping", format_matrix(damping_) + " N*s/m"}};
  }
  /// The YAML gains (the analysis studies the graph as declared, not as retuned).
  std::optional<NodeLinearModel> linear_model() const override;

  std::vector<InputDecl> inputs() const override;
  void read_input(int index, std::span<const double> state, std::span<double> out) const override;
  /// A value out of bounds (mass <= 0, stiffness or damping < 0) keeps the old gains and is
  /// counted (rejected_writes).
  void write_input(int index, std::span<const double> values, NodeMotion& self, std::span<double> state) const override;
  /// Gain writes rejected since reset (values out of bounds), from the node's state.
  double rejected_writes(std::span<const double> state) const;

 private:
  template <int N>
  void advance_n(const NodeMotion& reference, const double* force, NodeMotion& self, double* state) const;
  template <int N>
  static unsigned advance_kernel_n(const Node& node, const AdvanceKernelArgs& args);
  std::span<double> gain_block(std::span<double> state) const;
  std::span<double> coefficients(std::span<double> state) const;

  MsdIntegrator integrator_;  ///< with the YAML gains; the state holds the current ones
  Start start_;
  int axes_;
  AxisMatrix mass_, damping_, stiffness_;  ///< YAML M (kg), resolved D (N*s/m), K (N/m)
  std::optional<AxisVector> damping_ratio_;
  bool gain_inputs_;  ///< M, D and K diagonal
};

NodeType virtual_dynamics_type();

}  // namespace mvdc
