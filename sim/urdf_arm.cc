#include "sim/urdf_arm.h"

#include <algorithm>
#include <cmath>
#include <type_traits>

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "framework/singularity.h"

namespace mvdc::sim {

namespace {

constexpr double kMinInertia = 1e-9;  // kg*m^2, smallest principal moment given to Bullet

void check_finite_params(const JointVector& v, int n, const char* what) {
  if (v.size() != n) {
    throw std::invalid_argument(std::string("UrdfArm: joint friction ") + what + " has " + std::to_string(v.size()) +
                                " entries, the arm has " + std::to_string(n) + " joints");
  }
  if (!v.allFinite()) throw std::invalid_argument(std::string("UrdfArm: joint friction ") + what + " is not finite");
}

void refresh_colliders(btMultiBody& mb) {
  btAlignedObjectArray<btQuaternion> world_to_local;
  btAlignedObjectArray<btVector3> local_origin;
  mb.updateCollisionObjectWorldTransforms(world_to_local, local_origin);
}

// The parameters checked (a chain, a tip radius > 0, friction of the chain's size); the world axis
// (0, 1, 2) of each task axis.
std::vector<int> checked_task_axes(const UrdfArmParams& params) {
  if (!params.chain) throw std::invalid_argument("UrdfArm: no URDF chain");
  if (!(params.tip_radius > 0.0) || !std::isfinite(params.tip_radius)) {
    throw std::invalid_argument("UrdfArm: tip_radius must be > 0, got " + std::to_string(params.tip_radius));
  }
  if (params.task_axes.empty() || params.task_axes.size() > 3) {
    throw std::invalid_argument("UrdfArm: task_axes must name 1 to 3 of x, y, z");
  }
  std::vector<int> axis_index;
  for (const std::string& a : params.task_axes) {
    const int k = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
    if (k < 0) throw std::invalid_argument("UrdfArm: unknown task axis '" + a + "' (valid: x, y, z)");
    if (std::find(axis_index.begin(), axis_index.end(), k) != axis_index.end()) {
      throw std::invalid_argument("UrdfArm: task axis '" + a + "' is given twice");
    }
    axis_index.push_back(k);
  }
  const int n = params.chain->dof();
  if (params.friction) {
    check_finite_params(params.friction->phi1, n, "phi1");
    check_finite_params(params.friction->phi2, n, "phi2");
    check_finite_params(params.friction->phi3, n, "phi3");
  }
  return axis_index;
}

// The principal COM frames of the bodies (Bullet link frames) in their joint frames, and their
// principal moments (kg*m^2, at least kMinInertia).
struct PrincipalFrames {
  std::vector<Eigen::Isometry3d> com;
  std::vector<Eigen::Vector3d> moments;
};
PrincipalFrames principal_frames(const UrdfChain& c) {
  const int n = c.dof();
  PrincipalFrames out;
  out.com.resize(static_cast<std::size_t>(n));
  out.moments.resize(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    const UrdfJoint& j = c.joints()[static_cast<std::size_t>(b)];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (j.inertia + j.inertia.transpose()));
    Eigen::Matrix3d R = eig.eigenvectors();
    if (R.determinant() < 0.0) R.col(2) = -R.col(2);
    Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
    f.linear() = R;
    f.translation() = j.com;
    out.com[static_cast<std::size_t>(b)] = f;
    out.moments[static_cast<std::size_t>(b)] = eig.eigenvalues().cwiseMax(kMinInertia);
  }
  return out;
}

// The chain as a fixed-base Bullet multibody at `base_position` (world, m), its links at their
// principal COM frames, configured for torque control.
std::unique_ptr<btMultiBody> make_multibody(const UrdfChain& c, const Eigen::Vector3d& base_position,
                                            const PrincipalFrames& frames) {
  const int n = c.dof();
  auto mb = std::make_unique<btMultiBody>(n, 1.0, btVector3(0.1, 0.1, 0.1), /*fixedBase=*/true, /*canSleep=*/false);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = base_position;
  btTransform bt_base;
  bt_base.setIdentity();
  bt_base.setOrigin(to_bt(base_position));
  mb->setBaseWorldTransform(bt_base);

  std::vector<Eigen::Isometry3d> frames0;
  c.joint_frames(JointVector::Zero(n), frames0);
  Eigen::Isometry3d parent = base;
  for (int b = 0; b < n; ++b) {
    const UrdfJoint& j = c.joints()[static_cast<std::size_t>(b)];
    const Eigen::Isometry3d J = base * frames0[static_cast<std::size_t>(b)];
    const Eigen::Isometry3d C = J * frames.com[static_cast<std::size_t>(b)];
    const Eigen::Quaterniond rot(C.linear().transpose() * parent.linear());  // parent -> this
    const btQuaternion bt_rot(rot.x(), rot.y(), rot.z(), rot.w());
    const Eigen::Vector3d e = parent.linear().transpose() * (J.translation() - parent.translation());
    const Eigen::Vector3d d = C.linear().transpose() * (C.translation() - J.translation());
    const Eigen::Vector3d axis = frames.com[static_cast<std::size_t>(b)].linear().transpose() * j.axis;
    const Eigen::Vector3d& I = frames.moments[static_cast<std::size_t>(b)];
    const btVector3 inertia(I[0], I[1], I[2]);
    if (j.prismatic) {
      mb->setupPrismatic(b, j.mass, inertia, b - 1, bt_rot, to_bt(axis), to_bt(e), to_bt(d), true);
    } else {
      mb->setupRevolute(b, j.mass, inertia, b - 1, bt_rot, to_bt(axis), to_bt(e), to_bt(d), true);
    }
    parent = C;
  }
  mb->finalizeMultiDof();
  configure_for_control(*mb);
  return mb;
}

}  // namespace

