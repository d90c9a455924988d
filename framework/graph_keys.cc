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

}  // namespace mvdc
