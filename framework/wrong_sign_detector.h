// Force feedback of the wrong sign (kFaultWrongForceSign, docs/reliability.md): on some task axis
// the force the controller used keeps growing in magnitude above a threshold while the tool moves
// in its direction, for a run of consecutive control periods. With the right sign a growing
// contact force pushes the tool back (force and velocity opposite); with the sign flipped the
// controller drives the tool into the push that grows because of it (positive feedback).
// Allocation-free after construction.
#pragma once

#include <array>

#include "framework/types.h"

namespace mvdc {

class WrongSignDetector {
 public:
  /// |F| above this, N, counts (a contact force well beyond the gentle pressing of a task).
  static constexpr double kForceThreshold = 20.0;
  /// This long aligned and growing, s, trips it (25 periods at 1 kHz).
  static constexpr double kDuration = 0.025;

  WrongSignDetector() = default;
  /// `period`: the control period, s (> 0).
  explicit WrongSignDetector(double period);

  /// Clears every axis's count (Controller::reset).
  void reset();
  /// One advanced control period: `force` the force used (N) and `velocity` the tool's (m/s or
  /// rad/s), same axes and frame. An axis counts when F_a v_a > 0, |F_a| > kForceThreshold and
  /// |F_a| exceeds its value of the previous period; any other period restarts its count. Returns
  /// true once some axis has counted `periods()` periods in a row (and on every call after, until
  /// reset()).
  bool update(const AxisVector& force, const AxisVector& velocity);

  bool tripped() const { return tripped_; }
  long periods() const { return periods_; }
  /// Consecutive aligned, growing periods of axis `a` so far.
  long count(int a) const { return count_[static_cast<std::size_t>(a)]; }

 private:
  long periods_ = 1;
  std::array<long, kMaxAxes> count_{};
  std::array<double, kMaxAxes> last_magnitude_{};  ///< |F_a| of the previous period, N
  bool tripped_ = false;
};

}  // namespace mvdc
