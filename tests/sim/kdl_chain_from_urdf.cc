#include "tests/sim/kdl_chain_from_urdf.h"

#include <algorithm>
#include <stdexcept>
#include <vector>

#include <urdf_parser/urdf_parser.h>
#include <kdl/frames.hpp>
#include <kdl/joint.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

namespace mvdc::sim::testing {

namespace {

KDL::Vector to_kdl(const urdf::Vector3& v) { return KDL::Vector(v.x, v.y, v.z); }

KDL::Frame to_kdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    to_kdl(p.position));
}

// The <inertial> of a link in the link frame (kdl_parser's conversion: URDF gives the inertia about
// the COM in the inertial frame, KDL wants it about the COM in the link frame).
KDL::RigidBodyInertia to_kdl(const urdf::Inertial& in) {
  const KDL::Frame origin = to_kdl(in.origin);
  const KDL::RotationalInertia I_inertial(in.ixx, in.iyy, in.izz, in.ixy, in.ixz, in.iyz);
  // KDL has no rotation of a RotationalInertia: rotate a massless body with that inertia instead
  const KDL::RotationalInertia I_link =
      (origin.M * KDL::RigidBodyInertia(0.0, KDL::Vector::Zero(), I_inertial)).getRotationalInertia();
  return KDL::RigidBodyInertia(in.mass, origin.p, I_link);
}

KDL::Joint to_kdl(const urdf::Joint& j) {
  const KDL::Frame origin = to_kdl(j.parent_to_joint_origin_transform);
  switch (j.type) {
    case urdf::Joint::FIXED: return KDL::Joint(j.name, KDL::Joint::Fixed);
    case urdf::Joint::REVOLUTE:
    case urdf::Joint::CONTINUOUS: return KDL::Joint(j.name, origin.p, origin.M * to_kdl(j.axis), KDL::Joint::RotAxis);
    case urdf::Joint::PRISMATIC: return KDL::Joint(j.name, origin.p, origin.M * to_kdl(j.axis), KDL::Joint::TransAxis);
    default: throw std::runtime_error("joint '" + j.name + "' has a type KDL's chain here does not take");
  }
}

// The inertia of `link` and of everything hanging from it except through the joint `skip`, in the
// link frame, every joint below it at position 0.
KDL::RigidBodyInertia subtree_inertia(const urdf::ModelInterface& model, const urdf::Link& link,
                                      const urdf::Joint* skip) {
  KDL::RigidBodyInertia sum = KDL::RigidBodyInertia::Zero();
  if (link.inertial) sum = to_kdl(*link.inertial);
  for (const auto& j : link.child_joints) {
    if (j.get() == skip) continue;
    const urdf::LinkConstSharedPtr child = model.getLink(j->child_link_name);
    if (!child) continue;
    // the child's frame at joint position 0 is the joint origin
    sum = sum + to_kdl(j->parent_to_joint_origin_transform) * subtree_inertia(model, *child, nullptr);
  }
  return sum;
}

}  // namespace

KDL::Chain kdl_chain_from_urdf(const std::string& urdf_path, const std::string& base_link,
                               const std::string& tool_link) {
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(urdf_path);
  if (!model) throw std::runtime_error("'" + urdf_path + "' does not parse");
  const urdf::LinkConstSharedPtr base = model->getLink(base_link);
  const urdf::LinkConstSharedPtr tool = model->getLink(tool_link);
  if (!base || !tool) throw std::runtime_error("unknown base or tool link in '" + urdf_path + "'");

  std::vector<urdf::JointConstSharedPtr> path;  // base -> tool
  for (urdf::LinkConstSharedPtr l = tool; l != base; l = l->getParent()) {
    if (!l->getParent()) throw std::runtime_error("'" + tool_link + "' is not below '" + base_link + "'");
    path.push_back(l->parent_joint);
  }
  std::reverse(path.begin(), path.end());

  KDL::Chain chain;
  for (std::size_t k = 0; k < path.size(); ++k) {
    const urdf::Joint& j = *path[k];
    const urdf::LinkConstSharedPtr child = model->getLink(j.child_link_name);
    const urdf::Joint* next = k + 1 < path.size() ? path[k + 1].get() : nullptr;
    chain.addSegment(KDL::Segment(j.child_link_name, to_kdl(j), to_kdl(j.parent_to_joint_origin_transform),
                                  subtree_inertia(*model, *child, next)));
  }
  return chain;
}

}  // namespace mvdc::sim::testing
