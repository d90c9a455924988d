// What one control step returns.
#pragma once

#include <cstdint>

#include "framework/types.h"

namespace mvdc {

/// Fault bits reported by a step (docs/realtime-api.md lists the safe behaviour of each).
enum Fault : std::uint32_t {
  kFaultNone = 0,
  kFaultBadPeriod = 1u << 0,        ///< dt not a positive multiple of the control period: virtual objects held
  kFaultBadRobotState = 1u << 1,    ///< wrong sizes or non-finite robot state: zero torque
  kFaultBadForceSignal = 1u << 2,   ///< wrong size or non-finite force: virtual objects held
  kFaultNonFiniteState = 1u << 3,   ///< a node or virtual force produced a non-finite value: held
  kFaultNonFiniteCommand = 1u << 4, ///< a command node produced a non-finite value: zero torque
};

struct ControlOutput {
  AxisVector task_force;  ///< commanded force at the tool, N, world frame, graph axes
  JointVector torque;     ///< joint torque to add on top of the robot's gravity compensation, N*m
  std::uint32_t faults = kFaultNone;  ///< Fault bits of this step

  bool ok() const { return faults == kFaultNone; }
};

}  // namespace mvdc
