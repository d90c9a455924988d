// `type: planar_2link`'s keys (its RobotType: planar_2link.cc).
#pragma once

#include "scenario/robots/robot_keys.h"

namespace mvdc::sim {

struct RobotType;

struct Planar2LinkRobot {
  static const RobotType& type();  ///< planar_2link.cc
  static const RobotKeys& keys() {
    static const RobotKeys k{
        "planar_2link",
        "The paper's two-link arm in the x-z plane; task axes `[x, z]`; give `initial_tool_position` "
        "(IK, elbow of the paper's start) or `initial_joint_positions`.",
        {
            with_default_text(custom_param("link_lengths", "list of 2 numbers", "m", "each positive"), "[0.5, 0.5]"),
            with_default_text(
                custom_param("link_masses", "list of 2 numbers", "kg", "each positive; centre of mass mid-link"),
                "[1, 1]"),
            with_default(positive(number_param("tip_radius", "m", "radius of the tip sphere")), 0.005),
            with_default(bool_param("gravity_compensation", "robot-side G(q) every physics step"), true),
            custom_param("initial_tool_position", "list of 2 numbers", "m", "the tool point [x, z] at t = 0 (IK)"),
            custom_param("initial_joint_positions", "list of 2 numbers", "rad", "[q1, q2] at t = 0"),
            custom_param("position_servo", "mapping", "",
                         "the arm takes joint position commands through a servo of its own (below); for a graph "
                         "whose command node commands joint positions"),
            custom_param("tool", "-", "", "an error: the planar arm's tool is a point (a disc needs `type: urdf`)"),
        }};
    return k;
  }
};

}  // namespace mvdc::sim
