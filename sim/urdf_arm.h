// Serial arms loaded from URDF (urdfdom) into the simulator as a fixed-base btMultiBody.
//
// UrdfChain is the model (sim/urdf_chain.h): the chain of joints from the base link to the tool
// link, with its own kinematics and dynamics (no Bullet). UrdfArm is the simulated robot (a
// RobotModel) built from a chain; JointFriction (sim/joint_friction.h) its joints' friction.
//
// What a URDF becomes (docs/robots.md):
// - The robot is the subtree under `base_link` (default: the URDF root), welded to the world at
//   `base_position` (world frame, base axes parallel to the world's).
// - The degrees of freedom are the revolute, continuous and prismatic joints on the path from the
//   base link to the tool link, in path order (q_1 nearest the base). Fixed joints on that path
//   merge their links rigidly into the moving body before them. Every link not on the path (a
//   hand, fingers, a side branch) is locked rigidly to the path link it hangs from, at joint
//   position 0 (its mass counts; its joints are not degrees of freedom).
// - Each moving body's mass, COM and full inertia tensor are the sum of its merged <inertial>s;
//   the btMultiBody link frame is that body's principal-axis COM frame. A body with no mass gets
//   1e-6 kg and principal moments below 1e-9 kg*m^2 are raised to 1e-9 (Bullet needs both > 0).
// - Joint position limits (<limit lower upper>) become btMultiBodyJointLimitConstraints (not for
//   continuous joints); effort limits clamp the joint torque (see apply_joint_torques). Velocity
//   limits, <dynamics>, <safety_controller>, <transmission>, <collision> and <visual> are not used:
//   only the tip sphere around the tool point touches the environment (sim/environment.h).
// - Angles in rad, lengths in m, torques in N*m (N for prismatic joints).
#pragma once

#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Cholesky>
#include <Eigen/Core>
#include <Eigen/Geometry>

#include "sim/joint_friction.h"
#include "sim/robot_model.h"
#include "sim/urdf_chain.h"

class btMultiBodyJointLimitConstraint;

namespace mvdc::sim {

struct UrdfArmParams {
  std::shared_ptr<const UrdfChain> chain;                   ///< required
  Eigen::Vector3d tool_offset = Eigen::Vector3d::Zero();    ///< tool point in the tool-link frame, m
  double tip_radius = 0.005;                                ///< tip sphere radius, m (> 0)
  std::vector<std::string> task_axes{"x", "y", "z"};        ///< world axes of the task vector, any of x, y, z once each
  bool gravity_compensation = true;                         ///< robot-side G(q) every physics step
  bool torque_limits = true;                                ///< clamp the joint torque to the URDF effort limits
  bool joint_limits = true;                                 ///< Bullet joint-limit constraints from the URDF
  std::optional<JointFriction> friction;                    ///< joint friction model (off when empty)
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  ///< base link origin, world, m
};

class UrdfArm final : public RobotModel {
 public:
  /// Throws std::invalid_argument on bad parameters (no chain, tip radius <= 0, bad task axes,
  /// friction sizes).
  UrdfArm(World& world, UrdfArmParams params);
  ~UrdfArm() override;
  UrdfArm(const UrdfArm&) = delete;
  UrdfArm& operator=(const UrdfArm&) = delete;

  const UrdfArmParams& params() const { return params_; }
  const UrdfChain& chain() const { return *params_.chain; }

