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
//
// Orientation (optional): waypoints may give the tool orientation they reach (`orientation:`, in
// the task frame; composed with it into the world at build). Then the node's motion carries a
// world-frame orientation q(t), angular velocity and acceleration (NodeMotion::has_orientation),
// which the impedance node at the end of the chain follows. The orientation starts at the tool's at
// the reset; a waypoint without one keeps the previous one. Segment k turns along the shortest
// rotation phi_k = log(q_{k-1}^-1 q_k) (a rotation vector in the frame of q_{k-1}, |phi_k| <= pi):
//
//   q(t) = q_{k-1} exp(s(tau) phi_k),  omega = R_{k-1} phi_k s'(t),  alpha = R_{k-1} phi_k s''(t)
//
// with the segment's profile s (tau for linear, the min-jerk quintic otherwise: omega and alpha
// continuous and zero at each waypoint), the same timing as the position. Then `goal` takes an
// orientation too, [position..., roll, pitch, yaw (deg, task frame), duration]: the turn is
// q(t) = q0 exp(theta(t)) with a quintic theta from 0 (q0 the orientation at the switch, with its
// angular velocity and acceleration) to phi = log(q0^-1 q_goal) at rest, so omega and alpha stay
// continuous at the switch (omega = R0 J_l(theta) theta', docs/conventions.md).
#pragma once

#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "framework/registry.h"

namespace mvdc {

class Trajectory final : public Node {
 public:
  enum class Interpolation { kLinear, kMinJerk };
  using Waypoint = PathWaypoint;

  /// `start`: empty for "the tool at reset". `period`: the control period, s. `orientations`:
  /// empty (the path does not turn the tool), or one per waypoint, world frame (nullopt: keep the
  /// previous one). `task_frame`: the graph's task frame in the world, for a goal's orientation.
  Trajectory(std::vector<Waypoint> waypoints, AxisVector start, Interpolation interpolation, bool loop, int axes,
             double period, std::vector<std::optional<Eigen::Quaterniond>> orientations = {},
             const Eigen::Matrix3d& task_frame = Eigen::Matrix3d::Identity());

  /// Whether the path turns the tool (its waypoints carry orientations).
  bool turns_tool() const override { return !orientations_.empty(); }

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
  struct Segment;
  /// The segment of the waypoint path at `t` s after the reset, from `start` (node axes).
  Segment segment_at(double t, const double* start) const;
  /// The waypoint path's position, velocity and acceleration on segment `g`.
  void path_at(const Segment& g, NodeMotion& m) const;
  /// The goal segment (coefficients in the state) at `t` s after it began.
  void goal_at(double t, std::span<const double> state, NodeMotion& m) const;
  /// The goal's turn (turns_tool() only) at `t` s after it began.
  void goal_orientation_at(double t, std::span<const double> state, NodeMotion& m) const;
  /// The path's orientation on segment `g` (the orientations resolved at reset, in the state).
  void orientation_at(const Segment& g, std::span<const double> state, NodeMotion& m) const;
  // State offsets of the orientation part (turns_tool() only): the goal's turn (trajectory.cc),
  // the resolved orientations q_0 (the start) .. q_n (4 each, w x y z), the segment rotations
  // phi_1 .. phi_n and the loop's phi (3 each).
  std::size_t orientation_offset() const;
  std::size_t resolved_offset() const;
  std::size_t segment_rotation_offset() const { return resolved_offset() + 4 * (waypoints_.size() + 1); }
  /// x, dx, ddx (and the orientation, when the path turns the tool) at period `n` of the state's plan.
  void evaluate(std::span<const double> state, NodeMotion& m) const;

  std::vector<Waypoint> waypoints_;
  AxisVector start_;  ///< m; empty: the tool at reset
  Interpolation interpolation_;
  bool loop_;
  int axes_;
  double period_;                                                ///< s
  std::vector<std::optional<Eigen::Quaterniond>> orientations_;  ///< world frame; empty: no orientation
  Eigen::Matrix3d task_frame_;                                   ///< the task frame in the world
};

NodeType trajectory_type();

}  // namespace mvdc
