// `impedance`: the physical leaf (paper eq 2). Task force and joint torque:
//
//   F = -D (x' - x_ref') - K (x - x_ref)           (x: tool position on the node's axes)
//   tau = J^T F + N^T (-K_q (q - q0) - D_q q')     (null-space posture, redundant arms)
//             + J_w^T (-K_o e_o - D_o w)           (orientation hold, spatial arms)
//
// N = I - J^+ J with the damped pseudo-inverse J^+ = J^T (J J^T + lambda^2 I)^-1 of the held
// task (the node's axes, plus rotation when the orientation is held). q0 and the held orientation
// are the robot's at reset; e_o = 2 vec(q q0^-1) (world frame, small-angle rotation vector).
#pragma once

#include "framework/registry.h"

namespace mvdc {

class Impedance final : public Node {
 public:
  struct Gains {
    AxisMatrix stiffness, damping;                                  ///< N/m, N*s/m
    double posture_stiffness = 0.0, posture_damping = 0.0;          ///< N*m/rad, N*m*s/rad
    double orientation_stiffness = 0.0, orientation_damping = 0.0;  ///< N*m/rad, N*m*s/rad
  };
  explicit Impedance(Gains gains) : gains_(std::move(gains)) {}

  /// State: q0 (kMaxJoints doubles) and the held orientation (w, x, y, z).
  std::size_t state_size() const override { return kMaxJoints + 4; }
  void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const override;
  void command(const CommandContext& context, std::span<double> state, AxisVector& task_force,
               JointVector& torque) const override;
  const Gains& gains() const { return gains_; }
  std::vector<std::pair<std::string, std::string>> derived_values() const override {
    return {{"damping", format_matrix(gains_.damping) + " N*s/m"}};
  }
  std::optional<NodeLinearModel> linear_model() const override;

 private:
  Gains gains_;
};

NodeType impedance_type();

}  // namespace mvdc
