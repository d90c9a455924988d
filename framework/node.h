// A node of the graph: a source of motion (target), a virtual object (virtual dynamics) or a
// command node that turns its reference's motion into the robot's command: task force and joint
// torque (impedance), or joint position and velocity for an arm with a position servo
// (joint_position_command: the capability commands_joint_positions()).
//
// A built Node holds parameters only and is immutable; its mutable state lives in the GraphState
// (`state_size()` doubles). advance(), command() and joint_command() run inside the real-time
// step: they must not allocate, lock or do I/O.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "framework/graph_input.h"
#include "framework/linear_model.h"
#include "framework/node_motion.h"
#include "framework/robot_state.h"

namespace mvdc {

enum class NodeRole {
  kSource,   ///< no reference, no virtual forces (target, trajectory)
  kVirtual,  ///< a reference and a list of virtual forces (virtual dynamics)
  kCommand,  ///< a reference; produces the command (impedance); cannot be a reference
};

/// "source", "virtual" or "command": the role as `mvdc graph`, the reference and Python name it.
inline const char* node_role_name(NodeRole role) {
  switch (role) {
    case NodeRole::kSource: return "source";
    case NodeRole::kVirtual: return "virtual";
    case NodeRole::kCommand: return "command";
  }
  return "";
}

/// A point a source's path passes through (a trajectory's waypoint).
struct PathWaypoint {
  AxisVector position;  ///< m, node axes
  double time = 0.0;    ///< s after the reset when the path reaches it (> the previous one's)
};

/// Inputs of a reset: the robot at the start, the tool on the node's axes.
struct ResetContext {
  const RobotState& robot;
  const AxisVector& tool_position;  ///< m, node axes
  const NodeMotion* reference;      ///< reference's initial motion (null for sources)
};

/// Inputs of a command evaluation.
struct CommandContext {
  const RobotState& robot;
  const NodeMotion& reference;      ///< the motion to follow, node axes
  const AxisVector& tool_position;  ///< m, node axes
  const AxisVector& tool_velocity;  ///< m/s, node axes
  const TaskJacobian& jacobian;     ///< rows of the node's axes, node axes x joints
  double dt;                        ///< control period, s
};

/// Inputs of the virtual-object limits (graph `safety:`), applied after each advance.
struct LimitContext {
  const NodeMotion* reference;
  const AxisVector& tool_position;  ///< m, node axes
  double max_speed;                 ///< m/s, 0 = none
  double max_offset;                ///< m from the tool, 0 = none
};

/// Which limit acted (bits): a virtual object's (limit()) or a joint command's (joint_command()).
enum NodeLimit : unsigned {
  kNodeLimitNone = 0,
  kNodeLimitSpeed = 1,
  kNodeLimitOffset = 2,
  kNodeLimitJointPosition = 4,  ///< a joint position command was clamped at a joint limit
  kNodeLimitJointSpeed = 8,     ///< the joint velocity command was scaled down to the speed limit
};

class Node {
 public:
  virtual ~Node() = default;

  virtual std::size_t state_size() const { return 0; }
  /// Initial motion of the node and its state.
  virtual void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const = 0;
  /// Source and virtual nodes: advance by one period `dt` (s) under the summed virtual `force`
  /// (N, node axes). `reference` has already advanced (null for sources).
  virtual void advance(const NodeMotion* reference, const AxisVector& force, double dt, NodeMotion& self,
                       std::span<double> state) const;
  /// Command nodes: task force (N, node axes) and joint torque (N*m, all joints; already sized
  /// and zeroed).
  virtual void command(const CommandContext& context, std::span<double> state, AxisVector& task_force,
                       JointVector& torque) const;
  /// Capability: a command node whose command is the joint position and velocity (an arm with a
  /// position servo) rather than the torque; the controller then calls joint_command() instead of
  /// command() and fills ControlOutput::joint_position / joint_velocity. Default: false.
  virtual bool commands_joint_positions() const { return false; }
  /// Position command nodes: the joint position (rad or m) and velocity (rad/s or m/s) commands,
  /// sized to the joints and zeroed; returns the NodeLimit bits that acted (kNodeLimitJointPosition,
  /// kNodeLimitJointSpeed). Default: none (the commands stay zero).
  virtual unsigned joint_command(const CommandContext& context, std::span<double> state, JointVector& position,
                                 JointVector& velocity) const;
  /// Virtual objects: clamps the motion to the limits (consistently with the node's own state);
  /// returns the NodeLimit bits that acted. Default: no limits.
  virtual unsigned limit(const LimitContext& context, NodeMotion& self, std::span<double> state) const;
  /// Values derived at build time, for `mvdc graph` (e.g. {"damping", "diag(44.7, 44.7)"}).
  virtual std::vector<std::pair<std::string, std::string>> derived_values() const { return {}; }
  /// Capability: the node's dynamics as a linear model (framework/linear_model.h), for the
  /// stability analysis. Default: none (the analysis refuses the node by its type).
  virtual std::optional<NodeLinearModel> linear_model() const { return std::nullopt; }

  // Capability: run-time inputs (framework/graph_input.h). Default: none.
  /// The node's inputs, fixed at build time.
  virtual std::vector<InputDecl> inputs() const { return {}; }
  /// Writes the current value of input `index` into `out` (its declared size). Real-time: no
  /// allocation. Default: zeros.
  virtual void read_input(int index, std::span<const double> state, std::span<double> out) const;
  /// Makes `values` (finite, the declared size) the value of input `index` from this control
  /// period on; called at the start of a period, before the virtual forces. Real-time: no
  /// allocation, lock or I/O. Default: ignores it.
  virtual void write_input(int index, std::span<const double> values, NodeMotion& self, std::span<double> state) const;

  // Capability: a source with an end (a trajectory), read by the phases' `trajectory_done`.
  /// Whether the node's motion can end. Default: no.
  virtual bool has_end() const { return false; }
  /// Whether it has reached its end and holds there (real-time: no allocation). Default: no.
  virtual bool reached_end(std::span<const double> /*state*/) const { return false; }

  /// Capability: a source that turns the tool (its motion carries NodeMotion::has_orientation).
  /// Default: no.
  virtual bool turns_tool() const { return false; }
  /// Capability: a command node that makes the tool follow its reference's orientation when the
  /// reference carries one (an impedance with an orientation hold). Default: no.
  virtual bool follows_orientation() const { return false; }

  /// Capability: a source whose path runs through fixed points (a trajectory), for the scenario
  /// checks and the stability analysis. Its waypoints in order; default: nullptr (no such path).
  virtual const std::vector<PathWaypoint>* waypoints() const { return nullptr; }
};

}  // namespace mvdc
