// Wrist force/torque sensor conditioning: a graph's `sensor:` section (SensorConditioning, built
// once) and the per-step conditioning of the raw reading into the graph's force (WrenchConditioner,
// preallocated, allocation-free).
//
// Frames: s the sensor, t the tool (RobotState::orientation is R_wt), w the world. R_ts is
// `sensor.frame`, R_ws = R_wt R_ts. A wrench is (fx, fy, fz, tx, ty, tz), N and N*m. Per reading:
//
//   w  = sign * reading - bias - (f_g, c x f_g),  f_g = m R_ws^T g   (sensor frame, moments about its origin)
//   w.moment -= r x w.force                                          (moments about tool_point r)
//   y += alpha (w - y)                                                (low_pass, per control period)
//   y' = deadband(y)                                                  (per component)
//   force on the graph's axes = (R_ws y'.force, R_ws y'.moment) taken at x, y, z, rx, ry, rz
//
// A tare averages `samples` readings of sign * reading - tool wrench (sensor frame) into the bias.
#pragma once

#include <array>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "framework/types.h"

namespace mvdc {

/// The `sensor:` section of a graph, as built (immutable).
struct SensorConditioning {
  bool enabled = false;  ///< the graph has a `sensor:` section
  double sign = 1.0;     ///< +1: environment_on_tool; -1: tool_on_environment (the reading is negated)
  std::string sign_name = "environment_on_tool";
  bool frame_given = false;
  Eigen::Matrix3d frame = Eigen::Matrix3d::Identity();  ///< R_ts, the sensor frame in the tool frame
  std::string frame_description;                        ///< as given, for listings
  Wrench bias = Wrench::Zero();                         ///< sensor frame, N and N*m, after the sign
  long tare_samples = 0;                                ///< 0: no tare
  bool has_tool = false;
  double tool_mass = 0.0;                                         ///< kg
  Eigen::Vector3d tool_center_of_mass = Eigen::Vector3d::Zero();  ///< m, sensor frame
  Eigen::Vector3d gravity{0.0, 0.0, -9.81};                       ///< m/s^2, world frame
  Eigen::Vector3d tool_point = Eigen::Vector3d::Zero();           ///< m, sensor frame
  bool has_low_pass = false;
  double cutoff_frequency = 0.0;  ///< Hz
  double alpha = 1.0;             ///< per control period: 1 - exp(-period / tau), tau = 1 / (2 pi f_c)
  bool has_deadband = false;
  double deadband_force = 0.0;   ///< N
  double deadband_moment = 0.0;  ///< N*m
  /// For each graph axis, its component of the world wrench: x, y, z -> 0..2, rx, ry, rz -> 3..5.
  std::vector<int> axis_component;
  SourceMark mark;
};

/// Reads `sensor:` (framework/graph_keys.cc, sensor_keys and its mappings) for a graph on
/// `axis_names` with control period `period` (s). Reports every error located; returns a section
/// that is not enabled when there is one.
SensorConditioning read_sensor_conditioning(const ConfigNode& node, const std::vector<std::string>& axis_names,
                                            double period, Diagnostics& diagnostics);

/// The run-time state of the conditioning: the bias in use, a tare in progress, the low-pass state.
/// Sized at construction; nothing allocates after it.
class WrenchConditioner {
 public:
  enum class Result {
    kForce,     ///< `force` holds the conditioned force
    kTaring,    ///< a tare took this reading (or is running): no force this step
    kBadInput,  ///< the reading is not finite: nothing taken, no force this step
  };

  WrenchConditioner() = default;
  explicit WrenchConditioner(const SensorConditioning& spec) : spec_(&spec) {}

  /// The bias of the section, the low-pass at 0, and a tare started when the section has `tare:`.
  void reset();
  /// Starts a new tare (with `tare:`; otherwise nothing): the current bias stays until it completes.
  void start_tare();
  bool taring() const { return tare_remaining_ > 0; }
  /// The bias in use, sensor frame, N and N*m (after the sign).
  const Wrench& bias() const { return bias_; }

  /// One reading (`reading`, sensor frame) with the tool orientation R_wt (`tool`, a unit
  /// quaternion, normalised here): the force on the graph's axes, world frame, into `force`
  /// (sized to the graph's axes; zero while taring). The low-pass advances `periods` control
  /// periods with this reading (0: it holds). No allocation.
  Result condition(const Wrench& reading, const Eigen::Quaterniond& tool, long periods, AxisVector& force);

  /// The compensated wrench, sensor frame, moments about the sensor origin, before the bias:
  /// sign * reading - tool wrench at the orientation R_ws (what a tare averages).
  Wrench unbiased(const Wrench& reading, const Eigen::Matrix3d& r_ws) const;

 private:
  const SensorConditioning* spec_ = nullptr;
  Wrench bias_ = Wrench::Zero();
  Wrench filtered_ = Wrench::Zero();
  Wrench tare_sum_ = Wrench::Zero();
  long tare_remaining_ = 0;  ///< readings still to take; 0: no tare running
};

}  // namespace mvdc
