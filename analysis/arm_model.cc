#include "analysis/arm_model.h"

#include <Eigen/LU>

#include "framework/singularity.h"

namespace mvdc::analysis {

Eigen::VectorXd ArmModel::command_torque(const Eigen::VectorXd& q, const Eigen::VectorXd& dq,
                                         const AxisVector& F) const {
  return J.transpose() * F - Kj * q - Dj * dq;
}

Eigen::VectorXd ArmModel::acceleration(const Eigen::VectorXd& dq, const Eigen::VectorXd& tau) const {
  return M.partialPivLu().solve(tau - friction.asDiagonal() * dq);
}

Eigen::MatrixXd null_space_projector(const Eigen::MatrixXd& held_jacobian) {
  const Eigen::MatrixXd& j = held_jacobian;
  Eigen::MatrixXd jjt = j * j.transpose();
  jjt.diagonal().array() += kNullSpaceDamping * kNullSpaceDamping;  // framework/singularity.h
  return Eigen::MatrixXd::Identity(j.cols(), j.cols()) - j.transpose() * jjt.partialPivLu().solve(j);
}

}  // namespace mvdc::analysis
