// The contact force's path to the virtual forces, as the analysis models it (docs/analysis.md,
// "Linear model", sensor): the sensor the controller reads — `sensors.force`, or `sensors.wrist`
// when the graph's `sensor:` section conditions its reading — with its dead time and first-order
// low-pass, then the conditioning's own `low_pass` (a second first-order stage) and `deadband`
// (linearised at the operating force: slope 1 outside the band, 0 inside), and its `sign`.
#pragma once

#include <string>
#include <vector>

#include "analysis/robot_at_point.h"
#include "framework/types.h"
#include "scenario/scenario.h"

namespace mvdc::analysis {

struct SensorChain {
  bool wrist = false;  ///< the controller reads sensors.wrist through its `sensor:` section
  std::string
      dead_time_key;  ///< the key of the loop's sensor dead time: sensors.force.dead_time or sensors.wrist.dead_time
  double dead_time = 0.0;         ///< s, that sensor's dead time
  int dead_time_samples = 0;      ///< control periods
  double sensor_tau = 0.0;        ///< s, the sensor's first-order low-pass (0: none)
  double tool_mass = 0.0;         ///< kg, the wrist sensor's tool: the reading has its inertial force -m a
  double conditioning_tau = 0.0;  ///< s, the `sensor:` section's low_pass (0: none)
  double conditioning_alpha =
      1.0;  ///< its update per control period, 1 - exp(-period / tau), as the conditioner runs it
  std::vector<std::string> notes;  ///< what the chain is, for the analysis' notes
};

/// The chain of a loaded case (the deadband's slope needs the operating point: sensor_gain).
SensorChain sensor_chain(const sim::ScenarioCase& c);

/// The sensor the controller reads, "force" or "wrist" (sensors.NAME), and the key and value of its
/// dead time (what `stability-map --delay` sets and the margin warnings point at).
std::string loop_sensor(const sim::ScenarioCase& c);
std::string loop_dead_time_key(const sim::ScenarioCase& c);
double loop_sensor_dead_time(const sim::ScenarioCase& c);

/// The conditioning's static gain on the task axes at the operating sensed force `sensed` (N, task
/// axes) with the robot at `robot`: sign * S^T P R_ws G R_ws^T P^T S, G the deadband's slope per
/// sensor-frame component (1 outside the band, 0 inside: a component the deadband reads as 0 at
/// the operating point is inside), P the graph's axes of the world wrench, S the task frame.
/// Empty (the identity) without a `sensor:` section, or with one without deadband and sign +1.
/// Appends a note on the deadband's linearisation to `notes`.
AxisMatrix sensor_gain(const sim::ScenarioCase& c, const RobotAtPoint& robot, const AxisVector& sensed,
                       std::vector<std::string>& notes);

}  // namespace mvdc::analysis
