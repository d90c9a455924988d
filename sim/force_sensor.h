// Simulated force sensor on the task axes: true force -> dead time -> first-order low-pass ->
// Gaussian noise (in that order). Updated once per control period; allocation-free after
// construction.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "framework/types.h"

namespace mvdc::sim {

/// Which contact force the sensor samples at control instant t_k (applied by Simulation; the
/// sensor chain itself only sees the values it is fed). docs/scenarios.md, loop timing.
enum class ForceSampling {
  /// The force of the physics step that ended at t_k. A step's penalty comes from the state at
  /// its start, so this is the contact at t_k - dt/substeps: one physics step older than the robot
  /// state read at t_k (the default; every published number of docs/reproduction.md uses it).
  kPreviousStep,
  /// The force at the state of t_k itself (the force the next physics step applies): the sample a
  /// real sensor read at t_k gives. The loop's latency is then the dead time alone.
  kControlInstant,
};

struct ForceSensorParams {
  double dead_time = 0.0;      ///< T, s: a non-negative multiple of the control period (within 1e-9 s)
  double cutoff_hz = 0.0;      ///< low-pass cutoff f_c, Hz (tau = 1 / (2 pi f_c)); 0 = no filter
  double time_constant = 0.0;  ///< or the low-pass time constant tau, s; 0 = no filter. Set at most one.
  double noise_std = 0.0;      ///< standard deviation of the additive Gaussian noise, N, every axis
  std::uint64_t seed = 0;      ///< noise seed (std::mt19937_64): same seed, same noise
  ForceSampling sample = ForceSampling::kPreviousStep;  ///< sensors.force.sample
};

class ForceSensor {
 public:
  /// control_dt: s (> 0); axes: task axes (1..kMaxAxes). Throws std::invalid_argument on a bad
  /// parameter, e.g. a dead time that is not a multiple of control_dt.
  ForceSensor(const ForceSensorParams& params, double control_dt, int axes);

  /// Feeds the true force of this control instant (N, the environment ON the end-effector, task
  /// axes) and returns the sensor output of this instant:
  ///   d_k = u_{k-n}, n = T / dt (the delay line starts filled with reset()'s value, default 0);
  ///   y_k = y_{k-1} + (1 - exp(-dt/tau)) (d_k - y_{k-1})  (exact first-order lag for a ZOH input);
  ///   out_k = y_k + noise_k.
  const AxisVector& update(const AxisVector& true_force);
  const AxisVector& output() const { return output_; }

  /// Fills the delay line and the filter state with `value` (noise-free output = value).
  void reset(const AxisVector& value);

  int axes() const { return axes_; }
  int delay_steps() const { return delay_steps_; }
  double time_constant() const { return tau_; }  ///< s, 0 = no filter
  const ForceSensorParams& params() const { return params_; }

 private:
  ForceSensorParams params_;
  int axes_;
  int delay_steps_ = 0;
  double tau_ = 0.0;
  double alpha_ = 1.0;            // 1 - exp(-dt/tau), 1 without filter
  std::vector<AxisVector> ring_;  // delay line, delay_steps_ entries
  std::size_t head_ = 0;
  AxisVector filtered_;
  AxisVector output_;
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
};

}  // namespace mvdc::sim
