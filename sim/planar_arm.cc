#include "sim/planar_arm.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

#include "framework/singularity.h"

namespace mvdc::sim {

namespace {

void require_positive(double v, const char* name) {
  if (!(v > 0.0) || !std::isfinite(v)) {
    throw std::invalid_argument(std::string("PlanarArm: ") + name + " must be > 0, got " + std::to_string(v));
  }
}

void require_size(const JointVector& v, int n, const char* what) {
  if (v.size() != n) {
    throw std::invalid_argument(std::string("PlanarArm: ") + what + " has " + std::to_string(v.size()) +
                                " entries, expected " + std::to_string(n));
  }
}

void refresh_colliders(btMultiBody& mb) {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  mb.updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

}  // namespace

PlanarArm::PlanarArm(World& world, const PlanarArmParams& params) : world_(world), params_(params) {
  require_positive(params_.l1, "l1");
  require_positive(params_.l2, "l2");
  require_positive(params_.m1, "m1");
  require_positive(params_.m2, "m2");
  require_positive(params_.tip_radius, "tip_radius");
  tau_.setZero(2);

  const double l1 = params_.l1, l2 = params_.l2, m1 = params_.m1, m2 = params_.m2;
  // Fixed base: its mass and inertia do not enter the dynamics.
  mb_ = std::make_unique<btMultiBody>(2, 1.0, btVector3(0.1, 0.1, 0.1), /*fixedBase=*/true, /*canSleep=*/false);
  btTransform base;
  base.setIdentity();
  base.setOrigin(to_bt(params_.base_position));
  mb_->setBaseWorldTransform(base);
  // Link frames are COM frames; each rod lies along its local x. Inertia about the COM: m l^2/12
  // about y and z (the x entry is never excited in planar motion).
  const btVector3 axis(0.0, 1.0, 0.0);
  mb_->setupRevolute(0, m1, btVector3(1e-9, m1 * l1 * l1 / 12.0, m1 * l1 * l1 / 12.0), -1, btQuaternion::getIdentity(),
                     axis, btVector3(0, 0, 0), btVector3(l1 / 2.0, 0, 0), true);
  mb_->setupRevolute(1, m2, btVector3(1e-9, m2 * l2 * l2 / 12.0, m2 * l2 * l2 / 12.0), 0, btQuaternion::getIdentity(),
                     axis, btVector3(l1 / 2.0, 0, 0), btVector3(l2 / 2.0, 0, 0), true);
  mb_->finalizeMultiDof();
  configure_for_control(*mb_);
  world_.bullet().addMultiBody(mb_.get());

  // Tip sphere centred on the tool point (link-2 COM frame + l2/2 along x). A compound child keeps
  // the link's mass properties unchanged.
  sphere_ = std::make_unique<btSphereShape>(params_.tip_radius);
  tip_shape_ = std::make_unique<btCompoundShape>();
  btTransform child;
  child.setIdentity();
  child.setOrigin(btVector3(l2 / 2.0, 0, 0));
  tip_shape_->addChildShape(child, sphere_.get());
  tip_ = std::make_unique<btMultiBodyLinkCollider>(mb_.get(), 1);
  tip_->setCollisionShape(tip_shape_.get());
  tip_->setActivationState(DISABLE_DEACTIVATION);
  mb_->getLink(1).m_collider = tip_.get();
  refresh_colliders(*mb_);
  world_.bullet().addCollisionObject(tip_.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);

  world_.add_participant(this);
}

PlanarArm::~PlanarArm() {
  world_.remove_participant(this);
  world_.bullet().removeCollisionObject(tip_.get());
  mb_->getLink(1).m_collider = nullptr;
  world_.bullet().removeMultiBody(mb_.get());
}

JointVector PlanarArm::joint_positions() const {
  JointVector q(2);
  q << mb_->getJointPos(0), mb_->getJointPos(1);
  return q;
}

JointVector PlanarArm::joint_velocities() const {
  JointVector dq(2);
  dq << mb_->getJointVel(0), mb_->getJointVel(1);
  return dq;
}

void PlanarArm::set_joint_state(const JointVector& q, const JointVector& dq) {
  require_size(q, 2, "q");
  require_size(dq, 2, "dq");
  for (int i = 0; i < 2; ++i) {
    mb_->setJointPos(i, q[i]);
    mb_->setJointVel(i, dq[i]);
  }
  refresh_colliders(*mb_);
  world_.bullet().updateSingleAabb(tip_.get());
}

JointVector PlanarArm::inverse_kinematics(const AxisVector& x) const {
  if (x.size() != 2) {
    throw std::invalid_argument("the planar arm's inverse kinematics expects (x, z), got " + std::to_string(x.size()) +
                                " entries");
  }
  const Eigen::Vector2d q = inverse_kinematics(Eigen::Vector2d(x[0], x[1]), Elbow::kDown);
  JointVector out(2);
  out << q[0], q[1];
  return out;
}

void PlanarArm::apply_joint_torques(const JointVector& tau) {
  require_size(tau, 2, "tau");
  tau_ = tau;
}

JointVector PlanarArm::gravity_torque() const {
  const Eigen::Vector2d g = gravity_torque(Eigen::Vector2d(mb_->getJointPos(0), mb_->getJointPos(1)), world_.gravity());
  JointVector out(2);
  out << g[0], g[1];
  return out;
}

void PlanarArm::fill_state(RobotState& state) const {
  state.resize(2, 2);
  state.q = joint_positions();
  state.dq = joint_velocities();
  const Eigen::Vector3d p = tool_point_world();
  state.x << p.x(), p.z();
  const Eigen::Matrix2d J = jacobian(Eigen::Vector2d(state.q[0], state.q[1]));
  state.J = J;
  state.dx = J * Eigen::Vector2d(state.dq[0], state.dq[1]);
  state.has_orientation = false;
  // Lambda = (J M^-1 J^T)^-1, kg (x, z): the arm's inertia as felt at the tool point, damped near a
  // singular pose (framework/singularity.h: an effective mass capped at 1 / kTaskInertiaThreshold)
  const Eigen::Matrix2d M = mass_matrix(params_, state.q[1]);
  const Eigen::Matrix2d A = J * M.inverse() * J.transpose();
  state.task_inertia = damped_spd_inverse(A, kTaskInertiaThreshold);
  state.has_task_inertia = state.task_inertia.allFinite();
}

Eigen::Vector3d PlanarArm::tool_point_world() const {
  // From Bullet's link frames, i.e. where the physics has the tool.
  return to_eigen(mb_->localPosToWorld(1, btVector3(params_.l2 / 2.0, 0, 0)));
}

PointJacobian PlanarArm::tool_jacobian_world() const {
  const Eigen::Matrix2d J = jacobian(Eigen::Vector2d(mb_->getJointPos(0), mb_->getJointPos(1)));
  PointJacobian J3 = PointJacobian::Zero(3, 2);
  J3.row(0) = J.row(0);
  J3.row(2) = J.row(1);
  return J3;
}

AxisVector PlanarArm::task_force(const Eigen::Vector3d& f_world) const {
  AxisVector f(2);
  f << f_world.x(), f_world.z();
  return f;
}

void PlanarArm::before_physics_step(double h) {
  (void)h;
  JointVector tau = tau_;
  if (params_.gravity_compensation) tau += gravity_torque();
  for (int i = 0; i < 2; ++i) mb_->addJointTorque(i, tau[i]);
}

Eigen::Matrix2d PlanarArm::mass_matrix(const PlanarArmParams& params, double q2) {
  const double l1 = params.l1, a1 = params.l1 / 2.0, a2 = params.l2 / 2.0;
  const double I1 = params.m1 * params.l1 * params.l1 / 12.0, I2 = params.m2 * params.l2 * params.l2 / 12.0;
  Eigen::Matrix2d M;
  M(0, 0) = I1 + params.m1 * a1 * a1 + I2 + params.m2 * (l1 * l1 + a2 * a2 + 2.0 * l1 * a2 * std::cos(q2));
  M(0, 1) = M(1, 0) = I2 + params.m2 * (a2 * a2 + l1 * a2 * std::cos(q2));
  M(1, 1) = I2 + params.m2 * a2 * a2;
  return M;
}

Eigen::Vector2d PlanarArm::forward_kinematics(const Eigen::Vector2d& q) const { return forward_kinematics(params_, q); }

Eigen::Vector2d PlanarArm::forward_kinematics(const PlanarArmParams& params, const Eigen::Vector2d& q) {
  const double l1 = params.l1, l2 = params.l2;
  const double q12 = q[0] + q[1];
  return {params.base_position.x() + l1 * std::cos(q[0]) + l2 * std::cos(q12),
          params.base_position.z() - (l1 * std::sin(q[0]) + l2 * std::sin(q12))};
}

Eigen::Matrix2d PlanarArm::jacobian(const Eigen::Vector2d& q) const {
  const double l1 = params_.l1, l2 = params_.l2;
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Eigen::Matrix2d J;
  J << -l1 * s1 - l2 * s12, -l2 * s12, -l1 * c1 - l2 * c12, -l2 * c12;
  return J;
}

Eigen::Vector2d PlanarArm::gravity_torque(const Eigen::Vector2d& q, const Eigen::Vector3d& g) const {
  // G = -sum_i m_i J_ci^T g with the COM Jacobians of the two links (x and z rows; the y row is 0).
  const double l1 = params_.l1, a1 = params_.l1 / 2.0, a2 = params_.l2 / 2.0;
  const double s1 = std::sin(q[0]), c1 = std::cos(q[0]);
  const double s12 = std::sin(q[0] + q[1]), c12 = std::cos(q[0] + q[1]);
  Eigen::Matrix2d Jc1, Jc2;  // rows: x, z
  Jc1 << -a1 * s1, 0.0, -a1 * c1, 0.0;
  Jc2 << -l1 * s1 - a2 * s12, -a2 * s12, -l1 * c1 - a2 * c12, -a2 * c12;
  const Eigen::Vector2d gxz(g.x(), g.z());
  return -(params_.m1 * Jc1.transpose() * gxz + params_.m2 * Jc2.transpose() * gxz);
}

Eigen::Vector2d PlanarArm::inverse_kinematics(const Eigen::Vector2d& x, Elbow elbow) const {
  return inverse_kinematics(params_, x, elbow);
}

Eigen::Vector2d PlanarArm::inverse_kinematics(const PlanarArmParams& params, const Eigen::Vector2d& x, Elbow elbow) {
  const double l1 = params.l1, l2 = params.l2;
  // In the plane coordinates (u, w) = (x - bx, -(z - bz)) the arm is the textbook 2-link arm.
  const double u = x[0] - params.base_position.x();
  const double w = -(x[1] - params.base_position.z());
  const double c2 = (u * u + w * w - l1 * l1 - l2 * l2) / (2.0 * l1 * l2);
  if (!(c2 >= -1.0 - 1e-12 && c2 <= 1.0 + 1e-12)) {
    std::ostringstream message;
    message << "(x, z) = (" << x[0] << ", " << x[1] << ") m is out of reach: it is " << std::hypot(u, w)
            << " m from the base at (" << params.base_position.x() << ", " << params.base_position.z()
            << "), the arm reaches from " << std::abs(l1 - l2) << " to " << l1 + l2 << " m";
    throw std::invalid_argument(message.str());
  }
  const double q2_abs = std::acos(std::clamp(c2, -1.0, 1.0));
  const double q2 = elbow == Elbow::kDown ? -q2_abs : q2_abs;
  const double q1 = std::atan2(w, u) - std::atan2(l2 * std::sin(q2), l1 + l2 * std::cos(q2));
  return {q1, q2};
}

}  // namespace mvdc::sim
