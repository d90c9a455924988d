// A robot log for `mvdc replay` (docs/replay.md): a CSV file whose header names the columns, one
// row per control period. It carries what a controller read each period (the robot state, the
// sensed force or the raw wrench, proximity, the force sample counter) and optionally the
// commands that were sent (tau.<j>, q_cmd.<j>). A trace.csv of `mvdc run` with
// `outputs.robot_state: true` is such a log.
//
// The whole file is read and checked against one graph before anything runs: every bad or
// truncated log is a LogError whose message is "FILE:LINE: error: message" (LINE of the CSV).
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/graph.h"
#include "framework/robot_state.h"
#include "framework/sensor_signals.h"

namespace mvdc::sim {

/// A bad log: what() is "FILE:LINE: error: message" (or "FILE: error: message" for the file itself).
class LogError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class ReplayLog {
 public:
  /// Reads `path` for `graph` (its axes, task frame and control period decide the columns needed
  /// and the rows' spacing) and checks the log's task frame against the graph's when the log has
  /// both ee.* and ee_world.* (docs/replay.md, "Frames"). Throws LogError.
  static ReplayLog read(const std::string& path, const Graph& graph);

  const std::string& path() const { return path_; }
  std::size_t rows() const { return rows_; }
  int joints() const { return joints_; }
  bool has_orientation() const { return orientation_ >= 0; }
  bool has_torque() const { return tau_ >= 0; }                          ///< the log has the recorded tau.<j>
  bool has_position() const { return q_cmd_ >= 0; }                      ///< the log has the recorded q_cmd.<j>
  int line(std::size_t row) const { return static_cast<int>(row) + 2; }  ///< the CSV line of a row

  double time(std::size_t row) const { return at(row, t_); }  ///< s
  /// The robot state and sensors of a row; `robot` sized for the graph's axes and joints(). The
  /// task quantities are in the world frame (from the *_world columns when the graph has a rotated
  /// task frame or the log has them).
  void fill(std::size_t row, RobotState& robot, SensorSignals& sensors) const;
  double torque(std::size_t row, int joint) const { return at(row, tau_ + joint); }      ///< N*m, recorded
  double position(std::size_t row, int joint) const { return at(row, q_cmd_ + joint); }  ///< rad, recorded
  /// Located warnings of the read ("LOG:LINE: warning: ..."): a log recorded in a rotated task
  /// frame read for a graph without one (its world-frame *_world columns are read).
  const std::vector<std::string>& warnings() const { return warnings_; }

 private:
  double at(std::size_t row, int column) const { return values_[row * width_ + static_cast<std::size_t>(column)]; }
  // The log's task frame against the graph's, from its ee.* (value index `task_x`) beside its
  // ee_world.*: another rotation than the graph's is a LogError; a rotated log for a graph without a
  // task frame is a warning (its world columns are what is read).
  void check_frame(const Graph& graph, int task_x);

  std::string path_;
  std::size_t rows_ = 0;
  std::size_t width_ = 0;  // values per row: one per used column, in the order below
  int joints_ = 0;
  int axes_ = 0;
  // the first value of each block in a row (-1: not in the log)
  int t_ = -1, q_ = -1, dq_ = -1, x_ = -1, dx_ = -1, J_ = -1, force_ = -1, wrench_ = -1;
  int orientation_ = -1;  // w, x, y, z, angular velocity x, y, z, J_angular rows x, y, z
  int force_sample_ = -1, tau_ = -1, q_cmd_ = -1;
  std::vector<int> proximity_;  // per channel 0..7: the value's index, -1 when not in the log
  std::vector<double> values_;  // row-major, width_ per row
  std::vector<std::string> warnings_;
};

}  // namespace mvdc::sim
