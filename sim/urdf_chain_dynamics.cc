#include <type_traits>

#include "sim/urdf_chain.h"

namespace mvdc::sim {

// mass_matrix() evaluates Jw^T I into the plain type Eigen gives that product, so that the next
// product runs the same kernel as the one-expression form had (bitwise the same M).
static_assert(
    std::is_same_v<decltype(UrdfChainWorkspace::JwT_I), decltype(std::declval<Eigen::MatrixXd&>().transpose() *
                                                                 std::declval<const Eigen::Matrix3d&>())::PlainObject>);

UrdfChainWorkspace UrdfChain::workspace() const {
  const int n = dof();
  UrdfChainWorkspace ws;
  ws.frames.resize(joints_.size());
  ws.M.setZero(n, n);
  ws.Jv.setZero(3, n);
  ws.Jw.setZero(3, n);
  ws.JwT_I.setZero(n, 3);
  ws.body.setZero(n, n);
  return ws;
}

JointVector UrdfChain::gravity_torque(const JointVector& q, const Eigen::Vector3d& g) const {
  UrdfChainWorkspace ws = workspace();
  return gravity_torque(q, g, ws);
}

JointVector UrdfChain::gravity_torque(const JointVector& q, const Eigen::Vector3d& g, UrdfChainWorkspace& ws) const {
  std::vector<Eigen::Isometry3d>& frames = ws.frames;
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
  UrdfChainWorkspace ws = workspace();
  return mass_matrix(q, ws);
}

const Eigen::MatrixXd& UrdfChain::mass_matrix(const JointVector& q, UrdfChainWorkspace& ws) const {
  std::vector<Eigen::Isometry3d>& frames = ws.frames;
  joint_frames(q, frames);
  const int n = dof();
  Eigen::MatrixXd& M = ws.M;
  M.setZero(n, n);
  Eigen::MatrixXd &Jv = ws.Jv, &Jw = ws.Jw;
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
    // M += m Jv^T Jv + Jw^T I Jw, in the steps Eigen takes for that expression: the sum into a
    // temporary (the first product assigned, the second added), then added to M
    ws.body.noalias() = body.mass * Jv.transpose() * Jv;
    ws.JwT_I.noalias() = Jw.transpose() * I;
    ws.body.noalias() += ws.JwT_I * Jw;
    M += ws.body;
  }
  return M;
}

}  // namespace mvdc::sim