  // RobotModel
  int dof() const override { return chain().dof(); }
  int task_axes() const override { return static_cast<int>(axis_index_.size()); }
  const std::vector<std::string>& axis_names() const override { return params_.task_axes; }
  JointVector joint_positions() const override;
  JointVector joint_velocities() const override;
  void set_joint_state(const JointVector& q, const JointVector& dq) override;
  /// The controller's torque (N*m), held until the next call. The physics receives
  ///   clamp(tau + G(q), -effort, effort) - tau_friction(dq)
  /// i.e. the effort limit applies to the TOTAL motor torque (controller + gravity compensation),
  /// as on a real joint; the friction is the joint's own and is not limited.
  void apply_joint_torques(const JointVector& tau) override;
  const JointVector& commanded_joint_torques() const override { return tau_; }
  /// The motor torque of the last physics step after the effort clamp (without friction), N*m.
  const JointVector& applied_joint_torques() const { return applied_; }
  /// Physics steps in which at least one joint hit its effort limit.
  long saturated_steps() const { return saturated_steps_; }
  void set_gravity_compensation(bool on) override { params_.gravity_compensation = on; }
  bool gravity_compensation() const override { return params_.gravity_compensation; }
  JointVector gravity_torque() const override;
  /// Fills q, dq, the tool point on the task axes, its velocity, the task Jacobian and the
  /// orientation fields (tool-link frame in the world, its angular velocity and J_angular).
  void fill_state(RobotState& state) const override;
  Eigen::Vector3d tool_point_world() const override;
  PointJacobian tool_jacobian_world() const override;
  AxisVector task_force(const Eigen::Vector3d& f_world) const override;
  void tool_frame_world(Eigen::Matrix3d& rotation, Eigen::Vector3d& angular_velocity) const override;
  btMultiBody* multibody() override { return mb_.get(); }
  int tool_link() const override { return dof() - 1; }
  const btCollisionObject* tool_collider() const override { return tip_.get(); }
  double tip_radius() const override { return params_.tip_radius; }

  // StepParticipant
  void before_physics_step(double h) override;

  /// Tool-link frame in the world at q (the orientation the impedance holds).
  Eigen::Isometry3d tool_link_pose_world(const JointVector& q) const;
  /// Tool point in the world at q.
  Eigen::Vector3d tool_point_world(const JointVector& q) const;
  /// The tool-link frame in the world now, its origin's velocity (m/s) and its angular velocity
  /// (rad/s), world frame (what a wrist sensor on the tool link moves with).
  void tool_link_motion(Eigen::Isometry3d& pose, Eigen::Vector3d& velocity, Eigen::Vector3d& angular_velocity) const;
  /// Bullet's world pose of a moving body's principal COM frame (for consistency checks).
  Eigen::Isometry3d bullet_link_pose(int body) const;
  /// The principal COM frame of a body in its joint frame (what Bullet's link frame is).
  const Eigen::Isometry3d& body_com_frame(int body) const { return com_frames_[static_cast<std::size_t>(body)]; }

 private:
  // Construction: the joint limits' constraints; the tip sphere, the last body's collider.
  void add_joint_limits();
  void add_tip();

  World& world_;
  UrdfArmParams params_;
  std::vector<int> axis_index_;  // world axis (0, 1, 2) of each task axis
  std::vector<Eigen::Isometry3d> com_frames_;
  std::unique_ptr<btMultiBody> mb_;
  std::vector<std::unique_ptr<btMultiBodyJointLimitConstraint>> limits_;
  std::unique_ptr<btSphereShape> sphere_;
  std::unique_ptr<btCompoundShape> tip_shape_;
  std::unique_ptr<btMultiBodyLinkCollider> tip_;
  JointVector tau_, applied_;
  long saturated_steps_ = 0;
  // Scratch space of the per-step calls (fill_state, gravity_torque, the tool's motion), sized at
  // construction so that they allocate nothing: the chain's kinematics and mass matrix, and the
  // task inertia's J (axes x dof), M^-1 J^T (dof x axes, row-major: the type Eigen evaluates that
  // solve into, so that the product with it sums in the same order), J M^-1 J^T (axes x axes) and
  // M's Cholesky factorisation.
  struct Workspace {
    UrdfChainWorkspace chain;
    Eigen::MatrixXd Jt;
    Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> Minv_Jt;
    Eigen::MatrixXd J_Minv_Jt;
    Eigen::LLT<Eigen::MatrixXd> llt;
  };
  mutable Workspace ws_;
};

}  // namespace mvdc::sim