// --- UrdfArm ----------------------------------------------------------------------------------

UrdfArm::UrdfArm(World& world, UrdfArmParams params)
    : world_(world), params_(std::move(params)), axis_index_(checked_task_axes(params_)) {
  const UrdfChain& c = *params_.chain;
  const int n = c.dof();
  tau_.setZero(n);
  applied_.setZero(n);
  const int axes = task_axes();
  ws_.chain = c.workspace();
  ws_.Jt.setZero(axes, n);
  ws_.Minv_Jt.setZero(n, axes);
  ws_.J_Minv_Jt.setZero(axes, axes);
  ws_.llt = Eigen::LLT<Eigen::MatrixXd>(n);

  PrincipalFrames frames = principal_frames(c);
  mb_ = make_multibody(c, params_.base_position, frames);
  com_frames_ = std::move(frames.com);
  world_.bullet().addMultiBody(mb_.get());
  if (params_.joint_limits) add_joint_limits();
  add_tip();
  world_.add_participant(this);
}

void UrdfArm::add_joint_limits() {
  const UrdfChain& c = *params_.chain;
  for (int b = 0; b < c.dof(); ++b) {
    const UrdfJoint& j = c.joints()[static_cast<std::size_t>(b)];
    if (j.continuous || !(j.upper > j.lower)) continue;
    limits_.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(mb_.get(), b, j.lower, j.upper));
    world_.bullet().addMultiBodyConstraint(limits_.back().get());
  }
}

void UrdfArm::add_tip() {
  const UrdfChain& c = *params_.chain;
  const int n = c.dof();
  // tip sphere centred on the tool point, a compound child of the last body
  const Eigen::Vector3d tool_in_last = c.tool_link_in_last() * params_.tool_offset;
  const Eigen::Vector3d tool_local = com_frames_.back().inverse() * tool_in_last;
  sphere_ = std::make_unique<btSphereShape>(params_.tip_radius);
  tip_shape_ = std::make_unique<btCompoundShape>();
  btTransform child;
  child.setIdentity();
  child.setOrigin(to_bt(tool_local));
  tip_shape_->addChildShape(child, sphere_.get());
  tip_ = std::make_unique<btMultiBodyLinkCollider>(mb_.get(), n - 1);
  tip_->setCollisionShape(tip_shape_.get());
  tip_->setActivationState(DISABLE_DEACTIVATION);
  mb_->getLink(n - 1).m_collider = tip_.get();
  refresh_colliders(*mb_);
  world_.bullet().addCollisionObject(tip_.get(), btBroadphaseProxy::DefaultFilter, btBroadphaseProxy::AllFilter);
}

