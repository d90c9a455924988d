// The joint position servo of a position-controlled arm (UR, KUKA FRI position mode, Yaskawa), as
// the simulator plays it: the controller's joint position and velocity commands
// (ControlOutput::joint_position / joint_velocity) go through the servo's own dead time, then a
// stiff joint-space PD with the arm's mass matrix,
//
//   tau = M(q) (w^2 (q_d - q) + 2 zeta w (dq_d - dq)),   w = 2 pi bandwidth,
//
// added on top of the robot's gravity compensation, so that each joint closes as the second-order
// system q'' + 2 zeta w q' + w^2 q = w^2 q_d + 2 zeta w dq_d (Coriolis and centrifugal terms, small
// at servo speeds, left over). (q_d, dq_d) is the command of `dead_time / control period` periods
// before; before the first command has come through, the servo holds the joint position at reset
// at rest. The torque is held over the control period (zero-order hold), like the controller's.
#pragma once

#include <functional>
#include <vector>

#include "framework/types.h"

namespace mvdc::sim {

struct PositionServoParams {
  double bandwidth = 30.0;     ///< Hz, the closed joint's natural frequency w / (2 pi)
  double damping_ratio = 1.0;  ///< zeta
  double dead_time = 0.0;      ///< s, the servo's own delay, a whole number of control periods
};

class PositionServo {
 public:
  /// M(q), kg*m^2 (joints x joints) at the joint position q.
  using MassMatrix = std::function<JointMatrix(const JointVector&)>;

  /// Throws std::invalid_argument for a non-positive bandwidth or control period, a negative
  /// damping ratio, a dead time that is negative or not a whole number of periods, or no joints.
  PositionServo(const PositionServoParams& params, double control_period, int joints, MassMatrix mass_matrix);

  /// The servo at `q`, at rest: every command in the dead time is (q, 0).
  void reset(const JointVector& q);
  /// One control period: takes this period's command into the dead time and returns the torque
  /// (N*m, on top of the gravity compensation) from the command due now at the joint state (q, dq).
  const JointVector& step(const JointVector& q_cmd, const JointVector& dq_cmd, const JointVector& q,
                          const JointVector& dq);

  const PositionServoParams& params() const { return params_; }
  int delay_periods() const { return delay_; }
  /// The command the last step() acted on (q_d, dq_d).
  const JointVector& position_due() const { return due_position_; }
  const JointVector& velocity_due() const { return due_velocity_; }
  const JointVector& torque() const { return torque_; }

 private:
  PositionServoParams params_;
  double omega_;
  int joints_;
  int delay_;
  MassMatrix mass_matrix_;
  std::vector<JointVector> positions_, velocities_;  // ring of delay_ + 1 commands
  std::size_t next_ = 0;
  JointVector due_position_, due_velocity_, torque_;
};

}  // namespace mvdc::sim
