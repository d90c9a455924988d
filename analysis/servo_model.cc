#include "analysis/servo_model.h"

#include <Eigen/LU>
#include <Eigen/QR>

namespace mvdc::analysis {

AxisMatrix ServoCommand::dls_gain(const ArmModel& arm) const {
  const Eigen::MatrixXd jjt = arm.J * arm.J.transpose();
  Eigen::MatrixXd damped = jjt;
  damped.diagonal().array() += dls_damping * dls_damping;
  return jjt * damped.inverse();
}

AxisVector ServoCommand::command_rate(const ArmModel& arm, const AxisVector& c, const AxisVector& ref_position,
                                      const AxisVector& ref_velocity) const {
  return dls_gain(arm) * AxisVector(ref_velocity + gain.cwiseProduct(ref_position - c));
}

Eigen::VectorXd ServoCommand::torque(const ArmModel& arm, const AxisVector& c_due, const AxisVector& rate_due,
                                     const Eigen::VectorXd& q, const Eigen::VectorXd& dq) const {
  // J^+ (= J^T (J J^T)^-1 away from a singular pose): the joint command in the row space of J
  // that puts the tool at c
  const Eigen::MatrixXd right = arm.J.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::VectorXd qd = right * c_due, dqd = right * rate_due;
  return arm.M * (omega * omega * (qd - q) + 2.0 * zeta * omega * (dqd - dq));
}

AxisMatrix servo_task_stiffness(double omega, const ArmModel& arm) {
  const Eigen::MatrixXd linv = arm.J * arm.M.inverse() * arm.J.transpose();
  return omega * omega * linv.inverse();
}

}  // namespace mvdc::analysis