UrdfArm::~UrdfArm() {
  world_.remove_participant(this);
  world_.bullet().removeCollisionObject(tip_.get());
  mb_->getLink(dof() - 1).m_collider = nullptr;
  for (auto& l : limits_) world_.bullet().removeMultiBodyConstraint(l.get());
  world_.bullet().removeMultiBody(mb_.get());
}

JointVector UrdfArm::joint_positions() const {
  JointVector q(dof());
  for (int i = 0; i < dof(); ++i) q[i] = mb_->getJointPos(i);
  return q;
}

JointVector UrdfArm::joint_velocities() const {
  JointVector dq(dof());
  for (int i = 0; i < dof(); ++i) dq[i] = mb_->getJointVel(i);
  return dq;
}

void UrdfArm::set_joint_state(const JointVector& q, const JointVector& dq) {
  if (q.size() != dof() || dq.size() != dof()) {
    throw std::invalid_argument("UrdfArm: the joint state has " + std::to_string(q.size()) + "/" +
                                std::to_string(dq.size()) + " entries, the arm has " + std::to_string(dof()) +
                                " joints");
  }
  for (int i = 0; i < dof(); ++i) {
    mb_->setJointPos(i, q[i]);
    mb_->setJointVel(i, dq[i]);
  }
  refresh_colliders(*mb_);
  world_.bullet().updateSingleAabb(tip_.get());
}

void UrdfArm::apply_joint_torques(const JointVector& tau) {
  if (tau.size() != dof()) {
    throw std::invalid_argument("UrdfArm: tau has " + std::to_string(tau.size()) + " entries, the arm has " +
                                std::to_string(dof()) + " joints");
  }
  tau_ = tau;
}

JointVector UrdfArm::gravity_torque() const {
  return chain().gravity_torque(joint_positions(), world_.gravity(), ws_.chain);
}

void UrdfArm::before_physics_step(double h) {
  (void)h;
  JointVector total = tau_;
  if (params_.gravity_compensation) total += gravity_torque();
  bool saturated = false;
  if (params_.torque_limits) {
    for (int i = 0; i < dof(); ++i) {
      const double limit = chain().joints()[static_cast<std::size_t>(i)].effort;
      if (limit > 0.0 && std::abs(total[i]) > limit) {
        total[i] = std::clamp(total[i], -limit, limit);
        saturated = true;
      }
    }
  }
  if (saturated) ++saturated_steps_;
  applied_ = total;
  if (params_.friction) total -= params_.friction->torque(joint_velocities());
  for (int i = 0; i < dof(); ++i) mb_->addJointTorque(i, total[i]);
}

Eigen::Isometry3d UrdfArm::tool_link_pose_world(const JointVector& q) const {
  Eigen::Isometry3d t = chain().tool_link_pose(q);
  t.translation() += params_.base_position;
  return t;
}

Eigen::Vector3d UrdfArm::tool_point_world(const JointVector& q) const {
  return tool_link_pose_world(q) * params_.tool_offset;
}

Eigen::Vector3d UrdfArm::tool_point_world() const { return tool_point_world(joint_positions()); }

void UrdfArm::tool_link_motion(Eigen::Isometry3d& pose, Eigen::Vector3d& velocity,
                               Eigen::Vector3d& angular_velocity) const {
  const JointVector q = joint_positions();
  const JointVector dq = joint_velocities();
  const Eigen::Isometry3d base_pose = chain().tool_link_pose(q);  // base-link frame
  const auto J = chain().jacobian(q, base_pose.translation(), ws_.chain);
  pose = base_pose;
  pose.translation() += params_.base_position;
  velocity.noalias() = J.topRows<3>() * dq;
  angular_velocity.noalias() = J.bottomRows<3>() * dq;
}

