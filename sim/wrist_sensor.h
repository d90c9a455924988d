// Simulated 6-axis wrist force/torque sensor between the flange and a tool body with mass: what
// it reads is the wrench the TOOL exerts ON THE SENSOR, in the sensor frame, which turns with the
// flange. With the tool a rigid point mass m at c (sensor frame), the contact force F_c (of the
// environment on the tool, world) acting at the contact point p, and the tool CoM's acceleration
// a_c (world), Newton's law for the tool gives (sensor frame, R_ws the sensor frame in the world)
//   F = R_ws^T (F_c + m g - m a_c)
//   M = r_p x R_ws^T F_c + R_ws^T M_c + c x R_ws^T (m g - m a_c)
//                              (about the sensor origin; r_p = p in the sensor frame; M_c the contact's
//                              moment about p, a disc tool's; a point mass: no I alpha)
// That wrench goes through the dead time and the first-order low-pass of ForceSensor (on 6 axes),
// then the electronics add a constant bias, a drift growing linearly with time and Gaussian noise:
//   reading_k = lowpass(delay(w))_k + bias + drift t_k + noise_k,  t_k = k dt (k = 0 at reset()).
// Allocation-free after construction.
#pragma once

#include <cstdint>
#include <random>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include "framework/types.h"
#include "sim/force_sensor.h"

namespace mvdc::sim {

struct WristSensorParams {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();         ///< the sensor frame in the tool-link frame (R_ts)
  Eigen::Vector3d position = Eigen::Vector3d::Zero();             ///< the sensor origin in the tool-link frame, m
  double tool_mass = 0.0;                                         ///< kg, the tool body beyond the sensor
  Eigen::Vector3d tool_center_of_mass = Eigen::Vector3d::Zero();  ///< m, sensor frame
  Wrench bias = Wrench::Zero();                                   ///< N, N*m, sensor frame: added to every reading
  Wrench drift = Wrench::Zero();  ///< N/s, N*m/s, sensor frame: bias growth per second since reset()
  double noise_std = 0.0;         ///< N, std of the Gaussian noise on each force axis
  double moment_noise_std = 0.0;  ///< N*m, std of the Gaussian noise on each moment axis
  std::uint64_t seed = 0;         ///< noise seed (std::mt19937_64): same seed, same noise
  double dead_time = 0.0;         ///< s, a multiple of the control period (ForceSensor)
  double time_constant = 0.0;     ///< s, first-order low-pass; 0 = no filter (ForceSensor)
};

/// The tool's motion and the contact at one control instant, world frame.
struct WristKinematics {
  Eigen::Matrix3d tool_rotation = Eigen::Matrix3d::Identity();  ///< R_wt, the tool-link frame in the world
  Eigen::Vector3d tool_origin = Eigen::Vector3d::Zero();        ///< the tool-link origin, m
  Eigen::Vector3d contact_force = Eigen::Vector3d::Zero();      ///< N, of the environment on the tool
  Eigen::Vector3d contact_point = Eigen::Vector3d::Zero();      ///< m, where it acts (the tool point)
  Eigen::Vector3d contact_moment = Eigen::Vector3d::Zero();     ///< N*m, its moment about contact_point (a disc's)
  Eigen::Vector3d com_acceleration = Eigen::Vector3d::Zero();   ///< m/s^2, of the tool's CoM
};

class WristSensor {
 public:
  /// control_dt: s (> 0); gravity: m/s^2, world. Throws std::invalid_argument on a bad parameter
  /// (negative mass or noise, a rotation that is not one, a dead time that is not a multiple of
  /// control_dt, anything not finite).
  WristSensor(const WristSensorParams& params, double control_dt, const Eigen::Vector3d& gravity);

  /// The sensor frame in the world (R_wt R_ts) and its origin, m.
  Eigen::Matrix3d sensor_rotation(const WristKinematics& k) const { return k.tool_rotation * params_.rotation; }
  Eigen::Vector3d sensor_origin(const WristKinematics& k) const {
    return k.tool_origin + k.tool_rotation * params_.position;
  }
  /// The tool's CoM in the world, m.
  Eigen::Vector3d tool_center_of_mass_world(const WristKinematics& k) const;
  /// The noise-free, undelayed, unbiased wrench of the tool on the sensor (sensor frame, N, N*m).
  Wrench true_wrench(const WristKinematics& k) const;

  /// One control period: the reading of this instant (the period's time advances by dt first).
  const Wrench& update(const WristKinematics& k);
  /// Time 0 again; the delay line and the filter hold true_wrench(k) (the reading of a sensor that
  /// has been there for ever, plus bias and noise).
  const Wrench& reset(const WristKinematics& k);
  const Wrench& reading() const { return reading_; }

  const WristSensorParams& params() const { return params_; }
  double time() const { return static_cast<double>(samples_) * dt_; }  ///< s since reset()

 private:
  const Wrench& finish(const AxisVector& filtered);

  WristSensorParams params_;
  double dt_;
  Eigen::Vector3d gravity_;
  ForceSensor chain_;  // dead time and low-pass on the 6 axes, without noise (added here)
  long samples_ = 0;
  Wrench reading_ = Wrench::Zero();
  std::mt19937_64 rng_;
  std::normal_distribution<double> noise_;
};

}  // namespace mvdc::sim
