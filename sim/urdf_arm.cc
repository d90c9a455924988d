#include "sim/urdf_arm.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <BulletDynamics/Featherstone/btMultiBodyJointLimitConstraint.h>
#include <Eigen/Eigenvalues>
#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

namespace mvdc::sim {

namespace {

constexpr double kMinMass = 1e-6;     // kg, for bodies without any <inertial>
constexpr double kMinInertia = 1e-9;  // kg*m^2, smallest principal moment given to Bullet

// urdfdom reports parse errors through console_bridge: collect them for the exception text.
class CaptureHandler final : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename, int line) override {
    (void)filename;
    (void)line;
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    if (!messages.empty()) messages += "; ";
    messages += text;
  }
  std::string messages;
};

Eigen::Isometry3d to_isometry(const urdf::Pose& p) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  t.translation() = Eigen::Vector3d(p.position.x, p.position.y, p.position.z);
  t.linear() = Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
  return t;
}

const char* type_name(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE: return "revolute";
    case urdf::Joint::CONTINUOUS: return "continuous";
    case urdf::Joint::PRISMATIC: return "prismatic";
    case urdf::Joint::FLOATING: return "floating";
    case urdf::Joint::PLANAR: return "planar";
    case urdf::Joint::FIXED: return "fixed";
    default: return "unknown";
  }
}

bool is_moving(int type) {
  return type == urdf::Joint::REVOLUTE || type == urdf::Joint::CONTINUOUS || type == urdf::Joint::PRISMATIC;
}

std::string join(const std::vector<std::string>& names, const char* sep) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? sep : "") + names[i];
  return out;
}

// Motion of a joint at position q (in its own frame).
Eigen::Isometry3d joint_motion(const UrdfJoint& j, double q) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (j.prismatic) m.translation() = q * j.axis;
  else m.linear() = Eigen::AngleAxisd(q, j.axis).toRotationMatrix();
  return m;
}

// Mass properties accumulated about a body frame's origin.
struct MassSum {
  double m = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();   // sum m c
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the origin
  void add(double mass, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_com) {
    m += mass;
    first += mass * c;
    inertia += I_com + mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
};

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

}  // namespace

// --- JointFriction ----------------------------------------------------------------------------

JointFriction JointFriction::panda() {
  // Gaz, Cognetti, Oliva, Robuffo Giordano, De Luca, RA-L 2019, Table I.
  JointFriction f;
  f.phi1.resize(7);
  f.phi2.resize(7);
  f.phi3.resize(7);
  f.phi1 << 0.54615, 0.87224, 0.64068, 1.2794, 0.83904, 0.30301, 0.56489;
  f.phi2 << 5.1181, 9.0657, 10.136, 5.5903, 8.3469, 17.133, 10.336;
  f.phi3 << 0.039533, 0.025882, -0.04607, 0.036194, 0.026226, -0.021047, 0.0035526;
  return f;
}

JointVector JointFriction::torque(const JointVector& dq) const {
  JointVector t(dq.size());
  for (int j = 0; j < dq.size(); ++j) {
    t[j] = phi1[j] / (1.0 + std::exp(-phi2[j] * (dq[j] + phi3[j]))) - phi1[j] / (1.0 + std::exp(-phi2[j] * phi3[j]));
  }
  return t;
}

// --- UrdfChain --------------------------------------------------------------------------------

