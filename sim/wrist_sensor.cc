#include "sim/wrist_sensor.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

#include <Eigen/LU>

namespace mvdc::sim {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("WristSensor: " + what); }

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

ForceSensorParams chain_params(const WristSensorParams& p) {
  ForceSensorParams f;
  f.dead_time = p.dead_time;
  f.time_constant = p.time_constant;
  return f;  // no noise: the wrist sensor adds its own, per force and moment axis
}

AxisVector as_axes(const Wrench& w) {
  AxisVector v(6);
  for (int i = 0; i < 6; ++i) v[i] = w[i];
  return v;
}

}  // namespace

WristSensor::WristSensor(const WristSensorParams& params, double control_dt, const Eigen::Vector3d& gravity)
    : params_(params), dt_(control_dt), gravity_(gravity), chain_(chain_params(params), control_dt, 6),
      rng_(params.seed), noise_(0.0, 1.0) {
  const Eigen::Matrix3d& R = params.rotation;
  if (!R.allFinite() || !(R.transpose() * R).isIdentity(1e-9) || !(std::abs(R.determinant() - 1.0) < 1e-9))
    fail("the sensor frame's rotation is not a rotation matrix");
  if (!params.position.allFinite()) fail("the sensor position is not finite");
  if (!std::isfinite(params.tool_mass) || params.tool_mass < 0.0)
    fail("tool mass must be >= 0 kg, got " + num(params.tool_mass));
  if (!params.tool_center_of_mass.allFinite()) fail("the tool's centre of mass is not finite");
  if (!params.bias.allFinite()) fail("the bias is not finite");
  if (!params.drift.allFinite()) fail("the drift is not finite");
  if (!std::isfinite(params.noise_std) || params.noise_std < 0.0)
    fail("noise_std must be >= 0 N, got " + num(params.noise_std));
  if (!std::isfinite(params.moment_noise_std) || params.moment_noise_std < 0.0)
    fail("moment_noise_std must be >= 0 N*m, got " + num(params.moment_noise_std));
  if (!gravity.allFinite()) fail("gravity is not finite");
}

Eigen::Vector3d WristSensor::tool_center_of_mass_world(const WristKinematics& k) const {
  return sensor_origin(k) + sensor_rotation(k) * params_.tool_center_of_mass;
}

Wrench WristSensor::true_wrench(const WristKinematics& k) const {
  const Eigen::Matrix3d R_ws = sensor_rotation(k);
  const Eigen::Vector3d f_contact = R_ws.transpose() * k.contact_force;  // sensor frame
  const Eigen::Vector3d f_tool = R_ws.transpose() * (params_.tool_mass * (gravity_ - k.com_acceleration));
  const Eigen::Vector3d r_p = R_ws.transpose() * (k.contact_point - sensor_origin(k));
  Wrench w;
  w.head<3>() = f_contact + f_tool;
  w.tail<3>() = r_p.cross(f_contact) + params_.tool_center_of_mass.cross(f_tool);
  // a disc's contact moment about the contact point (a point tool has none: its sum is skipped)
  if (!k.contact_moment.isZero(0.0)) w.tail<3>() += R_ws.transpose() * k.contact_moment;
  return w;
}

const Wrench& WristSensor::finish(const AxisVector& filtered) {
  const double t = time();
  for (int i = 0; i < 6; ++i) {
    const double std = i < 3 ? params_.noise_std : params_.moment_noise_std;
    reading_[i] = filtered[i] + params_.bias[i] + params_.drift[i] * t;
    if (std > 0.0) reading_[i] += std * noise_(rng_);
  }
  return reading_;
}

const Wrench& WristSensor::update(const WristKinematics& k) {
  ++samples_;
  return finish(chain_.update(as_axes(true_wrench(k))));
}

const Wrench& WristSensor::reset(const WristKinematics& k) {
  samples_ = 0;
  chain_.reset(as_axes(true_wrench(k)));
  return finish(chain_.output());
}

}  // namespace mvdc::sim
