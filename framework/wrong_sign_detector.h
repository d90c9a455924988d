// Force feedback of the wrong sign (kFaultWrongForceSign, docs/reliability.md). With the right
// sign, a tool that moves along the sensed force (away from the surface) relieves it after at most
// the sensor's dead time; with the sign flipped the controller drives the tool along the sensed
// force into the contact and the force grows without bound. Judged per axis x, y, z (the force the
// controller uses and the tool position, task frame), it trips when all of these hold:
//   - the tool has moved monotonically in one direction (turning back by less than kTurn) for at
//     least the window W (safety.wrong_sign_window), and by at least kTravel in each half of it;
//   - the force points the same way, is at least kMinForce, has grown by sqrt(kGrowth) in each
//     half of the last W (kGrowth over W: a step of the force that then stays does not count),
//     and has not dropped below kDropRatio of its running peak within the last W.
// With the right sign and a dead time D < W the motion condition implies the contact force has
// been falling for W - D, so it cannot trip (a push that keeps growing while the tool follows it,
// as in hand guiding above kMinForce, can). Positions, not velocities, measure the motion. O(1) a
// step (ring buffers of W periods, allocated at construction).
#pragma once

#include <string>
#include <vector>

#include "framework/types.h"

namespace mvdc {

class WrongSignDetector {
 public:
  static constexpr double kMinForce = 20.0;      ///< N, |F_a| at the trip
  static constexpr double kGrowth = 2.0;         ///< |F_a| growth over W (sqrt(2) over each half)
  static constexpr double kDropRatio = 0.9;      ///< |F_a| below this times its peak is a drop
  static constexpr double kDropFloor = 2.0;      ///< N, a peak below this never counts a drop
  static constexpr double kTurn = 5e-5;          ///< m, a turn back by more than this ends a motion
  static constexpr double kTravel = 1e-4;        ///< m, the least travel in each half of the last W
  static constexpr double kDefaultWindow = 0.1;  ///< s, safety.wrong_sign_window's default

  WrongSignDetector() = default;
  /// For a graph on `axis_names`, control period `period` (s), window `window` (s; 0: off).
  WrongSignDetector(const std::vector<std::string>& axis_names, double period, double window);

  bool enabled() const { return window_ > 0 && !axes_.empty(); }
  void reset();
  /// One step: `force` (N) and `tool` (m), graph axes, task frame; `periods` advanced (0: a step
  /// that cannot be judged, which restarts the judgement). Returns whether the fault is latched.
  bool update(const AxisVector& force, const AxisVector& tool, long periods);

  bool tripped() const { return tripped_; }
  long window_periods() const { return window_; }

 private:
  struct Axis {
    int index = 0;                 ///< graph axis
    int direction = 0;             ///< the current monotonic motion: +1, -1, 0 (not yet known)
    double extreme = 0.0;          ///< m, the farthest point of the current motion
    long extreme_step = 0;         ///< when it was reached
    double low = 0.0, high = 0.0;  ///< m, while the direction is unknown
    long low_step = 0, high_step = 0;
    long motion_start = 0;  ///< the step the current motion began (its turning point)
    double peak = 0.0;      ///< N, |F_a| since the last drop or sign change
    int force_sign = 0;
    long last_drop = 0;  ///< the step of the last drop
  };
  void restart();
  void track(Axis& axis, double x, double f);

  std::vector<Axis> axes_;
  long window_ = 0;
  bool tripped_ = false;
  long step_ = 0;                   ///< judged steps since the last restart
  std::size_t slot_ = 0, mid_ = 0;  ///< ring slots of W and W/2 steps ago
  std::vector<double> position_;    ///< ring buffers, window_ entries per axis: m
  std::vector<double> force_;       ///< N
};

}  // namespace mvdc
