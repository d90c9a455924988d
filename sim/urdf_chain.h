// The model of a serial arm read from URDF (urdfdom): the chain of joints from the base link to
// the tool link, read once from the file, with its own forward kinematics, Jacobians, gravity
// torque and mass matrix (no Bullet). sim/urdf_arm.h says what a URDF becomes.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/types.h"

namespace mvdc::sim {

/// A URDF that cannot be used; what() says which file, link or joint and why.
class UrdfError : public std::invalid_argument {
 public:
  /// What the error is about (a scenario reader points at the matching key).
  enum class Kind { kFile, kBaseLink, kToolLink, kJoint };
  UrdfError(Kind kind, const std::string& message) : std::invalid_argument(message), kind_(kind) {}
  Kind kind() const { return kind_; }

 private:
  Kind kind_;
};

/// Per moving joint of the chain.
struct UrdfJoint {
  std::string name;
  std::string child_link;
  bool prismatic = false;
  bool continuous = false;
  Eigen::Isometry3d origin =
      Eigen::Isometry3d::Identity();  ///< previous joint frame (or base link) -> this joint frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit, in this joint frame
  double lower = 0.0, upper = 0.0;                  ///< position limits (not for continuous joints)
  double effort = 0.0;                              ///< |tau| limit, N*m or N; 0 = none
  double velocity = 0.0;                            ///< from the URDF, informational (not enforced)
  // the moving body = the child link and everything rigidly attached to it, in this joint frame
  double mass = 0.0;                                  ///< kg
  Eigen::Vector3d com = Eigen::Vector3d::Zero();      ///< m
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the COM, kg*m^2
};

/// Scratch space of UrdfChain's kinematics and dynamics for one chain, sized once by
/// UrdfChain::workspace(), so that the calls given it allocate nothing (a real-time step). One per
/// caller: the calls write into it.
struct UrdfChainWorkspace {
  std::vector<Eigen::Isometry3d> frames;           ///< joint frames, dof
  Eigen::MatrixXd M;                               ///< mass_matrix()'s result, dof x dof, SI
  Eigen::MatrixXd Jv, Jw;                          ///< one body's COM Jacobian: linear and angular, 3 x dof
  Eigen::Matrix<double, Eigen::Dynamic, 3> JwT_I;  ///< Jw^T I of one body, dof x 3
  Eigen::MatrixXd body;                            ///< one body's term of M, dof x dof
};

class UrdfChain {
 public:
  /// Parses `urdf_path` and extracts the chain base_link -> tool_link (base_link empty: the URDF's
  /// root link). Throws UrdfError: missing/unreadable file, XML/URDF parse error (urdfdom's message),
  /// unknown link, tool link not under the base link, floating/planar/mimic joint on the chain,
  /// a chain without a moving joint, more than kMaxJoints joints.
  static std::shared_ptr<const UrdfChain> load(const std::string& urdf_path, const std::string& tool_link,
                                               const std::string& base_link = {});

  int dof() const { return static_cast<int>(joints_.size()); }
  const std::vector<UrdfJoint>& joints() const { return joints_; }
  const std::string& path() const { return path_; }
  const std::string& robot_name() const { return robot_name_; }
  const std::string& base_link() const { return base_link_; }
  const std::string& tool_link() const { return tool_link_; }
  /// Tool-link frame in the last joint frame (fixed joints after the last moving joint).
  const Eigen::Isometry3d& tool_link_in_last() const { return tool_in_last_; }
  /// Joints of the robot subtree that are not degrees of freedom (locked at 0 and merged).
  const std::vector<std::string>& locked_joints() const { return locked_joints_; }
  /// Every link name in the file, sorted.
  const std::vector<std::string>& link_names() const { return link_names_; }
  /// Mass of the links merged into the fixed base (they do not move), kg.
  double base_mass() const { return base_mass_; }
  /// Mass added to the last moving body by with_payload(), kg (0 for a chain as loaded).
  double payload_mass() const { return payload_mass_; }

  /// This chain with a rigid payload (a tool) fixed to the tool link: mass (kg, >= 0), centre of
  /// mass (m, tool-link frame) and inertia about that centre (kg*m^2, tool-link axes; zero: a
  /// point mass), merged into the last moving body like a fixed link of the URDF, so that the
  /// simulated dynamics, gravity_torque() and mass_matrix() all carry it (a Franka with its load
  /// set). Throws std::invalid_argument for a negative or non-finite mass, a centre or an inertia
  /// that is not finite.
  std::shared_ptr<const UrdfChain> with_payload(double mass, const Eigen::Vector3d& center_of_mass,
                                                const Eigen::Matrix3d& inertia = Eigen::Matrix3d::Zero()) const;

  /// Scratch space for the calls below that take one, sized for this chain.
  UrdfChainWorkspace workspace() const;

  /// Joint frames (index 0..dof-1) in the base-link frame at q.
  void joint_frames(const JointVector& q, std::vector<Eigen::Isometry3d>& frames) const;
  /// Tool-link frame in the base-link frame at q.
  Eigen::Isometry3d tool_link_pose(const JointVector& q) const;
  /// 6 x dof geometric Jacobian of the point p (base-link frame) rigidly attached to the last body:
  /// rows 0-2 linear velocity, rows 3-5 angular velocity, both in the base-link frame.
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> jacobian(const JointVector& q,
                                                                      const Eigen::Vector3d& p) const;
  /// The same, in `ws` (from workspace()): no allocation.
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> jacobian(const JointVector& q, const Eigen::Vector3d& p,
                                                                      UrdfChainWorkspace& ws) const;
  /// G(q) = -sum_b m_b J_cb(q)^T g for gravity g (m/s^2, base-link frame): the torque that holds the
  /// arm still.
  JointVector gravity_torque(const JointVector& q, const Eigen::Vector3d& g) const;
  /// The same, in `ws` (from workspace()): no allocation.
  JointVector gravity_torque(const JointVector& q, const Eigen::Vector3d& g, UrdfChainWorkspace& ws) const;
  /// The joint-space mass matrix M(q) = sum_b m_b J_cb^T J_cb + J_wb^T I_b J_wb (dof x dof, SI), of
  /// the moving bodies as the simulator builds them (without Bullet's minimum mass and inertia).
  Eigen::MatrixXd mass_matrix(const JointVector& q) const;
  /// The same, computed in `ws` (from workspace()) without allocating: returns ws.M. Bitwise equal
  /// to mass_matrix(q).
  const Eigen::MatrixXd& mass_matrix(const JointVector& q, UrdfChainWorkspace& ws) const;

 private:
  UrdfChain() = default;
  std::string path_, robot_name_, base_link_, tool_link_;
  std::vector<UrdfJoint> joints_;
  Eigen::Isometry3d tool_in_last_ = Eigen::Isometry3d::Identity();
  std::vector<std::string> locked_joints_;
  std::vector<std::string> link_names_;
  double base_mass_ = 0.0;
  double payload_mass_ = 0.0;
};
}  // namespace mvdc::sim