void UrdfArm::tool_frame_world(Eigen::Matrix3d& rotation, Eigen::Vector3d& angular_velocity) const {
  Eigen::Isometry3d pose;
  Eigen::Vector3d velocity;
  tool_link_motion(pose, velocity, angular_velocity);
  rotation = pose.linear();
}

PointJacobian UrdfArm::tool_jacobian_world() const {
  const JointVector q = joint_positions();
  const Eigen::Vector3d p = chain().tool_link_pose(q) * params_.tool_offset;
  return chain().jacobian(q, p, ws_.chain).topRows<3>();
}

void UrdfArm::fill_state(RobotState& state) const {
  const int n = dof();
  const int axes = task_axes();
  state.resize(axes, n);
  state.q = joint_positions();
  state.dq = joint_velocities();
  const Eigen::Isometry3d pose = chain().tool_link_pose(state.q);
  const Eigen::Vector3d p = pose * params_.tool_offset;  // base-link frame
  const auto J6 = chain().jacobian(state.q, p, ws_.chain);
  for (int k = 0; k < axes; ++k) {
    const int a = axis_index_[static_cast<std::size_t>(k)];
    state.x[k] = p[a] + params_.base_position[a];
    state.J.row(k) = J6.row(a);
  }
  state.dx.noalias() = state.J * state.dq;
  state.has_orientation = true;
  state.orientation = Eigen::Quaterniond(pose.linear()).normalized();
  state.J_angular = J6.bottomRows<3>();
  state.angular_velocity = state.J_angular * state.dq;
  // Lambda = (J M^-1 J^T)^-1 on the task axes, kg (the chain's own mass matrix at q), damped near a
  // singular pose (framework/singularity.h: an effective mass capped at 1 / kTaskInertiaThreshold).
  // In the preallocated workspace: the same operations as
  // damped_spd_inverse(MatrixXd(Jt * M.llt().solve(Jt.transpose()))), without a heap temporary.
  const Eigen::MatrixXd& M = chain().mass_matrix(state.q, ws_.chain);
  const Eigen::MatrixXd& Jt = ws_.Jt = state.J;
  ws_.llt.compute(M);
  // M^-1 J^T in the type the one expression evaluated it into: the product then sums in its order
  static_assert(std::is_same_v<decltype(ws_.Minv_Jt), decltype(ws_.llt.solve(Jt.transpose()))::PlainObject>);
  ws_.Minv_Jt = ws_.llt.solve(Jt.transpose());
  ws_.J_Minv_Jt.noalias() = Jt * ws_.Minv_Jt;
  // the damped inverse of a fixed-capacity copy (its eigen-solver and LU allocate nothing; the
  // same bits as of the MatrixXd: tests/framework/singularity_test.cc)
  const AxisMatrix A = ws_.J_Minv_Jt;
  state.task_inertia = damped_spd_inverse(A, kTaskInertiaThreshold);
  state.has_task_inertia = state.task_inertia.allFinite();
}

AxisVector UrdfArm::task_force(const Eigen::Vector3d& f_world) const {
  AxisVector f(task_axes());
  for (int k = 0; k < task_axes(); ++k) f[k] = f_world[axis_index_[static_cast<std::size_t>(k)]];
  return f;
}

Eigen::Isometry3d UrdfArm::bullet_link_pose(int body) const {
  const btVector3 o = mb_->localPosToWorld(body, btVector3(0, 0, 0));
  const btMatrix3x3 R = mb_->localFrameToWorld(body, btMatrix3x3::getIdentity());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int k = 0; k < 3; ++k) t.linear()(r, k) = R[r][k];
  t.translation() = to_eigen(o);
  return t;
}

}  // namespace mvdc::sim
