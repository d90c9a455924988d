#include "framework/singularity_guard.h"

#include <algorithm>
#include <limits>

#include "framework/singularity.h"

namespace mvdc {

// the Jacobian for a manipulability computed only when read (an LU: ~20 times the copy)
void SingularityGuard::keep(const TaskJacobian& J) {
  jacobian_ = J;  // within its fixed capacity: no allocation
  measured_ = false;
}

double SingularityGuard::manipulability() const {
  if (!measured_) {
    manipulability_ = mvdc::manipulability(jacobian_);
    measured_ = true;
  }
  return manipulability_;
}

void SingularityGuard::reset(const RobotState& robot) {
  keep(robot.J);
  latched_ = false;
  torque_.setZero(robot.q.size());
  held_q_.setZero(robot.q.size());
}

void SingularityGuard::apply(const RobotState& robot, double min_manipulability, double max_torque_rate, double dt,
                             ControlOutput& out, JointVector& last_torque) {
  keep(robot.J);
  // NaN never trips: only a measured w below the limit
  if (!latched_ && min_manipulability > 0.0 && manipulability() < min_manipulability) {
    latched_ = true;
    held_q_ = robot.q;
  }
  if (!latched_) {
    torque_ = out.torque;  // the previous step's output, where a ramp to zero starts
    return;
  }
  out.faults |= kFaultSingularPose;
  out.task_force.setZero();
  if (out.position_command()) {
    out.joint_position = held_q_;
    out.joint_velocity.setZero();
    return;
  }
  // toward zero torque from the previous step's, by at most max_torque_rate * dt per step when set
  const double step = max_torque_rate > 0.0 ? max_torque_rate * dt : std::numeric_limits<double>::infinity();
  for (Eigen::Index j = 0; j < torque_.size(); ++j) torque_[j] = std::clamp(0.0, torque_[j] - step, torque_[j] + step);
  out.torque = torque_;
  last_torque = torque_;
}

}  // namespace mvdc
