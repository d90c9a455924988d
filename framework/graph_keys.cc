#include "framework/graph_keys.h"

namespace mvdc {

const KeySection& graph_top_level_keys() {
  static const KeySection section{
      "",
      "The top level of a graph file (also the value of a scenario's inline `controller:`).",
      {
          required(custom_param("axes", "list of names", "",
                                "the task axes, e.g. `[x, z]`, in the order of every per-axis value")),
          with_default(positive(number_param("control_period", "s",
                                             "the period of `Controller::step`; dead times are multiples of it")),
                       0.001),
          custom_param("plugins", "list of paths", "", "shared libraries adding types, relative to the file"),
          required(custom_param("nodes", "mapping", "", "node name -> node (names: letters, digits, `_`)")),
          text_param("description", "free text"),
          custom_param("safety", "mapping", "", "limits enforced inside every control step (below)"),
          custom_param("task_frame", "mapping", "",
                       "a fixed rotation of the task axes against the world (below); absent: world axes"),
      }};
  return section;
}

const KeySection& safety_keys() {
  static const KeySection section{
      "safety",
      "Limits enforced inside every control step; docs/reliability.md says what each does when it acts. "
      "An absent key is no limit.",
      {
          custom_param("max_torque", "number or list (one per joint)", "N*m",
                       "joint torque limit, one value for every joint or one per joint (each positive)"),
          positive(
              number_param("max_torque_rate", "N*m/s", "the most a joint torque may change per second (Panda: 1000)")),
          positive(number_param("max_virtual_speed", "m/s", "the most speed of each virtual object")),
          positive(number_param("max_offset", "m", "the most distance of each virtual object from the tool")),
          positive(number_param("max_force", "N", "a sensed force component beyond this is invalid")),
          positive(integer_param("max_force_age", "control periods without a new force sample before it is stale")),
      }};
  return section;
}

const KeySection& task_frame_keys() {
  static const KeySection section{
      "task_frame",
      "The task frame: the graph's axes rotated against the world (base) frame by a fixed rotation R "
      "(the task frame in the world). Every task quantity of the graph is then in the task frame: the "
      "tool position, velocity and Jacobian rows, the task inertia, the sensed force, every position "
      "written in the graph (a target's), the virtual objects; the commanded task force is rotated back "
      "to the world. R must map the graph's axes onto themselves (a graph on [x, z] can only be rotated "
      "about y); rotational axes rx, ry, rz rotate with the same R. Give `rotation_axis` with "
      "`rotation_angle`, or `rpy` (docs/tasks.md, Task frames).",
      {
          fixed_list_param("rotation_axis", 3, "",
                           "the rotation axis in world coordinates (any length but zero), with rotation_angle"),
          number_param("rotation_angle", "deg", "the rotation about rotation_axis, right-handed"),
          fixed_list_param("rpy", 3, "deg", "roll, pitch, yaw: R = Rz(yaw) Ry(pitch) Rx(roll), about the world axes"),
      }};
  return section;
}

}  // namespace mvdc
