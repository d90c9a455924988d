// Rotations on SO(3) for the paths that turn the tool (layers/trajectory.h; docs/conventions.md,
// "Rotations"): the rotation vector's exp and log, and the angular velocity and acceleration of a
// rotation R0 Exp(theta(t)) whose rotation vector theta is not along one axis (a goal's turn).
// No allocation.
#pragma once

#include <Eigen/Geometry>

namespace mvdc {

/// exp of a rotation vector (rad): the rotation by |v| about v.
Eigen::Quaterniond rotation_exp(const Eigen::Vector3d& v);

/// log of a rotation: its rotation vector (rad), the shorter way (angle in [0, pi]: q and -q alike).
Eigen::Vector3d rotation_log(const Eigen::Quaterniond& q);

struct RotationRates {
  Eigen::Vector3d omega;  ///< rad/s, in R0's frame
  Eigen::Vector3d alpha;  ///< rad/s^2, in R0's frame
};

/// The angular velocity and acceleration of R(t) = R0 Exp(theta(t)) in R0's frame, from theta (rad)
/// and its first two time derivatives: omega = J_l(theta) theta', alpha = J_l theta'' + (d/dt J_l) theta'.
RotationRates rotation_rates(const Eigen::Vector3d& theta, const Eigen::Vector3d& dtheta,
                             const Eigen::Vector3d& ddtheta);

}  // namespace mvdc
