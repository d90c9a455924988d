// The singular-pose guard of Controller::step (`safety.min_manipulability`, kFaultSingularPose;
// docs/reliability.md, "Singular poses"). Every step it measures the manipulability of the task
// Jacobian (an observable: Controller::manipulability(), the phase signal `manipulability`: computed
// when the limit is set or when someone reads it, from the step's Jacobian kept for that); once
// it falls below the limit the guard latches until reset() and replaces the command: a torque
// command goes to zero (at safety.max_torque_rate when set), a position command holds the joints
// where they were when it tripped, at rest. Preallocated, no allocation in apply().
#pragma once

#include <limits>

#include "framework/control_output.h"
#include "framework/robot_state.h"

namespace mvdc {

class SingularityGuard {
 public:
  /// Unlatched, with the manipulability of `robot`'s Jacobian.
  void reset(const RobotState& robot);
  /// After the step's command is made: measures w on robot.J (graph axes; w does not depend on a
  /// task frame's rotation), latches when `min_manipulability` > 0 and w < it, and while latched
  /// reports kFaultSingularPose and replaces `out`'s command. `max_torque_rate` (N*m/s, 0 = none)
  /// and `dt` (s) ramp the torque to zero; `last_torque` (the rate limit's memory) follows.
  void apply(const RobotState& robot, double min_manipulability, double max_torque_rate, double dt, ControlOutput& out,
             JointVector& last_torque);

  /// sqrt(det(J J^T)) of the last step (or reset), the axes' units (m^n for n translational axes).
  double manipulability() const;
  bool latched() const { return latched_; }

 private:
  void keep(const TaskJacobian& J);

  mutable double manipulability_ = std::numeric_limits<double>::quiet_NaN();
  mutable bool measured_ = true;  ///< manipulability_ is of jacobian_ (false: not computed yet)
  TaskJacobian jacobian_;         ///< the last step's task Jacobian (graph axes)
  bool latched_ = false;
  JointVector torque_;  ///< the torque commanded while latched, N*m
  JointVector held_q_;  ///< a position command's joints when it latched
};

}  // namespace mvdc
