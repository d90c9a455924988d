// Linearization of a scenario case's in-contact closed loop at its static operating point
// (docs/analysis.md): robot as its task-space inertia, environment spring, every virtual layer,
// the force-error integral, the impedance layer, the force sensor's low-pass — with the loop cut
// at the dead time. Throws mvdc::ConfigError (with the offending key's position) for a case that
// cannot be linearized: no contact at the operating point, a type the analysis does not know.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/types.h"
#include "sim/runner/scenario.h"

namespace mvdc::analysis {

struct OperatingPoint {
  AxisVector tool_position;     ///< m, task axes
  JointVector joint_positions;  ///< rad
  AxisVector contact_force;     ///< N, environment on the tool, task axes
  std::string object;           ///< the object touched
  AxisVector normal;            ///< contact normal on the task axes (outward, unit)
  double penetration = 0.0;     ///< m
  Eigen::MatrixXd inverse_task_inertia;  ///< J M^-1 J^T, 1/kg
};

/// The loop with the dead time cut open: u is the (delayed) force entering the sensor's
/// low-pass, y the true contact-force deviation; closed by u(t) = y(t - T).
struct LinearLoop {
  Eigen::MatrixXd A, B, C;              ///< continuous time
  Eigen::MatrixXd Phi, Gamma, Cd;       ///< one control period of the sampled loop, u[k] = y[k - n]
  std::vector<int> state_axis;          ///< continuous states: task axis of each (-1: none)
  std::vector<std::string> state_names; ///< continuous states
};

struct LinearizedCase {
  std::string source, case_name;
  std::vector<std::string> axis_names;
  double control_period = 0.0;  ///< s
  double dead_time = 0.0;       ///< s, the configured loop dead time (sensor + virtual-force dead time)
  double sensor_time_constant = 0.0;  ///< s, 0 = no low-pass
  OperatingPoint op;
  LinearLoop loop;
  std::vector<bool> force_loop_axis;  ///< axes the delayed force feeds back on (contact normal and sensing)
  std::vector<std::string> notes;     ///< assumptions taken for this case
};

/// Linearizes one loaded case.
LinearizedCase linearize(const sim::ScenarioCase& scenario);

/// The planar arm's joint-space mass matrix (link COM at mid-link, I = m l^2 / 12).
Eigen::Matrix2d planar_mass_matrix(const sim::PlanarArmParams& arm, double q2);

}  // namespace mvdc::analysis