std::shared_ptr<const UrdfChain> UrdfChain::load(const std::string& urdf_path, const std::string& tool_link,
                                                 const std::string& base_link) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(urdf_path, ec)) throw UrdfError(UrdfError::Kind::kFile, "URDF file '" + urdf_path + "' does not exist");
  if (fs::is_directory(urdf_path, ec)) throw UrdfError(UrdfError::Kind::kFile, "URDF file '" + urdf_path + "' is a directory");

  CaptureHandler capture;
  console_bridge::useOutputHandler(&capture);
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDFFile(urdf_path);
  } catch (const std::exception& e) {
    capture.messages += (capture.messages.empty() ? "" : "; ") + std::string(e.what());
  }
  console_bridge::restorePreviousOutputHandler();
  if (!model) {
    throw UrdfError(UrdfError::Kind::kFile, "URDF file '" + urdf_path + "' could not be parsed" +
                    (capture.messages.empty() ? std::string() : ": " + capture.messages));
  }

  std::shared_ptr<UrdfChain> chain(new UrdfChain());
  chain->path_ = urdf_path;
  chain->robot_name_ = model->getName();
  std::vector<urdf::LinkSharedPtr> links;
  model->getLinks(links);
  for (const auto& l : links) chain->link_names_.push_back(l->name);
  std::sort(chain->link_names_.begin(), chain->link_names_.end());
  auto unknown_link = [&](const char* key, const std::string& name) {
    return UrdfError(std::string(key) == "base_link" ? UrdfError::Kind::kBaseLink : UrdfError::Kind::kToolLink, std::string(key) + " '" + name + "' is not a link of '" + urdf_path + "'; links: " +
                     join(chain->link_names_, ", "));
  };

  urdf::LinkConstSharedPtr root = model->getRoot();
  urdf::LinkConstSharedPtr base = base_link.empty() ? root : model->getLink(base_link);
  if (!base) throw unknown_link("base_link", base_link);
  if (tool_link.empty()) throw UrdfError(UrdfError::Kind::kToolLink, "no tool_link given for '" + urdf_path + "'");
  urdf::LinkConstSharedPtr tool = model->getLink(tool_link);
  if (!tool) throw unknown_link("tool_link", tool_link);
  chain->base_link_ = base->name;
  chain->tool_link_ = tool->name;

  // the path tool -> base through the parent joints
  std::vector<urdf::JointConstSharedPtr> path;
  std::vector<std::string> up{tool->name};
  for (urdf::LinkConstSharedPtr l = tool; l != base;) {
    urdf::LinkConstSharedPtr parent = l->getParent();
    if (!parent) {
      std::reverse(up.begin(), up.end());
      throw UrdfError(UrdfError::Kind::kToolLink, "the chain from base_link '" + base->name + "' does not reach tool_link '" + tool->name + "' in '" +
                      urdf_path + "': '" + tool->name + "' is not below '" + base->name + "' (its chain from the root is " +
                      join(up, " -> ") + ")");
    }
    path.push_back(l->parent_joint);
    up.push_back(parent->name);
    l = parent;
  }
  std::reverse(path.begin(), path.end());
  std::set<std::string> on_path;
  for (const auto& j : path) {
    on_path.insert(j->name);
    if (!is_moving(j->type) && j->type != urdf::Joint::FIXED) {
      throw UrdfError(UrdfError::Kind::kJoint, "joint '" + j->name + "' (" + j->parent_link_name + " -> " + j->child_link_name + ") in '" +
                      urdf_path + "' is of type " + type_name(j->type) +
                      ", which is not supported (supported: revolute, continuous, prismatic, fixed)");
    }
    if (j->mimic && is_moving(j->type)) {
      throw UrdfError(UrdfError::Kind::kJoint, "joint '" + j->name + "' in '" + urdf_path + "' is a mimic joint, which is not supported on the chain to the tool link");
    }
  }

  // the degrees of freedom and the fixed transforms between them
  Eigen::Isometry3d acc = Eigen::Isometry3d::Identity();
  for (const auto& j : path) {
    acc = acc * to_isometry(j->parent_to_joint_origin_transform);
    if (!is_moving(j->type)) continue;
    UrdfJoint uj;
    uj.name = j->name;
    uj.child_link = j->child_link_name;
    uj.prismatic = j->type == urdf::Joint::PRISMATIC;
    uj.continuous = j->type == urdf::Joint::CONTINUOUS;
    uj.origin = acc;
    const Eigen::Vector3d axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 1e-12)) throw UrdfError(UrdfError::Kind::kJoint, "joint '" + j->name + "' in '" + urdf_path + "' has a zero axis");
    uj.axis = axis.normalized();
    if (j->limits) {
      uj.lower = j->limits->lower;
      uj.upper = j->limits->upper;
      uj.effort = std::max(0.0, j->limits->effort);
      uj.velocity = j->limits->velocity;
    }
    if (!uj.continuous && j->limits && !(uj.upper >= uj.lower)) {
      throw UrdfError(UrdfError::Kind::kJoint, "joint '" + j->name + "' in '" + urdf_path + "' has lower limit " + std::to_string(uj.lower) +
                      " above its upper limit " + std::to_string(uj.upper));
    }
    if (uj.continuous || !j->limits) uj.lower = uj.upper = 0.0;
    chain->joints_.push_back(uj);
    acc = Eigen::Isometry3d::Identity();
  }
  if (chain->joints_.empty()) {
    throw UrdfError(UrdfError::Kind::kToolLink, "the chain from base_link '" + base->name + "' to tool_link '" + tool->name + "' in '" + urdf_path +
                    "' has no revolute, continuous or prismatic joint");
  }
  if (chain->dof() > kMaxJoints) {
    throw UrdfError(UrdfError::Kind::kJoint, "the chain to tool_link '" + tool->name + "' in '" + urdf_path + "' has " +
                    std::to_string(chain->dof()) + " joints; at most " + std::to_string(kMaxJoints) + " are supported");
  }
  chain->tool_in_last_ = acc;

  // mass properties: every link of the subtree under the base, merged into its body
  std::map<std::string, int> body_of_joint;
  for (int b = 0; b < chain->dof(); ++b) body_of_joint[chain->joints_[static_cast<std::size_t>(b)].name] = b;
  std::vector<MassSum> sums(static_cast<std::size_t>(chain->dof()));
  MassSum base_sum;
  std::function<void(const urdf::LinkConstSharedPtr&, int, const Eigen::Isometry3d&)> visit =
      [&](const urdf::LinkConstSharedPtr& link, int body, const Eigen::Isometry3d& pose) {
        if (const auto& in = link->inertial) {
          const Eigen::Isometry3d f = pose * to_isometry(in->origin);
          Eigen::Matrix3d I;
          I << in->ixx, in->ixy, in->ixz, in->ixy, in->iyy, in->iyz, in->ixz, in->iyz, in->izz;
          if (in->mass < 0.0 || !std::isfinite(in->mass)) {
            throw UrdfError(UrdfError::Kind::kFile, "link '" + link->name + "' in '" + urdf_path + "' has a negative mass");
          }
          MassSum& s = body < 0 ? base_sum : sums[static_cast<std::size_t>(body)];
          s.add(in->mass, f.translation(), f.linear() * I * f.linear().transpose());
        }
        for (const auto& j : link->child_joints) {
          urdf::LinkConstSharedPtr child = model->getLink(j->child_link_name);
          if (!child) continue;
          auto it = body_of_joint.find(j->name);
          if (it != body_of_joint.end() && on_path.count(j->name)) {
            visit(child, it->second, Eigen::Isometry3d::Identity());
          } else {
            if (!on_path.count(j->name) && j->type != urdf::Joint::FIXED) chain->locked_joints_.push_back(j->name);
            visit(child, body, pose * to_isometry(j->parent_to_joint_origin_transform));
          }
        }
      };
  visit(base, -1, Eigen::Isometry3d::Identity());
  chain->base_mass_ = base_sum.m;
  for (int b = 0; b < chain->dof(); ++b) {
    UrdfJoint& j = chain->joints_[static_cast<std::size_t>(b)];
    const MassSum& s = sums[static_cast<std::size_t>(b)];
    if (s.m > 0.0) {
      j.mass = s.m;
      j.com = s.first / s.m;
      j.inertia = s.inertia - s.m * (j.com.squaredNorm() * Eigen::Matrix3d::Identity() - j.com * j.com.transpose());
    } else {
      j.mass = kMinMass;
      j.com.setZero();
      j.inertia = kMinInertia * Eigen::Matrix3d::Identity();
    }
  }
  return chain;
}

