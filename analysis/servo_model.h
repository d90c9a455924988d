// A joint_position_command node and the arm's position servo in the analysis (docs/analysis.md,
// "Position-servoed arms"): the command's integrated state q_c, carried as its task coordinates
// c = J δq_c (δq_c stays in the row space of J: the command only moves it by J^T (.)), and the
// servo's joint-space PD after its dead time. With deviations about the operating point and J, M
// frozen there:
//
//   c'   = G (x_ref' + k (x_ref - c)),       G = J J^T (J J^T + lambda^2 I)^-1   (task axes)
//   q_d  = J^+ c,  dq_d = J^+ c'             J^+ = J^T (J J^T)^-1, both of d control periods before
//   tau  = M (w^2 (q_d - q) + 2 zeta w (dq_d - dq)),   M q'' = tau + J^T F_env - B q'
//
// In contact q_c rests where x_ref is (x_c = x_ref) and the servo's stiffness at the tool,
// K_s = w^2 (J M^-1 J^T)^-1, holds the contact force. The sampled loop has the servo's dead time
// exactly (a shift register of d commands); the continuous one a second-order Padé approximant.
#pragma once

#include <string>

#include <Eigen/Core>

#include "analysis/arm_model.h"
#include "framework/types.h"

namespace mvdc::analysis {

struct ServoCommand {
  std::string node;           ///< the command node's name
  AxisVector gain;            ///< k, 1/s, task axes
  double dls_damping = 0.0;   ///< lambda, m
  double omega = 0.0;         ///< w = 2 pi bandwidth, rad/s
  double zeta = 0.0;          ///< the servo's damping ratio
  int delay_samples = 0;      ///< the servo's dead time, control periods
  double dead_time = 0.0;     ///< s
  AxisMatrix task_stiffness;  ///< K_s = w^2 (J M^-1 J^T)^-1 at the pose, N/m (the statics)

  /// G = J J^T (J J^T + lambda^2 I)^-1: how much of the task velocity the damped step makes.
  AxisMatrix dls_gain(const ArmModel& arm) const;
  /// c' (continuous) or the period's task velocity G v (sampled), m/s: v = x_ref' + k (x_ref - c).
  AxisVector command_rate(const ArmModel& arm, const AxisVector& c, const AxisVector& ref_position,
                          const AxisVector& ref_velocity) const;
  /// The servo's torque, N*m, for the command due (task coordinates c_d, c_d') at the joint state.
  Eigen::VectorXd torque(const ArmModel& arm, const AxisVector& c_due, const AxisVector& rate_due,
                         const Eigen::VectorXd& q, const Eigen::VectorXd& dq) const;
};

/// The servo's stiffness at the tool, w^2 (J M^-1 J^T)^-1, N/m.
AxisMatrix servo_task_stiffness(double omega, const ArmModel& arm);

/// The second-order Padé approximant of e^{-sT}, (1 - a s + b s^2)/(1 + a s + b s^2): a = T/2, b = T^2/12.
struct PadeDelay {
  double a = 0.0, b = 0.0;
  explicit PadeDelay(double T) : a(T / 2.0), b(T * T / 12.0) {}
};

}  // namespace mvdc::analysis
