#include "sim/force_sensor.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace mvdc::sim {

namespace {

[[noreturn]] void fail(const std::string& what) { throw std::invalid_argument("ForceSensor: " + what); }

std::string num(double v) {
  std::ostringstream s;
  s.precision(12);
  s << v;
  return s.str();
}

}  // namespace

ForceSensor::ForceSensor(const ForceSensorParams& params, double control_dt, int axes)
    : params_(params), axes_(axes), rng_(params.seed), noise_(0.0, 1.0) {
  if (!(control_dt > 0.0) || !std::isfinite(control_dt)) fail("control period must be > 0 s, got " + num(control_dt));
  if (axes < 1 || axes > kMaxAxes)
    fail("axes must be in 1.." + std::to_string(kMaxAxes) + ", got " + std::to_string(axes));

  const double T = params.dead_time;
  if (!std::isfinite(T) || T < 0.0) fail("dead time must be >= 0 s, got " + num(T));
  const double n = std::round(T / control_dt);
  if (std::abs(T - n * control_dt) > 1e-9) {
    fail("dead time " + num(T) + " s is not a multiple of the control period " + num(control_dt) +
         " s (within 1e-9 s); use e.g. " + num(std::max(1.0, n) * control_dt) + " s");
  }
  delay_steps_ = static_cast<int>(n);

  if (!std::isfinite(params.cutoff_hz) || params.cutoff_hz < 0.0)
    fail("cutoff_hz must be >= 0 Hz, got " + num(params.cutoff_hz));
  if (!std::isfinite(params.time_constant) || params.time_constant < 0.0) {
    fail("time_constant must be >= 0 s, got " + num(params.time_constant));
  }
  if (params.cutoff_hz > 0.0 && params.time_constant > 0.0) fail("set cutoff_hz or time_constant, not both");
  if (params.cutoff_hz > 0.0) tau_ = 1.0 / (2.0 * std::numbers::pi * params.cutoff_hz);
  if (params.time_constant > 0.0) tau_ = params.time_constant;
  alpha_ = tau_ > 0.0 ? -std::expm1(-control_dt / tau_) : 1.0;

  if (!std::isfinite(params.noise_std) || params.noise_std < 0.0)
    fail("noise_std must be >= 0 N, got " + num(params.noise_std));

  ring_.assign(static_cast<std::size_t>(delay_steps_), AxisVector::Zero(axes));
  filtered_.setZero(axes);
  output_.setZero(axes);
}

void ForceSensor::reset(const AxisVector& value) {
  if (value.size() != axes_)
    fail("reset value has " + std::to_string(value.size()) + " axes, expected " + std::to_string(axes_));
  for (AxisVector& v : ring_) v = value;
  head_ = 0;
  filtered_ = value;
  output_ = value;
}

const AxisVector& ForceSensor::update(const AxisVector& true_force) {
  if (true_force.size() != axes_) {
    fail("input has " + std::to_string(true_force.size()) + " axes, expected " + std::to_string(axes_));
  }
  // 1. dead time
  AxisVector delayed;
  if (delay_steps_ == 0) {
    delayed = true_force;
  } else {
    delayed = ring_[head_];
    ring_[head_] = true_force;
    head_ = (head_ + 1) % ring_.size();
  }
  // 2. first-order low-pass
  if (tau_ > 0.0) {
    filtered_ += alpha_ * (delayed - filtered_);
  } else {
    filtered_ = delayed;
  }
  // 3. noise
  output_ = filtered_;
  if (params_.noise_std > 0.0) {
    for (int i = 0; i < axes_; ++i) output_[i] += params_.noise_std * noise_(rng_);
  }
  return output_;
}

}  // namespace mvdc::sim
