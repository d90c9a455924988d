// The mass, centre of mass and sensor bias of a tool on a wrist force/torque sensor, estimated by
// least squares from readings at several static orientations (`mvdc identify-tool`, docs/hardware.md).
//
// Frames as in framework/wrench_conditioner.h: s the sensor, w the world; R_ws the sensor frame in
// the world. At rest the sign-corrected reading of a tool of mass m with its centre of mass at c
// (sensor frame) under gravity g (world) is, with g_s = R_ws^T g,
//   f = m g_s + b_f                      (N)
//   t = c x (m g_s) + b_t = -[g_s]x (m c) + b_t   (N*m, about the sensor origin)
// Both are linear in the unknowns: (m, b_f) from the forces, (m c, b_t) from the moments; c = (m c) / m.
// Each system needs gravity in clearly different sensor directions: the forces need two, the
// moments three that are not on one line (a turn about the gravity axis adds nothing).
#pragma once

#include <stdexcept>
#include <vector>

#include <Eigen/Core>

#include "framework/types.h"

namespace mvdc {

/// One static pose: the sensor's orientation and its mean reading there.
struct StaticWrenchSample {
  Eigen::Matrix3d sensor_rotation = Eigen::Matrix3d::Identity();  ///< R_ws, the sensor frame in the world
  Wrench reading = Wrench::Zero();  ///< N, N*m, sensor frame, sign-corrected (the environment on the tool)
};

struct ToolEstimate {
  double mass = 0.0;                                         ///< kg
  Eigen::Vector3d center_of_mass = Eigen::Vector3d::Zero();  ///< m, sensor frame
  Wrench bias = Wrench::Zero();                              ///< N, N*m, sensor frame
  double force_residual = 0.0;                               ///< N, rms over every pose's 3 force components
  double moment_residual = 0.0;                              ///< N*m, rms over every pose's 3 moment components
  double force_condition = 0.0;   ///< condition number of the force system (gravity directions as unit vectors)
  double moment_condition = 0.0;  ///< condition number of the moment system (the same scaling)
};

/// An ill-posed pose set: what() says why and what to do.
class IllPosedPoses : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The largest condition number identify_tool accepts.
inline constexpr double kMaxToolCondition = 100.0;

/// Least squares over `samples` (at least 3) with gravity `gravity` (m/s^2, world, not zero).
/// Throws IllPosedPoses for fewer than 3 poses, a condition number above kMaxToolCondition, or a
/// mass that is not positive.
ToolEstimate identify_tool(const std::vector<StaticWrenchSample>& samples, const Eigen::Vector3d& gravity);

}  // namespace mvdc
