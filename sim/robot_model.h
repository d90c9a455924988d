// Abstract simulated robot: a btMultiBody arm with joint-torque input (zero-order hold), optional
// robot-side gravity compensation, and one tool point that touches the environment. Concrete arms:
// PlanarArm (the paper's 2-link arm); URDF-loaded arms plug in through the same interface.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/robot_state.h"
#include "framework/types.h"
#include "sim/bullet_config.h"
#include "sim/world.h"

namespace mvdc::sim {

/// 3 x joints Jacobian of a point, world frame: v = J dq (m/s per rad/s).
using PointJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints>;

/// A robot in a World. It registers itself as a StepParticipant: before every physics step it
/// re-applies the held joint torque (Bullet clears torques after each stepSimulation call) plus,
/// if enabled, its own gravity torque G(q) at the current q (like a Panda under FCI).
class RobotModel : public StepParticipant {
 public:
  ~RobotModel() override = default;

  virtual int dof() const = 0;
  virtual int task_axes() const = 0;
  /// Task axis names in task-vector order (e.g. {"x", "z"}).
  virtual const std::vector<std::string>& axis_names() const = 0;

  virtual JointVector joint_positions() const = 0;   ///< rad
  virtual JointVector joint_velocities() const = 0;  ///< rad/s
  /// Sets the joint state (initial configuration / reset) and refreshes collider transforms.
  virtual void set_joint_state(const JointVector& q, const JointVector& dq) = 0;
  /// Joint configuration that puts the tool point at `x` (task axes, m). Arms without an IK throw
  /// std::logic_error; an unreachable target throws std::invalid_argument.
  virtual JointVector inverse_kinematics(const AxisVector& x) const {
    (void)x;
    throw std::logic_error("inverse_kinematics is not available for this robot");
  }

  /// Commanded joint torque, N*m, held (zero-order hold) until the next call. It is added on top of
  /// the robot's own gravity compensation.
  virtual void apply_joint_torques(const JointVector& tau) = 0;
  virtual const JointVector& commanded_joint_torques() const = 0;

  virtual void set_gravity_compensation(bool on) = 0;
  virtual bool gravity_compensation() const = 0;
  /// G(q), N*m: the joint torque that holds the arm still against the world gravity at the current q.
  virtual JointVector gravity_torque() const = 0;

  /// q, dq, tool-point position/velocity on the task axes (world frame) and the task Jacobian.
  virtual void fill_state(RobotState& state) const = 0;
  /// The tool point in the world frame, m.
  virtual Eigen::Vector3d tool_point_world() const = 0;
  /// Tool-point Jacobian, world frame (3 x dof).
  virtual PointJacobian tool_jacobian_world() const = 0;
  /// A world-frame force at the tool point (N) expressed on the task axes.
  virtual AxisVector task_force(const Eigen::Vector3d& f_world) const = 0;
  /// The tool frame (the tool-link frame's rotation) in the world and its angular velocity, rad/s,
  /// world: what a tool with extent (sim/tool_shape.h) turns with. A robot that reports no
  /// orientation throws std::logic_error.
  virtual void tool_frame_world(Eigen::Matrix3d& rotation, Eigen::Vector3d& angular_velocity) const {
    (void)rotation;
    (void)angular_velocity;
    throw std::logic_error("this robot reports no tool orientation");
  }

  /// Bullet side, for the environment's contact model and the sensors.
  virtual btMultiBody* multibody() = 0;
  virtual int tool_link() const = 0;                           ///< link carrying the tool point
  virtual const btCollisionObject* tool_collider() const = 0;  ///< the collider that touches
  /// Radius of the tip sphere around the tool point, m. The tool point is the sphere centre; the
  /// environment subtracts this radius from the manifold depth (see environment.h).
  virtual double tip_radius() const = 0;
};

/// The controls-friendly btMultiBody settings of docs/simulator.md §2.
inline void configure_for_control(btMultiBody& mb) {
  mb.setLinearDamping(0.0);  // default 0.04 is a drag on every link, not joint damping
  mb.setAngularDamping(0.0);
  mb.setMaxCoordinateVelocity(1e9);  // default clamps every dof at 100 rad/s
  mb.setCanSleep(false);             // a sleeping body ignores torques
  mb.setUseGyroTerm(true);           // physical omega x I omega: must stay on
  mb.setHasSelfCollision(false);
}

}  // namespace mvdc::sim
