// `joint_position_command`: the command node for arms that take joint positions (a position servo:
// UR before PolyScope 5.23, KUKA FRI position mode, Yaskawa) instead of torques. It follows its
// reference (the virtual object an impedance would follow) by differential inverse kinematics with
// damped least squares, on an integrated command state q_c (rad; m for a prismatic joint):
//
//   x_c   = x + J (q_c - q)                        where q_c puts the tool, to first order about q
//   v     = x_ref' + k (x_ref - x_c)               m/s, node axes (k: `gain`, 1/s per axis)
//   dq    = J^T (J J^T + lambda^2 I)^-1 v          rad/s (lambda: `dls_damping`, m)
//   dq   *= min(1, min_j max_joint_speed_j / |dq_j|)   the speed limit keeps the direction
//   q_c  += dq dt, clamped to [joint_lower, joint_upper]; dq_j = 0 where it was clamped
//
// and commands q_c and dq (ControlOutput::joint_position / joint_velocity; the torque and the task
// force stay 0). Why the integrated state and not v = x_ref' + k (x_ref - x) from the measured tool
// with q_cmd = q + dq dt: a servo follows its command with a lag (its bandwidth) and a dead time of
// its own. Closed around the measured x, that lag sits inside the command's loop: k must stay well
// below the servo's bandwidth or the loop rings, and where the tool cannot move (pressed on a
// surface) the error never closes, so q_cmd winds into the surface without bound (an integral of
// position error: infinite stiffness, and the force layers above lose their meaning). Closed around
// its own state, the command is a pure feed-forward of the reference through the kinematics (J only
// changes the map, not the loop): the servo's lag and dead time only delay the tool behind q_c, as
// they would delay any trajectory, and in contact q_c stays where x_ref is, so the force is the
// servo's own stiffness times the deflection — the role the impedance's K played. k only removes
// what the first-order step leaves (the damping lambda, a limit that acted, the curvature of the
// kinematics); k dt < 1 keeps that correction monotone.
//
// Contact: the servo is stiffer than the paper's impedance (a 30 Hz servo on the 2-link arm is
// Lambda_z w^2 = 1.18e4 N/m at the tool, 50 Hz 3.29e4 N/m, against K_di = 5000 N/m), so the
// admittance layer above sees a stiffer environment and its damping must be tuned for that
// (graphs/tasks/position_interface.yaml). Adding the impedance's quasi-static deflection
// x_ref + F/K to the command (admittance on a position servo) is not done: the sensed force, with
// the sensor's dead time, would then move the command directly, a loop whose gain K_eff / K (K_eff
// the servo and the environment in series, above K) exceeds 1 with that delay inside it.
//
// Joint limits (`joint_lower`, `joint_upper`, one value per joint) and the speed limit
// (`max_joint_speed`: one value or one per joint) are checked against the robot's joint count at
// reset (a located ConfigError, like safety.max_torque's), and the robot's start inside the limits
// (std::invalid_argument).
#pragma once

#include "framework/registry.h"

namespace mvdc {

class JointPositionCommand final : public Node {
 public:
  struct Params {
    AxisVector gain;            ///< k, 1/s, node axes
    double dls_damping = 0.01;  ///< lambda, m
    JointVector lower, upper;   ///< rad or m, per joint; size 0 = none
    JointVector max_speed;      ///< rad/s, one for all or per joint; size 0 = none
    /// Where each list is written (for the errors at reset): joint_lower, joint_upper, max_joint_speed.
    SourceMark marks[3];
    std::string paths[3];
  };
  explicit JointPositionCommand(Params params) : params_(std::move(params)) {}

  const Params& params() const { return params_; }

  /// State: q_c, kMaxJoints doubles.
  std::size_t state_size() const override { return kMaxJoints; }
  /// q_c = q; throws ConfigError (at the list) when a per-joint list does not match the robot's
  /// joint count, std::invalid_argument when q is outside the limits.
  void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const override;
  bool commands_joint_positions() const override { return true; }
  /// Its gain k and damping lambda (framework/linear_model.h, kJointPositionCommand); the limits
  /// are clamps, outside the linear model (noted).
  std::optional<NodeLinearModel> linear_model() const override;
  unsigned joint_command(const CommandContext& context, std::span<double> state, JointVector& position,
                         JointVector& velocity) const override;

 private:
  Params params_;
};

NodeType joint_position_command_type();

}  // namespace mvdc
