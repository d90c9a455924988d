// The paper's planar 2-link arm (docs/conventions.md, the paper scenario) as a btMultiBody.
//
// Frames: x-z plane, base at `base_position`, both joints about +y. q = 0 stretches the arm along
// +x; a positive q turns the arm from +x toward -z (right-hand rotation about +y), so the tool point
// is  x = bx + l1 c1 + l2 c12,  z = bz - (l1 s1 + l2 s12). Task axes: (x, z), world frame.
// Tool point: the centre of the tip sphere, at the distal end of link 2. The environment treats it
// as a point (it subtracts the radius from the manifold depth), so a surface at z = -0.5 is touched
// exactly when the tool point reaches z = -0.5.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "sim/robot_model.h"

namespace mvdc::sim {

struct PlanarArmParams {
  double l1 = 0.5;  ///< link lengths, m
  double l2 = 0.5;
  double m1 = 1.0;  ///< link masses, kg; COM at mid-link, inertia m l^2 / 12 about the COM
  double m2 = 1.0;
  double tip_radius = 0.005;                                ///< tip sphere radius, m (> 0)
  bool gravity_compensation = true;                         ///< robot-side G(q) added every physics step
  Eigen::Vector3d base_position = Eigen::Vector3d::Zero();  ///< world, m
};

/// Which of the two IK solutions: kDown has q2 <= 0 (for a tool at x > 0 below the base the elbow
/// lies below the base-tool line: the paper's start, link 1 hanging down); kUp has q2 >= 0.
enum class Elbow { kDown, kUp };

class PlanarArm final : public RobotModel {
 public:
  /// Throws std::invalid_argument for non-positive lengths, masses or tip radius.
  PlanarArm(World& world, const PlanarArmParams& params = {});
  ~PlanarArm() override;
  PlanarArm(const PlanarArm&) = delete;
  PlanarArm& operator=(const PlanarArm&) = delete;

  const PlanarArmParams& params() const { return params_; }

  // RobotModel
  int dof() const override { return 2; }
  int task_axes() const override { return 2; }
  const std::vector<std::string>& axis_names() const override { return axis_names_; }
  JointVector joint_positions() const override;
  JointVector joint_velocities() const override;
  void set_joint_state(const JointVector& q, const JointVector& dq) override;
  /// x = (x, z) world, m; the kDown elbow (see Elbow).
  JointVector inverse_kinematics(const AxisVector& x) const override;
  void apply_joint_torques(const JointVector& tau) override;
  const JointVector& commanded_joint_torques() const override { return tau_; }
  void set_gravity_compensation(bool on) override { params_.gravity_compensation = on; }
  bool gravity_compensation() const override { return params_.gravity_compensation; }
  JointVector gravity_torque() const override;
  void fill_state(RobotState& state) const override;
  Eigen::Vector3d tool_point_world() const override;
  PointJacobian tool_jacobian_world() const override;
  AxisVector task_force(const Eigen::Vector3d& f_world) const override;
  btMultiBody* multibody() override { return mb_.get(); }
  int tool_link() const override { return 1; }
  const btCollisionObject* tool_collider() const override { return tip_.get(); }
  double tip_radius() const override { return params_.tip_radius; }

  // StepParticipant
  void before_physics_step(double h) override;

  /// Closed-form kinematics and gravity (independent of Bullet's state).
  /// Tool point (x, z) world, m.
  Eigen::Vector2d forward_kinematics(const Eigen::Vector2d& q) const;
  /// d(x, z)/dq.
  Eigen::Matrix2d jacobian(const Eigen::Vector2d& q) const;
  /// G(q) for gravity vector g (m/s^2, world), N*m.
  Eigen::Vector2d gravity_torque(const Eigen::Vector2d& q, const Eigen::Vector3d& g) const;
  /// IK for (x, z) world with the chosen elbow. Throws std::invalid_argument if unreachable.
  Eigen::Vector2d inverse_kinematics(const Eigen::Vector2d& x, Elbow elbow) const;
  /// The same closed forms without an arm in a world (scenario validation uses them at load time).
  static Eigen::Vector2d forward_kinematics(const PlanarArmParams& params, const Eigen::Vector2d& q);
  static Eigen::Vector2d inverse_kinematics(const PlanarArmParams& params, const Eigen::Vector2d& x, Elbow elbow);
  /// Joint-space mass matrix M(q2), kg*m^2 (link COM at mid-link, I = m l^2 / 12 about it).
  static Eigen::Matrix2d mass_matrix(const PlanarArmParams& params, double q2);

 private:
  World& world_;
  PlanarArmParams params_;
  std::vector<std::string> axis_names_{"x", "z"};
  std::unique_ptr<btMultiBody> mb_;
  std::unique_ptr<btSphereShape> sphere_;
  std::unique_ptr<btCompoundShape> tip_shape_;
  std::unique_ptr<btMultiBodyLinkCollider> tip_;
  JointVector tau_;
};

}  // namespace mvdc::sim
