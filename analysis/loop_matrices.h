// The loop with the dead time cut open, as matrices (docs/analysis.md): the continuous-time
// model and one control period of the sampled loop as the controller and the simulation run it,
// built column by column from the linear (deviation) dynamics of the loop model.
#pragma once

#include <string>
#include <vector>

#include <Eigen/Core>

#include "analysis/loop_model.h"

namespace mvdc::analysis {

/// u is the (delayed) force entering the sensor's low-pass, y the true contact-force deviation;
/// closed by u(t) = y(t - T).
struct LinearLoop {
  Eigen::MatrixXd A, B, C;               ///< continuous time
  Eigen::MatrixXd Phi, Gamma, Cd;        ///< one control period of the sampled loop, u[k] = y[k - n]
  std::vector<int> state_axis;           ///< continuous states: task axis of each (-1: none)
  std::vector<std::string> state_names;  ///< continuous states
  /// A joint-space arm: the tool's task coordinates as rows over the continuous states (positions,
  /// then velocities: dx = J dq), their right inverse (columns, the joints' minimal-norm motion
  /// J^+) and the axis of each row, so that a mode's participation on a task axis can be read
  /// in the coordinates (tool, null space); empty for a task-space robot.
  Eigen::MatrixXd task_rows, task_cols;
  std::vector<int> task_row_axis;
};

/// The loop matrices of the model (node names from the graph, axis names for the state names).
LinearLoop loop_matrices(const LoopModel& m, const Graph& graph, const std::vector<std::string>& axes);

}  // namespace mvdc::analysis
