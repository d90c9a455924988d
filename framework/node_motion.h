// The motion of one node of the graph (a target or a virtual object), world frame, node axes.
#pragma once

#include <Eigen/Geometry>

#include "framework/types.h"

namespace mvdc {

struct NodeMotion {
  AxisVector x;    ///< position, m
  AxisVector dx;   ///< velocity, m/s
  AxisVector ddx;  ///< acceleration, m/s^2

  /// A tool orientation to follow, set by a source that turns the tool (a trajectory whose
  /// waypoints carry orientations) and carried unchanged down its chain of virtual objects to the
  /// command node (docs/conventions.md, "Rotations"). World (base) frame, whatever the task frame.
  bool has_orientation = false;
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< tool frame in world
  Eigen::Vector3d angular_velocity = Eigen::Vector3d::Zero();       ///< rad/s, world frame
  Eigen::Vector3d angular_acceleration = Eigen::Vector3d::Zero();   ///< rad/s^2, world frame

  void resize(int axes) {
    x.setZero(axes);
    dx.setZero(axes);
    ddx.setZero(axes);
  }

  /// Takes `from`'s orientation part (a node that follows `from` on translational axes).
  void follow_orientation(const NodeMotion& from) {
    has_orientation = from.has_orientation;
    orientation = from.orientation;
    angular_velocity = from.angular_velocity;
    angular_acceleration = from.angular_acceleration;
  }
};

}  // namespace mvdc
