// What the controller reads of the robot each control step (hardware-neutral).
#pragma once

#include <Eigen/Geometry>

#include "framework/types.h"

namespace mvdc {

/// Robot state at one control instant. Task quantities are expressed in the world (base) frame on
/// the axes of the graph, in the graph's axis order.
struct RobotState {
  JointVector q;   ///< joint positions, rad (or m for prismatic joints), size = joints
  JointVector dq;  ///< joint velocities, rad/s, size = joints
  AxisVector x;    ///< end-effector (tool point) position on the task axes, m
  AxisVector dx;   ///< end-effector velocity on the task axes, m/s
  TaskJacobian J;  ///< task Jacobian, axes x joints, dx = J dq

  /// Orientation data, needed only by an impedance node with an orientation hold.
  bool has_orientation = false;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< tool frame in world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< rad/s, world frame
  AngularJacobian J_angular;                                        ///< 3 x joints, world frame

  /// Task-space inertia, offered by robots that know their mass matrix (for an impedance's
  /// acceleration feed-forward): Lambda = (J M^-1 J^T)^-1, kg, axes x axes, graph axes, world frame
  /// (the simulated arms damp it near a singular pose: framework/singularity.h, damped_spd_inverse).
  bool has_task_inertia = false;
  AxisMatrix task_inertia;

  /// Sizes every member for `axes` task axes and `joints` joints, zero-filled.
  void resize(int axes, int joints) {
    q.setZero(joints);
    dq.setZero(joints);
    x.setZero(axes);
    dx.setZero(axes);
    J.setZero(axes, joints);
    J_angular.setZero(3, joints);
    task_inertia.setZero(axes, axes);
  }
};

}  // namespace mvdc
