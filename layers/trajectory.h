// `trajectory`: a time-parametrised reference in task space, the root of a chain of virtual objects
// that moves (docs/tasks.md, "Moving references").
//
// The path starts at `start` (default: the tool position at reset) at t = 0 and passes through its
// waypoints, each reached at its `time` (s after the reset) or after its segment's `duration` (s).
// Segments are `linear` (constant velocity, no acceleration) or `min_jerk` (a quintic per segment,
// at rest at each waypoint: position, velocity and acceleration continuous). After the last
// waypoint the path holds there, or with `loop` runs the waypoints again from the last one (the
// segment back to the first waypoint takes the first waypoint's duration).
//
// Every period sets x, dx, ddx from the time n * T (n periods since the reset, kept in the state:
// no accumulated rounding). The input `goal` = [position..., duration] replaces the path by one
// quintic from the current x, dx, ddx to rest at `position` over `duration` (> 0; a goal with
// duration <= 0 is ignored and the input keeps its previous value).
#pragma once

#include <vector>

#include "framework/registry.h"

namespace mvdc {

class Trajectory final : public Node {
 public:
  enum class Interpolation { kLinear, kMinJerk };
  using Waypoint = PathWaypoint;

  /// `start`: empty for "the tool at reset". `period`: the control period, s.
  Trajectory(std::vector<Waypoint> waypoints, AxisVector start, Interpolation interpolation, bool loop, int axes,
             double period);

  std::size_t state_size() const override;
  void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const override;
  void advance(const NodeMotion* reference, const AxisVector& force, double dt, NodeMotion& self,
               std::span<double> state) const override;
  std::vector<std::pair<std::string, std::string>> derived_values() const override;
  std::optional<NodeLinearModel> linear_model() const override;

  std::vector<InputDecl> inputs() const override;
  void read_input(int index, std::span<const double> state, std::span<double> out) const override;
  void write_input(int index, std::span<const double> values, NodeMotion& self, std::span<double> state) const override;

  /// Done (the phases' `trajectory_done`): at the last waypoint without `loop`, or at the end of
  /// a `goal` segment; a looping path without a goal never ends.
  bool has_end() const override { return true; }
  bool reached_end(std::span<const double> state) const override;

  const std::vector<Waypoint>* waypoints() const override { return &waypoints_; }

 private:
  /// The waypoint path at `t` s after the reset, from `start` (node axes).
  void path_at(double t, const double* start, NodeMotion& m) const;
  /// The goal segment (coefficients in the state) at `t` s after it began.
  void goal_at(double t, std::span<const double> state, NodeMotion& m) const;
  /// x, dx, ddx at period `n` of the state's plan.
  void evaluate(std::span<const double> state, NodeMotion& m) const;

  std::vector<Waypoint> waypoints_;
  AxisVector start_;  ///< m; empty: the tool at reset
  Interpolation interpolation_;
  bool loop_;
  int axes_;
  double period_;  ///< s
};

NodeType trajectory_type();

}  // namespace mvdc
