// Singularity robustness (docs/reliability.md, "Singular poses"): the damped inverse of the task
// inertia, the null-space projector's damping, and the manipulability of the task Jacobian.
#pragma once

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>

#include "framework/types.h"

namespace mvdc {

/// Task inertia Lambda = (J M^-1 J^T)^-1: an eigenvalue s of A = J M^-1 J^T (1/kg, the inverse of
/// the effective mass along its eigenvector) below this is damped. 1e-3 1/kg is an effective mass
/// of 1000 kg, some hundred times what the planar arm or the Panda weigh anywhere but within a few
/// degrees of a stretched or folded pose.
inline constexpr double kTaskInertiaThreshold = 1e-3;

/// The null-space projector's damped pseudo-inverse J^+ = J^T (J J^T + lambda^2 I)^-1 (layers/
/// impedance): lambda, m. N^T = I - J^T (J J^T + lambda^2 I)^-1 J has its eigenvalues in (0, 1]
/// for any lambda > 0, so the posture torque through it never exceeds the posture term itself at
/// any pose; lambda only keeps the solve defined at an exact singularity and drops a direction
/// whose singular value is below about lambda from the projection.
inline constexpr double kNullSpaceDamping = 1e-6;

/// The inverse of a symmetric positive semi-definite A (n <= 6), damped near singularity: when
/// every eigenvalue is at least `threshold` it is A.inverse(), bit for bit (the undamped result);
/// otherwise V diag(g(s_i)) V^T over A's eigen-decomposition with g(s) = 1/s for s >= threshold and
/// g(s) = s / threshold^2 below: the damped least-squares inverse s / (s^2 + lambda^2) with the
/// damping ramped in as lambda^2 = (1 - (s / threshold)^2) threshold^2 (Chiaverini), continuous at
/// the threshold, 0 at s = 0 and never above 1 / threshold. Allocation-free for fixed-capacity types.
template <class Matrix>
Matrix damped_spd_inverse(const Matrix& a, double threshold) {
  Eigen::SelfAdjointEigenSolver<Matrix> eigen(a);
  if (eigen.info() != Eigen::Success) return Matrix::Constant(a.rows(), a.cols(), std::nan(""));
  const auto& s = eigen.eigenvalues();  // ascending
  if (s.size() == 0 || s[0] >= threshold) return a.inverse();
  Matrix v = eigen.eigenvectors();
  const Matrix vt = v.transpose();
  for (Eigen::Index i = 0; i < s.size(); ++i) {
    const double g = s[i] >= threshold ? 1.0 / s[i] : std::max(s[i], 0.0) / (threshold * threshold);
    v.col(i) *= g;
  }
  return v * vt;
}

/// Manipulability w = sqrt(det(J J^T)) of a task Jacobian (axes x joints, axes <= 6), in the
/// axes' units (m^n for n translational axes): the volume of the velocity ellipsoid of unit joint
/// speeds, 0 at a singular pose. Invariant under a rotation of the task axes. Allocation-free.
inline double manipulability(const TaskJacobian& j) {
  AxisMatrix jjt(j.rows(), j.rows());
  jjt.noalias() = j * j.transpose();
  return std::sqrt(std::max(jjt.determinant(), 0.0));
}

}  // namespace mvdc
