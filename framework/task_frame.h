// A graph's task frame: a fixed rotation of the task axes against the world (base) frame.
//
// With `task_frame:` in a graph, every task quantity the graph's nodes and forces see — the tool
// position and velocity, the Jacobian rows, the task inertia, the sensed force, every position
// written in the graph (a target's) — is expressed in the task frame, and the commanded task force
// is rotated back to the world. R (the task frame in the world: its columns are the task x, y, z in
// world coordinates) must map the span of the graph's axes onto itself, so that a task vector on
// the graph's axes is a world vector on the same axes: v_world = S v_task, v_task = S^T v_world,
// S = R restricted to the graph's axes (rotational axes rx, ry, rz rotate with the same R).
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Geometry>

#include "framework/config_node.h"
#include "framework/diagnostics.h"
#include "framework/param_decl.h"
#include "framework/types.h"

namespace mvdc {

struct TaskFrame {
  bool rotated = false;                                    ///< false: the task axes are the world axes
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< R, task frame in world
  AxisMatrix on_axes;       ///< S: R on the graph's axes, graph order (v_world = S v_task); empty when not rotated
  std::string description;  ///< as given, for listings: "20 deg about [0, 1, 0]"
  SourceMark mark;

  /// v_task = S^T v_world (a copy when not rotated). No allocation.
  AxisVector to_task(const AxisVector& world) const {
    return rotated ? AxisVector(on_axes.transpose() * world) : world;
  }
  /// v_world = S v_task (a copy when not rotated). No allocation.
  AxisVector to_world(const AxisVector& task) const { return rotated ? AxisVector(on_axes * task) : task; }
};

/// A fixed rotation as written in a file: `rotation_axis` with `rotation_angle` (deg), or `rpy` (deg,
/// R = Rz(yaw) Ry(pitch) Rx(roll)). Shared by `task_frame:` and a wrist sensor's `sensor.frame`.
struct Rotation {
  Eigen::Matrix3d matrix = Eigen::Matrix3d::Identity();
  std::string description;  ///< as given, for listings: "20 deg about [0, 1, 0]", "rpy [180, 0, 0] deg"
};

/// The `rpy` form's rotation: R = Rz(yaw) Ry(pitch) Rx(roll), angles in deg. No allocation.
Eigen::Matrix3d rpy_matrix(double roll, double pitch, double yaw);
/// Its inverse: [roll, pitch, yaw] deg of a rotation matrix, pitch in [-90, 90] and roll, yaw in
/// (-180, 180]; at pitch +-90 deg (where only yaw - roll or yaw + roll is defined) roll = 0. No allocation.
Eigen::Vector3d matrix_rpy(const Eigen::Matrix3d& rotation);

/// The keys of a rotation mapping (what read_rotation reads): rotation_axis and rotation_angle, or
/// rpy, described for a rotation `matrix` (e.g. "R_ts") in `frame` coordinates (e.g. "tool").
std::vector<ParamDecl> rotation_params(std::string_view frame, std::string_view matrix);

/// Reads a rotation mapping whose keys `keys` declares (rotation_axis, rotation_angle, rpy; each
/// section has its own descriptions). Reports unknown keys, wrong shapes, non-finite values, a zero
/// axis, both forms or neither, an axis without its angle; returns nothing then.
std::optional<Rotation> read_rotation(const ConfigNode& node, const KeySection& keys, Diagnostics& diagnostics);

/// The axis names a task frame can rotate: x, y, z (translations) and rx, ry, rz (rotations).
const std::vector<std::string>& task_frame_axis_names();

/// Reads `task_frame:` (framework/graph_keys.cc, task_frame_keys) for a graph on `axis_names`.
/// Reports wrong shapes, a zero axis, non-finite values, axis names a frame cannot rotate, and a
/// rotation that mixes an axis outside the graph's into them; returns a frame without rotation then.
TaskFrame read_task_frame(const ConfigNode& node, const std::vector<std::string>& axis_names, Diagnostics& diagnostics);

}  // namespace mvdc
