// Linearization of a scenario case's in-contact closed loop at its static operating point
// (docs/analysis.md): the robot at the operating pose (the planar arm as its task-space inertia,
// a URDF arm in joint space), the
// environment's spring, and every node and virtual force through the linear model its type
// declares (framework/linear_model.h), with the force sensor's low-pass and the loop cut at the
// dead time. Throws mvdc::ConfigError (with the offending key's position) for a case that cannot
// be linearized: no contact at the operating point, a type that declares no linear model.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/analysis_point.h"
#include "analysis/contact_friction.h"
#include "analysis/loop_matrices.h"
#include "analysis/robot_at_point.h"
#include "framework/types.h"
#include "scenario/scenario.h"

namespace mvdc::analysis {

struct OperatingPoint {
  AxisVector tool_position;              ///< m, task axes
  JointVector joint_positions;           ///< rad
  AxisVector contact_force;              ///< N, environment on the tool, task axes
  std::string object;                    ///< the object touched; empty: free space (no contact)
  AxisVector normal;                     ///< contact normal on the task axes (outward, unit; 0 in free space)
  double penetration = 0.0;              ///< m
  Eigen::MatrixXd inverse_task_inertia;  ///< J M^-1 J^T, 1/kg
  /// The friction regime assumed (contact_friction.h), with the tangential force the equilibrium
  /// needs along the surface and mu_s F_n, N.
  ContactRegime regime = ContactRegime::kFrictionless;
  double tangential_force = 0.0;
  double friction_limit = 0.0;
  /// A joint_position_command: where its command q_c puts the tool (x_c, m, task axes: the
  /// reference's rest position) and the servo's stiffness there, K_s = w^2 (J M^-1 J^T)^-1 (N/m);
  /// empty for an impedance.
  AxisVector command_position;
  AxisMatrix servo_stiffness;
};

struct LinearizedCase {
  std::string source, case_name;
  std::vector<std::string> axis_names;
  double control_period = 0.0;        ///< s
  double dead_time = 0.0;             ///< s, the configured loop dead time (sensor + virtual-force dead time)
  double sensor_time_constant = 0.0;  ///< s, 0 = no low-pass
  OperatingPoint op;
  LinearLoop loop;
  std::vector<bool> force_loop_axis;  ///< axes the delayed force feeds back on (contact normal and sensing)
  std::vector<std::string> notes;     ///< assumptions taken for this case
};

/// Linearizes one loaded case with its source held at `at`. Without contact there the loop is
/// linearised in free space (no contact force feeds back; a note says so).
LinearizedCase linearize(const sim::ScenarioCase& scenario, const AnalysisPoint& at = {});

}  // namespace mvdc::analysis
