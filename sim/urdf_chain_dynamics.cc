#include "sim/urdf_chain.h"

namespace mvdc::sim {

JointVector UrdfChain::gravity_torque(const JointVector& q, const Eigen::Vector3d& g) const {
  std::vector<Eigen::Isometry3d> frames;
  joint_frames(q, frames);
  // G_j = -a_j . ((S_j - M_j o_j) x g) (revolute), -a_j . (M_j g) (prismatic), with the suffix sums
  // M_j = sum_{b >= j} m_b and S_j = sum_{b >= j} m_b c_b.
  JointVector G(dof());
  double M = 0.0;
  Eigen::Vector3d S = Eigen::Vector3d::Zero();
  for (int j = dof() - 1; j >= 0; --j) {
    const UrdfJoint& uj = joints_[static_cast<std::size_t>(j)];
    const Eigen::Isometry3d& f = frames[static_cast<std::size_t>(j)];
    M += uj.mass;
    S += uj.mass * (f * uj.com);
    const Eigen::Vector3d a = f.linear() * uj.axis;
    G[j] = uj.prismatic ? -a.dot(M * g) : -a.dot((S - M * f.translation()).cross(g));
  }
  return G;
}

Eigen::MatrixXd UrdfChain::mass_matrix(const JointVector& q) const {
  std::vector<Eigen::Isometry3d> frames;
  joint_frames(q, frames);
  const int n = dof();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd Jv(3, n), Jw(3, n);
  for (int b = 0; b < n; ++b) {
    const UrdfJoint& body = joints_[static_cast<std::size_t>(b)];
    const Eigen::Isometry3d& fb = frames[static_cast<std::size_t>(b)];
    const Eigen::Vector3d c = fb * body.com;
    Jv.setZero();
    Jw.setZero();
    for (int j = 0; j <= b; ++j) {
      const Eigen::Isometry3d& f = frames[static_cast<std::size_t>(j)];
      const Eigen::Vector3d a = f.linear() * joints_[static_cast<std::size_t>(j)].axis;
      if (joints_[static_cast<std::size_t>(j)].prismatic) {
        Jv.col(j) = a;
      } else {
        Jv.col(j) = a.cross(c - f.translation());
        Jw.col(j) = a;
      }
    }
    const Eigen::Matrix3d I = fb.linear() * body.inertia * fb.linear().transpose();
    M += body.mass * Jv.transpose() * Jv + Jw.transpose() * I * Jw;
  }
  return M;
}

}  // namespace mvdc::sim
