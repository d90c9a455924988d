// What the controller reads of its sensors each control step (hardware-neutral).
#pragma once

#include <array>
#include <cstdint>
#include <limits>

#include "framework/types.h"

namespace mvdc {

/// Sensed signals at one control instant.
///
/// Force sign convention (docs/architecture.md): `force` is the force that the ENVIRONMENT exerts
/// ON the end-effector, world frame, on the graph's task axes. Pressing down on a floor reads
/// force.z > 0. A robot that reports the force it applies to the environment (Franka's
/// O_F_ext_hat_K) must be negated once by its adapter before it reaches the controller.
struct SensorSignals {
  AxisVector force;  ///< N, size = task axes
  /// Proximity distances in m along each channel's direction; +infinity means nothing in range.
  std::array<double, kMaxProximityChannels> proximity;
  /// Increments with every new force sample (0 = not counted). With safety.max_force_age set, a
  /// counter that stops changing for that many periods makes the force stale.
  std::uint64_t force_sample = 0;
  /// The raw wrist force/torque sensor reading in the SENSOR frame (which turns with the flange):
  /// (fx, fy, fz, tx, ty, tz), N and N*m, as the sensor reports it: its bias, the tool's weight and
  /// the sensor's own sign convention included. Read only by a graph with a `sensor:` section,
  /// which derives the task force from it and the tool orientation (RobotState::orientation) and
  /// ignores `force`; a graph without one reads `force` and ignores this.
  Wrench wrench = Wrench::Zero();

  SensorSignals() { proximity.fill(std::numeric_limits<double>::infinity()); }
  explicit SensorSignals(int axes) : SensorSignals() { force.setZero(axes); }
};

}  // namespace mvdc
