// An Orocos KDL chain built from a URDF file, for the tests that use KDL as an independent oracle
// of UrdfChain's kinematics and dynamics (tests/sim/urdf_chain_kdl_test.cc).
//
// The conversion follows ROS's kdl_parser (which Debian ships only with ROS's roscpp stack): each
// URDF joint on the path base_link -> tool_link becomes a KDL::Segment whose tip is the child link
// frame, with the joint's origin as the segment's fixed frame, its axis as a KDL RotAxis (revolute,
// continuous) or TransAxis (prismatic) joint and the child link's <inertial> as the segment's
// RigidBodyInertia. Unlike kdl_parser, which drops what is not on the chain, the links of side
// branches (and the joints between them) are merged into the path link they hang from at joint
// position 0, which is what UrdfChain does with locked joints (sim/urdf_arm.h). All frame and
// inertia algebra here is KDL's own.
#pragma once

#include <string>

#include <kdl/chain.hpp>

namespace mvdc::sim::testing {

/// Throws std::runtime_error when the file does not parse, a link is unknown or the tool link is not
/// below the base link, or a joint on the path is neither fixed, revolute, continuous nor prismatic.
KDL::Chain kdl_chain_from_urdf(const std::string& urdf_path, const std::string& base_link,
                               const std::string& tool_link);

}  // namespace mvdc::sim::testing
