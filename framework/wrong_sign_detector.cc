#include "framework/wrong_sign_detector.h"

#include <algorithm>
#include <cmath>

namespace mvdc {

WrongSignDetector::WrongSignDetector(double period) : periods_(std::max(1L, std::lround(kDuration / period))) {}

void WrongSignDetector::reset() {
  count_.fill(0);
  last_magnitude_.fill(0.0);
  tripped_ = false;
}

bool WrongSignDetector::update(const AxisVector& force, const AxisVector& velocity) {
  const int axes = static_cast<int>(std::min(force.size(), velocity.size()));
  for (int a = 0; a < axes; ++a) {
    const auto i = static_cast<std::size_t>(a);
    const double magnitude = std::abs(force[a]);
    const bool aligned = force[a] * velocity[a] > 0.0;
    const bool growing = magnitude > kForceThreshold && magnitude > last_magnitude_[i];
    count_[i] = aligned && growing ? count_[i] + 1 : 0;
    last_magnitude_[i] = magnitude;
    if (count_[i] >= periods_) tripped_ = true;
  }
  return tripped_;
}

}  // namespace mvdc
