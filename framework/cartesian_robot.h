// A Cartesian robot state: what a harness drives a graph with when no robot model is at hand
// (mvdc rt-check's synthetic plant, the fuzz harness).
#pragma once

#include "framework/robot_state.h"

namespace mvdc {

/// At rest at the origin: one joint per task axis (q = x, m), J = I, the tool orientation at
/// identity (has_orientation, so a graph with a `sensor:` section accepts it).
inline RobotState cartesian_robot(int axes) {
  RobotState robot;
  robot.resize(axes, axes);
  robot.J.setIdentity();
  robot.has_orientation = true;
  return robot;
}

}  // namespace mvdc
