// What one control step returns.
#pragma once

#include <cstdint>

#include "framework/types.h"

namespace mvdc {

/// Fault bits reported by a step (docs/realtime-api.md lists the safe behaviour of each).
enum Fault : std::uint32_t {
  kFaultNone = 0,
  kFaultBadPeriod = 1u << 0,         ///< dt not a positive multiple of the control period: virtual objects held
  kFaultBadRobotState = 1u << 1,     ///< wrong sizes or non-finite robot state: zero torque
  kFaultBadForceSignal = 1u << 2,    ///< wrong size or non-finite force: virtual objects held
  kFaultNonFiniteState = 1u << 3,    ///< a node or virtual force produced a non-finite value: held
  kFaultNonFiniteCommand = 1u << 4,  ///< a command node produced a non-finite value: zero torque
  kFaultStaleForce = 1u << 5,        ///< no new force sample for safety.max_force_age periods: virtual objects held
  kFaultBadProximity = 1u << 6,      ///< a proximity reading was NaN or negative: treated as no reading / 0
  kFaultPluginError = 1u << 7,       ///< a node or virtual force threw inside the step: its output zeroed / held
  kFaultPhaseTimeout = 1u << 8,      ///< the current phase outlasted its `timeout:`: its `on_fault:` phase entered
  /// the tool and its reference stayed at rest while the commanded task force exceeded the sensed force it balances by more than
  /// kUndeliveredForce for kUndeliveredPeriods periods (e.g. a reference beyond the arm's reach): zero torque
  /// from then until reset()
  kFaultCommandNotDelivered = 1u << 9,
  /// the force the controller uses kept growing while the tool moved along it for safety.wrong_sign_window
  /// (force feedback of the wrong sign, framework/wrong_sign_detector.h): zero torque from then until reset()
  kFaultWrongForceSign = 1u << 10,
  /// the sensed force exceeded safety.max_contact_force: its reaction (hold or retract) from then until reset()
  kFaultContactForceCap = 1u << 11,
  /// the task Jacobian's manipulability sqrt(det(J J^T)) fell below safety.min_manipulability: zero task force and
  /// torque (ramped at safety.max_torque_rate when set; a position command holds the joints), from then until reset()
  kFaultSingularPose = 1u << 12,
};

/// The criterion of kFaultCommandNotDelivered: |F_cmd + F_sensed| beyond this on some axis, N (world frame)
inline constexpr double kUndeliveredForce = 1000.0;
/// ... while the tool and the command nodes' references are at rest: each speed |dx| below this, m/s
inline constexpr double kUndeliveredStillSpeed = 1e-3;
/// ... for this many consecutive control steps
inline constexpr long kUndeliveredPeriods = 100;

/// Limit bits: a safety limit acted this step (not a fault; the command was shaped).
enum Limit : std::uint32_t {
  kLimitNone = 0,
  kLimitTorque = 1u << 0,         ///< a joint torque was saturated at safety.max_torque
  kLimitTorqueRate = 1u << 1,     ///< a joint torque change was limited by safety.max_torque_rate
  kLimitVirtualSpeed = 1u << 2,   ///< a virtual object's speed was clamped
  kLimitVirtualOffset = 1u << 3,  ///< a virtual object was pulled back to safety.max_offset from the tool
  kLimitJointPosition = 1u << 4,  ///< a joint position command was clamped at its joint limit (velocity zeroed)
  kLimitJointSpeed = 1u << 5,     ///< the joint velocity command was scaled down to the joint speed limit
  kLimitInputRejected = 1u << 6,  ///< Controller::set_input refused a value since the last step (nothing changed)
};

struct ControlOutput {
  AxisVector task_force;  ///< commanded force at the tool, N, world frame, graph axes
  JointVector torque;     ///< joint torque to add on top of the robot's gravity compensation, N*m
  /// Position interface, for arms that take joint positions rather than torques: a graph whose
  /// command node is a position command fills these (size = joints; rad or m, rad/s or m/s) and
  /// they are the command; a torque graph leaves them empty (size 0) and `torque` is the command.
  JointVector joint_position;
  JointVector joint_velocity;
  std::uint32_t faults = kFaultNone;  ///< Fault bits of this step
  std::uint32_t limits = kLimitNone;  ///< Limit bits of this step

  bool ok() const { return faults == kFaultNone; }
  /// Whether the command is the joint position and velocity (a position-interface graph).
  bool position_command() const { return joint_position.size() > 0; }
};

}  // namespace mvdc
