// Fixed-capacity Eigen types used everywhere in a control step.
//
// Every vector and matrix has a compile-time maximum size and a run-time size, so it lives on the
// stack or inline in its owner: resizing within the maximum and every temporary never touch the
// heap. Task space: at most kMaxAxes axes (x, y, z, rx, ry, rz). Joint space: at most kMaxJoints.
#pragma once

#include <Eigen/Core>

namespace mvdc {

inline constexpr int kMaxAxes = 6;
inline constexpr int kMaxJoints = 12;
inline constexpr int kMaxProximityChannels = 8;

/// A task-space vector (one entry per axis of the graph), SI units of whatever it holds.
using AxisVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAxes, 1>;
/// A task-space matrix (axes x axes): mass in kg, damping in N*s/m, stiffness in N/m.
using AxisMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxAxes, kMaxAxes>;
/// A joint-space vector: rad, rad/s or N*m.
using JointVector = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxJoints, 1>;
/// A joint-space matrix (joints x joints).
using JointMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxJoints, kMaxJoints>;
/// Task Jacobian (axes x joints): dx = J dq.
using TaskJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxAxes, kMaxJoints>;
/// Angular Jacobian (3 x joints): omega = J_w dq, world frame.
using AngularJacobian = Eigen::Matrix<double, 3, Eigen::Dynamic, 0, 3, kMaxJoints>;
/// A wrench: force (N) then moment (N*m), each x, y, z of the frame it is given in.
using Wrench = Eigen::Matrix<double, 6, 1>;

}  // namespace mvdc
