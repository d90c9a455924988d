// A synthetic closed loop for controller tests: a point mass (kg per axis, J = I, no gravity) on a
// spring floor, under a graph's torque, its force sensor a whole number of periods late. The
// floor's top is at z = floor_z (last axis); it pushes up with stiffness * penetration + damping *
// penetration rate (N, never pulling).
#pragma once

#include <array>
#include <cmath>

#include "tests/support/controller_fixtures.h"

namespace mvdc::test {

class PointMassOnFloor {
 public:
  static constexpr int kMaxDelay = 64;  // periods

  /// `x0`: initial position (m, graph axes), at rest; `delay`: sensor dead time in periods.
  PointMassOnFloor(const AxisVector& x0, double mass, double floor_z, double stiffness, double damping, int delay)
      : mass_(mass), floor_z_(floor_z), stiffness_(stiffness), damping_(damping), delay_(delay), robot_(fake_robot(x0)),
        sensors_(static_cast<int>(x0.size())) {
    robot_.q = x0;
    robot_.has_task_inertia = true;
    robot_.task_inertia = AxisMatrix::Identity(x0.size(), x0.size()) * mass;
    for (AxisVector& f : history_) f.setZero(x0.size());
    sensors_.force.setZero(x0.size());
  }

  const RobotState& robot() const { return robot_; }
  RobotState& robot() { return robot_; }
  const SensorSignals& sensors() const { return sensors_; }
  /// The true contact force now, N (on the tool, +z up).
  AxisVector contact_force() const {
    AxisVector f = AxisVector::Zero(robot_.x.size());
    const Eigen::Index z = robot_.x.size() - 1;
    const double penetration = floor_z_ - robot_.q[z];
    if (penetration > 0.0) f[z] = std::max(0.0, stiffness_ * penetration - damping_ * robot_.dq[z]);
    return f;
  }

  /// Integrates one period dt (s) under `torque` (= task force, J = I), in `substeps` steps of
  /// semi-implicit Euler, then samples the sensor (delayed).
  void advance(const JointVector& torque, double dt, int substeps = 10) {
    const double h = dt / substeps;
    for (int s = 0; s < substeps; ++s) {
      const AxisVector a = (torque + contact_force()) / mass_;
      robot_.dq += h * a;
      robot_.q += h * robot_.dq;
    }
    robot_.x = robot_.q;
    robot_.dx = robot_.dq;
    history_[static_cast<std::size_t>(count_ % kMaxDelay)] = contact_force();
    ++count_;
    const long sample = count_ - 1 - delay_;
    if (sample >= 0) sensors_.force = history_[static_cast<std::size_t>(sample % kMaxDelay)];
    ++sensors_.force_sample;
  }

 private:
  double mass_, floor_z_, stiffness_, damping_;
  long delay_;
  long count_ = 0;
  RobotState robot_;
  SensorSignals sensors_;
  std::array<AxisVector, kMaxDelay> history_;
};

}  // namespace mvdc::test
