#include "sim/urdf_chain.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <functional>
#include <map>
#include <set>

#include <console_bridge/console.h>
#include <urdf_parser/urdf_parser.h>

namespace mvdc::sim {

namespace {

constexpr double kMinMass = 1e-6;     // kg, for bodies without any <inertial>
constexpr double kMinInertia = 1e-9;  // kg*m^2, the inertia of a body without any <inertial>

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
  t.linear() =
      Eigen::Quaterniond(p.rotation.w, p.rotation.x, p.rotation.y, p.rotation.z).normalized().toRotationMatrix();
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
  Eigen::Vector3d first = Eigen::Vector3d::Zero();    // sum m c
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  // about the origin
  void add(double mass, const Eigen::Vector3d& c, const Eigen::Matrix3d& I_com) {
    m += mass;
    first += mass * c;
    inertia += I_com + mass * (c.squaredNorm() * Eigen::Matrix3d::Identity() - c * c.transpose());
  }
};

}  // namespace

// --- UrdfChain --------------------------------------------------------------------------------

std::shared_ptr<const UrdfChain> UrdfChain::load(const std::string& urdf_path, const std::string& tool_link,
                                                 const std::string& base_link) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::exists(urdf_path, ec))
    throw UrdfError(UrdfError::Kind::kFile, "URDF file '" + urdf_path + "' does not exist");
  if (fs::is_directory(urdf_path, ec))
    throw UrdfError(UrdfError::Kind::kFile, "URDF file '" + urdf_path + "' is a directory");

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
    return UrdfError(std::string(key) == "base_link" ? UrdfError::Kind::kBaseLink : UrdfError::Kind::kToolLink,
                     std::string(key) + " '" + name + "' is not a link of '" + urdf_path +
                         "'; links: " + join(chain->link_names_, ", "));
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
      throw UrdfError(UrdfError::Kind::kToolLink,
                      "the chain from base_link '" + base->name + "' does not reach tool_link '" + tool->name +
                          "' in '" + urdf_path + "': '" + tool->name + "' is not below '" + base->name +
                          "' (its chain from the root is " + join(up, " -> ") + ")");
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
      throw UrdfError(UrdfError::Kind::kJoint,
                      "joint '" + j->name + "' (" + j->parent_link_name + " -> " + j->child_link_name + ") in '" +
                          urdf_path + "' is of type " + type_name(j->type) +
                          ", which is not supported (supported: revolute, continuous, prismatic, fixed)");
    }
    if (j->mimic && is_moving(j->type)) {
      throw UrdfError(UrdfError::Kind::kJoint,
                      "joint '" + j->name + "' in '" + urdf_path +
                          "' is a mimic joint, which is not supported on the chain to the tool link");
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
    if (!(axis.norm() > 1e-12))
      throw UrdfError(UrdfError::Kind::kJoint, "joint '" + j->name + "' in '" + urdf_path + "' has a zero axis");
    uj.axis = axis.normalized();
    if (j->limits) {
      uj.lower = j->limits->lower;
      uj.upper = j->limits->upper;
      uj.effort = std::max(0.0, j->limits->effort);
      uj.velocity = j->limits->velocity;
    }
    if (!uj.continuous && j->limits && !(uj.upper >= uj.lower)) {
      throw UrdfError(UrdfError::Kind::kJoint, "joint '" + j->name + "' in '" + urdf_path + "' has lower limit " +
                                                   std::to_string(uj.lower) + " above its upper limit " +
                                                   std::to_string(uj.upper));
    }
    if (uj.continuous || !j->limits) uj.lower = uj.upper = 0.0;
    chain->joints_.push_back(uj);
    acc = Eigen::Isometry3d::Identity();
  }
  if (chain->joints_.empty()) {
    throw UrdfError(UrdfError::Kind::kToolLink, "the chain from base_link '" + base->name + "' to tool_link '" +
                                                    tool->name + "' in '" + urdf_path +
                                                    "' has no revolute, continuous or prismatic joint");
  }
  if (chain->dof() > kMaxJoints) {
    throw UrdfError(UrdfError::Kind::kJoint, "the chain to tool_link '" + tool->name + "' in '" + urdf_path + "' has " +
                                                 std::to_string(chain->dof()) + " joints; at most " +
                                                 std::to_string(kMaxJoints) + " are supported");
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
            throw UrdfError(UrdfError::Kind::kFile,
                            "link '" + link->name + "' in '" + urdf_path + "' has a negative mass");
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

std::shared_ptr<const UrdfChain> UrdfChain::with_payload(double mass, const Eigen::Vector3d& center_of_mass,
                                                         const Eigen::Matrix3d& inertia) const {
  if (!std::isfinite(mass) || mass < 0.0)
    throw std::invalid_argument("UrdfChain: payload mass must be >= 0 kg, got " + std::to_string(mass));
  if (!center_of_mass.allFinite() || !inertia.allFinite())
    throw std::invalid_argument("UrdfChain: the payload's centre of mass and inertia must be finite");
  std::shared_ptr<UrdfChain> out(new UrdfChain(*this));
  if (mass == 0.0) return out;
  // the last body's mass properties about its joint frame's origin, plus the payload's
  UrdfJoint& last = out->joints_.back();
  const Eigen::Vector3d c = tool_in_last_ * center_of_mass;  // last joint frame
  MassSum sum;
  sum.add(last.mass, last.com, last.inertia);
  sum.add(mass, c, tool_in_last_.linear() * inertia * tool_in_last_.linear().transpose());
  last.mass = sum.m;
  last.com = sum.first / sum.m;
  last.inertia =
      sum.inertia - sum.m * (last.com.squaredNorm() * Eigen::Matrix3d::Identity() - last.com * last.com.transpose());
  out->payload_mass_ += mass;
  return out;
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
  for (std::size_t j = 0; j < joints_.size(); ++j)
    t = t * joints_[j].origin * joint_motion(joints_[j], q[static_cast<Eigen::Index>(j)]);
  return t * tool_in_last_;
}

Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> UrdfChain::jacobian(const JointVector& q,
                                                                               const Eigen::Vector3d& p) const {
  UrdfChainWorkspace ws = workspace();
  return jacobian(q, p, ws);
}

Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> UrdfChain::jacobian(const JointVector& q,
                                                                               const Eigen::Vector3d& p,
                                                                               UrdfChainWorkspace& ws) const {
  std::vector<Eigen::Isometry3d>& frames = ws.frames;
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

}  // namespace mvdc::sim
