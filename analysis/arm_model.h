// The arm in joint space at the operating point (docs/analysis.md, "URDF arms"): states δq, δq'
// (one per joint), the tool's deviation δx = J δq on the task axes, and
//
//   M δq'' = J^T (F_cmd + F_env) - K_j δq - D_j δq' - B δq'
//
// with M = M(q0) the chain's mass matrix at the operating pose (gravity compensation exact), F_cmd
// the impedance's task force, K_j, D_j what the controller adds in joint space besides J^T F_cmd
// (the null-space posture term N^T (-K_q (q - q_reset) - D_q q') and the orientation hold
// J_w^T (-K_o e_o - D_o w), linearised at the pose), and B the joint friction's slope at rest.
// The geometric terms δJ^T F cancel: the command and the contact act at the tool point and
// balance at the operating point.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/types.h"

namespace mvdc::analysis {

struct ArmModel {
  Eigen::MatrixXd M;         ///< joints x joints, kg*m^2 (rad) / kg (m)
  Eigen::MatrixXd J;         ///< task axes x joints: dx = J dq, m/rad
  Eigen::MatrixXd Kj, Dj;    ///< joints x joints: the controller's joint-space stiffness (N*m/rad), damping (N*m*s/rad)
  Eigen::VectorXd friction;  ///< per joint, the friction's slope at rest, N*m*s/rad
  std::vector<std::string> joint_names;

  int joints() const { return static_cast<int>(M.rows()); }
  /// The controller's torque for state (q, dq) and task force F (deviations), N*m: J^T F - K_j q - D_j dq.
  Eigen::VectorXd command_torque(const Eigen::VectorXd& q, const Eigen::VectorXd& dq, const AxisVector& F) const;
  /// q'' for a total joint torque tau (the arm's own friction added here), rad/s^2.
  Eigen::VectorXd acceleration(const Eigen::VectorXd& dq, const Eigen::VectorXd& tau) const;
};

/// The impedance's joint-space terms (framework/linear_model.h, kTaskImpedance).
struct JointSpaceGains {
  double posture_stiffness = 0.0, posture_damping = 0.0;          ///< N*m/rad, N*m*s/rad
  double orientation_stiffness = 0.0, orientation_damping = 0.0;  ///< N*m/rad, N*m*s/rad
  bool holds_orientation() const { return orientation_stiffness > 0.0 || orientation_damping > 0.0; }
  bool holds_posture() const { return posture_stiffness > 0.0 || posture_damping > 0.0; }
};

/// The null-space projector's transpose the impedance applies to its posture torque,
/// N^T = I - J_h^T (J_h J_h^T + lambda^2 I)^-1 J_h (J_h: the held task rows; layers/impedance.h).
Eigen::MatrixXd null_space_projector(const Eigen::MatrixXd& held_jacobian);

}  // namespace mvdc::analysis
