// The robot at the operating point (docs/analysis.md): the joint pose that puts the tool there
// and the task-space inverse inertia J M^-1 J^T, for the planar arm (closed form) and for URDF
// arms (the chain's own kinematics and mass matrix at that pose), and a URDF arm in joint space
// (analysis/arm_model.h).
#pragma once

#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/arm_model.h"
#include "framework/task_frame.h"
#include "framework/types.h"
#include "scenario/scenario.h"

namespace mvdc::analysis {

struct RobotAtPoint {
  JointVector q;                         ///< rad (m for prismatic joints)
  Eigen::MatrixXd inverse_task_inertia;  ///< J M^-1 J^T on the task axes, 1/kg
  /// The joints' friction linearised at rest as task-space damping (N*s/m): with the joint
  /// damping B = d tau_f / d dq at 0 and the dynamically consistent inverse Jbar = M^-1 J^T Lambda,
  /// D = Jbar^T B Jbar. Zero without joint friction (the planar arm has none).
  Eigen::MatrixXd task_damping;
  /// URDF arms: the arm in joint space; the loop model uses it instead of the task-space terms
  /// above (the inverse inertia stays the report's task inertia).
  std::optional<ArmModel> arm;
  std::vector<std::string> notes;
};

/// The robot with its tool at `tool` (task axes `axes`), a URDF arm with the impedance's
/// joint-space terms `gains` (the planar arm is modelled in task space, without them). With
/// `position_servo` the arm is driven by its joint position servo: both robots are then in joint
/// space (`arm`; the planar arm from its closed-form M(q) and J), without impedance terms. Throws
/// std::runtime_error when the point is out of reach and std::invalid_argument for a robot type the
/// analysis does not model.
RobotAtPoint robot_at_point(const sim::ScenarioCase& c, const AxisVector& tool, const std::vector<std::string>& axes,
                            const JointSpaceGains& gains = {}, bool position_servo = false);
/// Whether the analysis models the case's robot type (robot_at_point takes it).
bool robot_modelled(const sim::ScenarioCase& c);

/// The robot's inverse inertia and damping on a graph's task axes, S^T (.) S with S the frame on
/// the axes (framework/task_frame.h: J_task = S^T J), and a joint-space arm's J; unchanged when the
/// frame is not rotated.
RobotAtPoint in_task_frame(RobotAtPoint robot, const TaskFrame& frame);

/// The planar arm's joint-space mass matrix (link COM at mid-link, I = m l^2 / 12).
Eigen::Matrix2d planar_mass_matrix(const sim::PlanarArmParams& arm, double q2);

}  // namespace mvdc::analysis
