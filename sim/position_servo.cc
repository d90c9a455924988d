#include "sim/position_servo.h"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace mvdc::sim {

PositionServo::PositionServo(const PositionServoParams& params, double control_period, int joints,
                             MassMatrix mass_matrix)
    : params_(params), omega_(2.0 * std::numbers::pi * params.bandwidth), joints_(joints),
      mass_matrix_(std::move(mass_matrix)) {
  if (!(params.bandwidth > 0.0)) throw std::invalid_argument("position servo: the bandwidth must be positive");
  if (!(params.damping_ratio >= 0.0))
    throw std::invalid_argument("position servo: the damping ratio must be non-negative");
  if (!(control_period > 0.0)) throw std::invalid_argument("position servo: the control period must be positive");
  if (joints <= 0 || joints > kMaxJoints) throw std::invalid_argument("position servo: bad joint count");
  if (!mass_matrix_) throw std::invalid_argument("position servo: no mass matrix");
  const double periods = params.dead_time / control_period;
  if (!(params.dead_time >= 0.0) || std::abs(periods - std::round(periods)) > 1e-9 * std::max(1.0, periods)) {
    throw std::invalid_argument("position servo: the dead time " + std::to_string(params.dead_time) +
                                " s is not a whole number of control periods");
  }
  delay_ = static_cast<int>(std::lround(periods));
  positions_.assign(static_cast<std::size_t>(delay_ + 1), JointVector::Zero(joints));
  velocities_.assign(static_cast<std::size_t>(delay_ + 1), JointVector::Zero(joints));
  due_position_.setZero(joints);
  due_velocity_.setZero(joints);
  torque_.setZero(joints);
}

void PositionServo::reset(const JointVector& q) {
  for (std::size_t k = 0; k < positions_.size(); ++k) {
    positions_[k] = q;
    velocities_[k].setZero(joints_);
  }
  next_ = 0;
  due_position_ = q;
  due_velocity_.setZero(joints_);
  torque_.setZero(joints_);
}

const JointVector& PositionServo::step(const JointVector& q_cmd, const JointVector& dq_cmd, const JointVector& q,
                                       const JointVector& dq) {
  // the ring holds the last delay_ + 1 commands: the slot after the one written now was written
  // delay_ periods ago (with no delay it is the one written now)
  positions_[next_] = q_cmd;
  velocities_[next_] = dq_cmd;
  next_ = (next_ + 1) % positions_.size();
  due_position_ = positions_[next_];
  due_velocity_ = velocities_[next_];
  const JointVector acceleration =
      omega_ * omega_ * (due_position_ - q) + 2.0 * params_.damping_ratio * omega_ * (due_velocity_ - dq);
  torque_ = mass_matrix_(q) * acceleration;
  return torque_;
}

}  // namespace mvdc::sim