void UrdfChain::joint_frames(const JointVector& q, std::vector<Eigen::Isometry3d>& frames) const {
  frames.resize(joints_.size());
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t j = 0; j < joints_.size(); ++j) {
    t = t * joints_[j].origin;
    t = t * joint_motion(joints_[j], q[static_cast<Eigen::Index>(j)]);
    frames[j] = t;
  }
}

Eigen::Isometry3d UrdfChain::tool_link_pose(const JointVector& q) const {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (std::size_t j = 0; j < joints_.size(); ++j) t = t * joints_[j].origin * joint_motion(joints_[j], q[static_cast<Eigen::Index>(j)]);
  return t * tool_in_last_;
}

Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> UrdfChain::jacobian(const JointVector& q,
                                                                               const Eigen::Vector3d& p) const {
  std::vector<Eigen::Isometry3d> frames;
  joint_frames(q, frames);
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> J(6, dof());
  for (int j = 0; j < dof(); ++j) {
    const Eigen::Isometry3d& f = frames[static_cast<std::size_t>(j)];
    const Eigen::Vector3d a = f.linear() * joints_[static_cast<std::size_t>(j)].axis;
    if (joints_[static_cast<std::size_t>(j)].prismatic) {
      J.col(j) << a, Eigen::Vector3d::Zero();
    } else {
      J.col(j) << a.cross(p - f.translation()), a;
    }
  }
  return J;
}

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

