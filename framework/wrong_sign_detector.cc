#include "framework/wrong_sign_detector.h"

#include <algorithm>
#include <cmath>

#include "framework/controller.h"

namespace mvdc {

WrongSignDetector::WrongSignDetector(const std::vector<std::string>& axis_names, double period, double window) {
  for (std::size_t a = 0; a < axis_names.size(); ++a) {
    if (axis_names[a] == "x" || axis_names[a] == "y" || axis_names[a] == "z")
      axes_.push_back(Axis{static_cast<int>(a)});
  }
  window_ = window > 0.0 ? std::max(1L, std::lround(window / period)) : 0;
  position_.assign(axes_.size() * static_cast<std::size_t>(window_), 0.0);
  force_.assign(position_.size(), 0.0);
  restart();
}

void WrongSignDetector::reset() {
  tripped_ = false;
  restart();
}

void WrongSignDetector::restart() {
  step_ = 0;
  slot_ = 0;
  mid_ = window_ > 0 ? static_cast<std::size_t>((window_ - window_ / 2) % window_) : 0;
  for (Axis& a : axes_) a = Axis{a.index};
}

void WrongSignDetector::track(Axis& a, double x, double f) {
  // the motion: a turning point is where the tool turned back by more than kTurn
  if (step_ == 0) {
    a.low = a.high = x;
  } else if (a.direction == 0) {
    if (x < a.low) a.low = x, a.low_step = step_;
    if (x > a.high) a.high = x, a.high_step = step_;
    if (x < a.high - kTurn) a.direction = -1, a.motion_start = a.high_step, a.extreme = x, a.extreme_step = step_;
    else if (x > a.low + kTurn) a.direction = 1, a.motion_start = a.low_step, a.extreme = x, a.extreme_step = step_;
  } else if ((x - a.extreme) * a.direction >= 0.0) {
    a.extreme = x;
    a.extreme_step = step_;
  } else if ((a.extreme - x) * a.direction > kTurn) {
    a.direction = -a.direction;
    a.motion_start = a.extreme_step;
    a.extreme = x;
    a.extreme_step = step_;
  }
  // the force: a drop below kDropRatio of its peak (or a change of sign) restarts the peak
  const int sign = f > 0.0 ? 1 : (f < 0.0 ? -1 : 0);
  const double m = std::abs(f);
  if (sign != a.force_sign || m < kDropRatio * a.peak) {
    if (a.peak >= kDropFloor) a.last_drop = step_;
    a.peak = m;
    a.force_sign = sign;
  } else {
    a.peak = std::max(a.peak, m);
  }
}

bool WrongSignDetector::update(const AxisVector& force, const AxisVector& tool, long periods) {
  if (tripped_ || !enabled()) return tripped_;
  if (periods <= 0) {
    restart();
    return false;
  }
  // the ring slots of W and W/2 steps ago: the force must grow, and the tool move, in each half
  const std::size_t slot = slot_, mid = mid_;
  for (std::size_t i = 0; i < axes_.size(); ++i) {
    Axis& a = axes_[i];
    const double x = tool[a.index], f = force[a.index];
    track(a, x, f);
    double& old_x = position_[i * static_cast<std::size_t>(window_) + slot];
    double& old_f = force_[i * static_cast<std::size_t>(window_) + slot];
    if (step_ >= window_ && a.direction != 0 && a.force_sign == a.direction) {
      const std::size_t m_at = i * static_cast<std::size_t>(window_) + mid;
      const double m = std::abs(f), before = std::max(0.0, old_f * a.direction);
      const double middle = std::max(0.0, force_[m_at] * a.direction), growth = std::sqrt(kGrowth);
      tripped_ = tripped_ ||
                 (m >= kMinForce && m >= growth * middle && middle >= growth * before &&
                  step_ - a.motion_start >= window_ && step_ - a.last_drop >= window_ &&
                  (x - position_[m_at]) * a.direction >= kTravel && (position_[m_at] - old_x) * a.direction >= kTravel);
    }
    old_x = x;  // W steps ago, next time this slot comes round
    old_f = f;
  }
  ++step_;
  const auto window = static_cast<std::size_t>(window_);
  slot_ = slot + 1 == window ? 0 : slot + 1;  // step_ % W, without a division
  mid_ = mid + 1 == window ? 0 : mid + 1;     // (step_ - W/2) mod W
  return tripped_;
}

// Inside Controller::step, before the virtual objects advance: once tripped, latched until
// reset(), zero torque (the robot keeps compensating its gravity); a position command holds the
// joint position of the step before the trip, at rest. The step then computes no command.
bool Controller::guard_force_sign(const RobotState& robot, const SensorSignals& sensors, long periods) {
  if (!state_.wrong_sign.update(sensors.force, robot.x, periods)) return false;
  ControlOutput& out = state_.output;
  out.faults |= kFaultWrongForceSign;
  out.task_force.setZero();
  out.torque.setZero();
  out.joint_velocity.setZero();
  state_.last_torque.setZero();
  return true;
}

}  // namespace mvdc
