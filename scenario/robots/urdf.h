// `type: urdf`'s keys (its RobotType: urdf.cc).
#pragma once

#include "scenario/robots/robot_keys.h"

namespace mvdc::sim {

struct RobotType;

struct UrdfRobot {
  static const RobotType& type();  ///< urdf.cc
  static const RobotKeys& keys() {
    static const RobotKeys k{
        "urdf",
        "A serial arm from a URDF file (docs/robots.md).",
        {
            required(text_param("urdf", "the URDF file, relative to the scenario's folder")),
            required(text_param("tool_link", "the link that carries the tool point")),
            with_default_text(text_param("base_link", "the chain's first link"), "the URDF root"),
            with_default(fixed_list_param("tool_offset", 3, "m", "tool point in the tool-link frame"), 0.0),
            with_default(fixed_list_param("base_position", 3, "m", "base link origin, world frame"), 0.0),
            with_default(positive(number_param("tip_radius", "m", "radius of the tip sphere")), 0.005),
            with_default_text(custom_param("task_axes", "list of names", "",
                                           "world axes of the task vector, each of x, y, z at most once"),
                              "[x, y, z]"),
            with_default(bool_param("gravity_compensation", "robot-side G(q) every physics step"), true),
            with_default(bool_param("torque_limits", "clamp joint torques to the URDF effort limits"), true),
            with_default(bool_param("joint_limits", "joint-limit constraints from the URDF"), true),
            with_default_text(
                custom_param("joint_friction", "boolean or mapping", "",
                             "`true`: the Panda's model (Gaz et al., 7 joints); or per-joint lists (below)"),
                "false"),
            custom_param("initial_tool_position", "-", "", "an error: a urdf robot has no inverse kinematics"),
            required(custom_param("initial_joint_positions", "list (one per joint)", "rad or m",
                                  "joint positions at t = 0, within the URDF limits")),
            custom_param("tool", "mapping", "",
                         "the shape that touches the environment: a point (default) or a disc (below)"),
            custom_param("position_servo", "mapping", "",
                         "the arm takes joint position commands through a servo of its own (below); for a graph "
                         "whose command node commands joint positions"),
        }};
    return k;
  }
};

}  // namespace mvdc::sim
