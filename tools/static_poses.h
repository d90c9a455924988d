// The static poses of a wrist-sensor log (`mvdc identify-tool`, docs/hardware.md): a CSV file with
// the raw reading `wrench.fx` ... `wrench.tz` (sensor frame) and the tool orientation
// `orientation.w .x .y .z` (the tool frame in the world), optionally `angular_velocity.x .y .z`
// (rad/s) — the columns of a trace.csv with `outputs.robot_state: true` and of a replay log.
//
// A static pose is a run of consecutive rows whose orientation stays within `max_angle` of the
// run's first row (and, with the angular velocity columns, whose angular speed stays below
// `max_angular_speed`), at least `min_rows` long. Its reading is the mean over the run's second
// half, so that the sensor's filter and the stop's transient have died out.
#pragma once

#include <cstddef>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "framework/tool_identification.h"

namespace mvdc::sim {

struct StaticPoseOptions {
  double max_angle = 0.5 * 3.14159265358979323846 / 180.0;     ///< rad, from the run's first row
  double max_angular_speed = 0.01;                             ///< rad/s
  std::size_t min_rows = 50;                                   ///< rows of a run, at least 2
  Eigen::Matrix3d sensor_frame = Eigen::Matrix3d::Identity();  ///< R_ts, the sensor frame in the tool frame
  double sign = 1.0;  ///< +1: the sensor reads the environment's force on the tool; -1: the reverse
};

struct StaticPose {
  int first_line = 0;         ///< the CSV line of the run's first row
  int last_line = 0;          ///< ... and of its last
  std::size_t averaged = 0;   ///< rows in the mean
  StaticWrenchSample sample;  ///< R_ws and the mean sign-corrected reading
};

/// Reads `path` and returns its static poses in file order. Throws LogError
/// ("FILE:LINE: error: message") for a missing column, a bad field or a non-unit quaternion.
std::vector<StaticPose> find_static_poses(const std::string& path, const StaticPoseOptions& options);

}  // namespace mvdc::sim
