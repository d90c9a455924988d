// `mvdc check-signs LOG.csv --graph G` (docs/hardware.md, "Checking signs and frames"): a short log
// of pushing the tool by hand (the arm compliant: gravity compensation, or the graph itself)
// replayed through the graph, and on each linear axis whether the force the controller used (the
// conditioned force, world frame) follows the push, naming the likely mistake when it does not.
//
// The push on axis b is the tool's displacement dx_b from the first row after a tare; the force
// of the environment (the hand) on the tool points where the tool went, so with the right sign
// f_a follows dx_a: the graph yields to the push and its restoring force opposes it. Per pair
// (a, b) the normalised correlation C_ab = sum f_a dx_b / sqrt(sum f_a^2 sum dx_b^2) (-1..1)
// says which push each force follows: C_aa near +1 is right, near -1 the wrong sign, and C_ab
// (b != a) the largest a frame rotation (the sensor frame, or the robot's force estimate's frame).
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "framework/graph.h"
#include "tools/replay_log.h"

namespace mvdc::sim {

inline constexpr double kMinPush = 0.002;       ///< m: an axis pushed less far is "not pushed"
inline constexpr double kMinPushForce = 1.0;    ///< N: a force smaller on a pushed axis is "no force"
inline constexpr double kMinCorrelation = 0.7;  ///< |C| below this: "unclear"

struct AxisSignCheck {
  enum class Verdict { kRight, kWrongSign, kOtherAxis, kNoForce, kUnclear, kNotPushed };
  std::string axis;
  Verdict verdict = Verdict::kNotPushed;
  double push = 0.0;                 ///< m, the largest |dx| on this axis
  double largest_force = 0.0;        ///< N, the largest |f| on this axis
  double correlation = 0.0;          ///< C_aa
  int follows = -1;                  ///< kOtherAxis: the pushed axis (index into the checked axes) this force follows
  double follows_correlation = 0.0;  ///< its C_ab (the sign says + or - that axis)
};

struct SignCheck {
  std::vector<AxisSignCheck> axes;  ///< the graph's linear axes, in the graph's order
  std::size_t rows = 0;             ///< rows compared (after the tare)
  bool right() const;               ///< at least one axis pushed, and every pushed axis kRight
};

/// Replays `log` through `graph` and checks every linear axis. Throws LogError for a log the
/// graph cannot run on.
SignCheck check_signs(const ReplayLog& log, std::shared_ptr<const Graph> graph);

/// What `mvdc check-signs` prints: one line per axis, then the likely mistake.
std::string sign_check_report(const std::string& log, const SignCheck& check);

}  // namespace mvdc::sim
