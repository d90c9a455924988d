// `impedance`: the physical leaf (paper eq 2). Task force and joint torque:
//
//   F = -D (x' - x_ref') - K (x - x_ref)           (x: tool position on the node's axes)
//   tau = J^T F + N^T (-K_q (q - q0) - D_q q')     (null-space posture, redundant arms)
//             + J_w^T (-K_o e_o - D_o w)           (orientation hold, spatial arms)
//
// N = I - J^+ J with the damped pseudo-inverse J^+ = J^T (J J^T + lambda^2 I)^-1 of the held
// task (the node's axes, plus rotation when the orientation is held). q0 is the robot's at reset.
// The held orientation q_h is the robot's at reset, or, when the reference carries an orientation
// (a trajectory that turns the tool, NodeMotion::has_orientation), the reference's q_ref at each
// step, with its angular velocity: the hold's moment is then -K_o e_o - D_o (w - w_ref).
// e_o = 2 vec(q q_h^-1), its sign taken so that w >= 0 (q and -q alike): world frame, the rotation
// vector of the error to second order (2 sin(theta/2) along its axis).
//
// acceleration_feedforward: true adds F += Lambda x_ref'' with the robot's task-space inertia
// Lambda = (J M^-1 J^T)^-1 (RobotState::task_inertia; reset throws when the robot offers none).
//
// K and D live in the node's state (set from the YAML at reset), so they can change at run time:
// inputs stiffness, damping, damping_ratio, one value per axis, for diagonal K, D and nominal mass
// only (a node with a full matrix declares none); layers/gain_inputs.h has the semantics. A gain
// change does not move x_ref, so the task force changes only by (K' - K) e + (D' - D) e'.
#pragma once

#include <optional>

#include "framework/direct_kernels.h"
#include "framework/registry.h"

namespace mvdc {

class Impedance final : public Node, public DirectNode {
 public:
  struct Gains {
    AxisMatrix stiffness, damping;                                  ///< N/m, N*s/m
    double posture_stiffness = 0.0, posture_damping = 0.0;          ///< N*m/rad, N*m*s/rad
    double orientation_stiffness = 0.0, orientation_damping = 0.0;  ///< N*m/rad, N*m*s/rad
    AxisMatrix mass;                                                ///< nominal M (kg), only for damping_ratio
    std::optional<AxisVector> damping_ratio;                        ///< the YAML ratio when D follows one
    bool acceleration_feedforward = false;                          ///< F += Lambda x_ref''
  };
  explicit Impedance(Gains gains);

  /// State: q0 (kMaxJoints doubles), the held orientation (w, x, y, z), K and D (axes x axes
  /// each, column-major; the ones in use) and the gain block (layers/gain_inputs.h).
  std::size_t state_size() const override;
  void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const override;
  void command(const CommandContext& context, std::span<double> state, AxisVector& task_force,
               JointVector& torque) const override;
  /// command(), size-specialised.
  CommandKernel command_kernel(int axes) const override;
  /// The YAML gains (the state holds the current ones).
  const Gains& gains() const { return gains_; }
  /// With an orientation hold, the tool follows a reference's orientation.
  bool follows_orientation() const override {
    return gains_.orientation_stiffness > 0.0 || gains_.orientation_damping > 0.0;
  }
  std::vector<std::pair<std::string, std::string>> derived_values() const override {
    return {{"damping", format_matrix(gains_.damping) + " N*s/m"}};
  }
  /// The YAML gains (the analysis studies the graph as declared, not as retuned).
  std::optional<NodeLinearModel> linear_model() const override;

  std::vector<InputDecl> inputs() const override;
  void read_input(int index, std::span<const double> state, std::span<double> out) const override;
  /// A value out of bounds (< 0) keeps the old gains and is counted (rejected_writes).
  void write_input(int index, std::span<const double> values, NodeMotion& self, std::span<double> state) const override;
  /// Gain writes rejected since reset (values out of bounds), from the node's state.
  double rejected_writes(std::span<const double> state) const;

 private:
  template <int N>
  void command_n(const CommandContext& context, double* state, AxisVector& task_force, JointVector& torque) const;
  template <int N>
  static void command_kernel_n(const Node& node, const CommandKernelArgs& args);
  std::size_t matrices_offset() const { return kMaxJoints + 4; }
  std::size_t block_offset() const { return matrices_offset() + 2 * static_cast<std::size_t>(axes_ * axes_); }

  Gains gains_;
  int axes_;
  bool gain_inputs_;  ///< K, D and the nominal mass diagonal
};

NodeType impedance_type();

}  // namespace mvdc