// --- UrdfArm ----------------------------------------------------------------------------------

UrdfArm::UrdfArm(World& world, UrdfArmParams params) : world_(world), params_(std::move(params)) {
  if (!params_.chain) throw std::invalid_argument("UrdfArm: no URDF chain");
  if (!(params_.tip_radius > 0.0) || !std::isfinite(params_.tip_radius)) {
    throw std::invalid_argument("UrdfArm: tip_radius must be > 0, got " + std::to_string(params_.tip_radius));
  }
  if (params_.task_axes.empty() || params_.task_axes.size() > 3) {
    throw std::invalid_argument("UrdfArm: task_axes must name 1 to 3 of x, y, z");
  }
  for (const std::string& a : params_.task_axes) {
    const int k = a == "x" ? 0 : a == "y" ? 1 : a == "z" ? 2 : -1;
    if (k < 0) throw std::invalid_argument("UrdfArm: unknown task axis '" + a + "' (valid: x, y, z)");
    if (std::find(axis_index_.begin(), axis_index_.end(), k) != axis_index_.end()) {
      throw std::invalid_argument("UrdfArm: task axis '" + a + "' is given twice");
    }
    axis_index_.push_back(k);
  }
  const UrdfChain& c = *params_.chain;
  const int n = c.dof();
  if (params_.friction) {
    check_finite_params(params_.friction->phi1, n, "phi1");
    check_finite_params(params_.friction->phi2, n, "phi2");
    check_finite_params(params_.friction->phi3, n, "phi3");
  }
  tau_.setZero(n);
  applied_.setZero(n);

  // principal COM frames of the bodies (Bullet link frames), in their joint frames
  com_frames_.resize(static_cast<std::size_t>(n));
  std::vector<Eigen::Vector3d> principal(static_cast<std::size_t>(n));
  for (int b = 0; b < n; ++b) {
    const UrdfJoint& j = c.joints()[static_cast<std::size_t>(b)];
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(0.5 * (j.inertia + j.inertia.transpose()));
    Eigen::Matrix3d R = eig.eigenvectors();
    if (R.determinant() < 0.0) R.col(2) = -R.col(2);
    Eigen::Isometry3d f = Eigen::Isometry3d::Identity();
    f.linear() = R;
    f.translation() = j.com;
    com_frames_[static_cast<std::size_t>(b)] = f;
    principal[static_cast<std::size_t>(b)] = eig.eigenvalues().cwiseMax(kMinInertia);
  }

  mb_ = std::make_unique<btMultiBody>(n, 1.0, btVector3(0.1, 0.1, 0.1), /*fixedBase=*/true, /*canSleep=*/false);
  Eigen::Isometry3d base = Eigen::Isometry3d::Identity();
  base.translation() = params_.base_position;
  btTransform bt_base;
  bt_base.setIdentity();
  bt_base.setOrigin(to_bt(params_.base_position));
  mb_->setBaseWorldTransform(bt_base);

  std::vector<Eigen::Isometry3d> frames0;
  c.joint_frames(JointVector::Zero(n), frames0);
  Eigen::Isometry3d parent = base;
  for (int b = 0; b < n; ++b) {
    const UrdfJoint& j = c.joints()[static_cast<std::size_t>(b)];
    const Eigen::Isometry3d J = base * frames0[static_cast<std::size_t>(b)];
    const Eigen::Isometry3d C = J * com_frames_[static_cast<std::size_t>(b)];
    const Eigen::Quaterniond rot(C.linear().transpose() * parent.linear());  // parent -> this
    const btQuaternion bt_rot(rot.x(), rot.y(), rot.z(), rot.w());
    const Eigen::Vector3d e = parent.linear().transpose() * (J.translation() - parent.translation());
    const Eigen::Vector3d d = C.linear().transpose() * (C.translation() - J.translation());
    const Eigen::Vector3d axis = com_frames_[static_cast<std::size_t>(b)].linear().transpose() * j.axis;
    const Eigen::Vector3d& I = principal[static_cast<std::size_t>(b)];
    const btVector3 inertia(I[0], I[1], I[2]);
    if (j.prismatic) {
      mb_->setupPrismatic(b, j.mass, inertia, b - 1, bt_rot, to_bt(axis), to_bt(e), to_bt(d), true);
    } else {
      mb_->setupRevolute(b, j.mass, inertia, b - 1, bt_rot, to_bt(axis), to_bt(e), to_bt(d), true);
    }
    parent = C;
  }
  mb_->finalizeMultiDof();
  configure_for_control(*mb_);
  world_.bullet().addMultiBody(mb_.get());

  if (params_.joint_limits) {
    for (int b = 0; b < n; ++b) {
      const UrdfJoint& j = c.joints()[static_cast<std::size_t>(b)];
      if (j.continuous || !(j.upper > j.lower)) continue;
      limits_.push_back(std::make_unique<btMultiBodyJointLimitConstraint>(mb_.get(), b, j.lower, j.upper));
      world_.bullet().addMultiBodyConstraint(limits_.back().get());
    }
  }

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

  world_.add_participant(this);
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
    throw std::invalid_argument("UrdfArm: the joint state has " + std::to_string(q.size()) + "/" + std::to_string(dq.size()) +
                                " entries, the arm has " + std::to_string(dof()) + " joints");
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

JointVector UrdfArm::gravity_torque() const { return chain().gravity_torque(joint_positions(), world_.gravity()); }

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

Eigen::Vector3d UrdfArm::tool_point_world(const JointVector& q) const { return tool_link_pose_world(q) * params_.tool_offset; }

Eigen::Vector3d UrdfArm::tool_point_world() const { return tool_point_world(joint_positions()); }

PointJacobian UrdfArm::tool_jacobian_world() const {
  const JointVector q = joint_positions();
  const Eigen::Vector3d p = chain().tool_link_pose(q) * params_.tool_offset;
  return chain().jacobian(q, p).topRows<3>();
}

void UrdfArm::fill_state(RobotState& state) const {
  const int n = dof();
  const int axes = task_axes();
  state.resize(axes, n);
  state.q = joint_positions();
  state.dq = joint_velocities();
  const Eigen::Isometry3d pose = chain().tool_link_pose(state.q);
  const Eigen::Vector3d p = pose * params_.tool_offset;  // base-link frame
  const auto J6 = chain().jacobian(state.q, p);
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
