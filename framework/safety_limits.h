// The graph's `safety:` section: limits enforced inside every control step
// (docs/reliability.md lists what each does when it acts).
#pragma once

#include <optional>
#include <vector>

#include "framework/config_node.h"
#include "framework/contact_force_cap.h"

namespace mvdc {

struct SafetyLimits {
  std::vector<double> max_torque;     ///< N*m per joint (one value = every joint); empty = none
  SourceMark max_torque_mark;         ///< for the joint-count check at Controller construction
  double max_torque_rate = 0.0;       ///< N*m/s per joint; 0 = none (Panda: 1000)
  double max_virtual_speed = 0.0;     ///< m/s, norm of each virtual object's velocity; 0 = none
  double max_offset = 0.0;            ///< m, distance of each virtual object from the tool; 0 = none
  double max_force = 0.0;             ///< N, a sensed force component beyond this is invalid; 0 = none
  long max_force_age = 0;             ///< control periods without a new force sample before it is stale; 0 = off
  ContactForceCap max_contact_force;  ///< the cap on the sensed contact force and its reaction; none by default
  double wrong_sign_window = 0.1;     ///< s, kFaultWrongForceSign's window (WrongSignDetector); 0 = off
  double min_manipulability =
      0.0;  ///< sqrt(det(J J^T)) on the task axes (m^n) below which the pose is singular; 0 = off

  bool limits_virtual_objects() const { return max_virtual_speed > 0.0 || max_offset > 0.0; }
};

/// Reads `safety:` strictly into `limits`, for a graph on `axis_names`.
void read_safety_limits(const ConfigNode& node, const std::vector<std::string>& axis_names, SafetyLimits& limits,
                        Diagnostics& diagnostics);

}  // namespace mvdc
