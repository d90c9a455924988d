#include "tools/static_poses.h"

#include <cmath>
#include <fstream>
#include <iterator>
#include <optional>
#include <string_view>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "runner/csv_fields.h"
#include "tools/replay_log.h"

namespace mvdc::sim {
namespace {

constexpr double kUnitTolerance = 1e-3;  // how far |q| may be from 1

struct Row {
  int line = 0;
  Eigen::Quaterniond orientation;
  Wrench reading = Wrench::Zero();  // sign-corrected, sensor frame
  double angular_speed = 0.0;       // rad/s (0 without the columns)
};

// The mean of rows [first, last] (their second half) as one static pose.
StaticPose make_pose(const std::vector<Row>& rows, std::size_t first, std::size_t last, const Eigen::Matrix3d& frame) {
  const std::size_t from = first + (last - first + 1) / 2;
  StaticPose pose;
  pose.first_line = rows[first].line;
  pose.last_line = rows[last].line;
  pose.averaged = last - from + 1;
  Wrench sum = Wrench::Zero();
  Eigen::Vector4d q_sum = Eigen::Vector4d::Zero();
  for (std::size_t r = from; r <= last; ++r) {
    sum += rows[r].reading;
    const Eigen::Vector4d q = rows[r].orientation.coeffs();
    q_sum += q.dot(rows[from].orientation.coeffs()) < 0.0 ? Eigen::Vector4d(-q) : q;  // the same hemisphere
  }
  pose.sample.reading = sum / static_cast<double>(pose.averaged);
  Eigen::Quaterniond mean;
  mean.coeffs() = q_sum.normalized();
  pose.sample.sensor_rotation = mean.toRotationMatrix() * frame;
  return pose;
}

}  // namespace

std::vector<StaticPose> find_static_poses(const std::string& path, const StaticPoseOptions& options) {
  std::string text;
  const std::vector<std::string_view> lines = read_log_lines(path, text);
  if (lines.empty()) throw LogError(path + ":1: error: empty file: the first line must name the columns");

  const auto header = split_fields(lines.front());
  auto find = [&](const std::string& name) -> std::optional<std::size_t> {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    return std::nullopt;
  };
  auto require = [&](const std::string& name) {
    const auto i = find(name);
    if (!i) {
      throw LogError(fmt::format(
          "{}:1: error: missing column '{}'; identify-tool needs wrench.fx .. wrench.tz and orientation.w .x .y .z",
          path, name));
    }
    return *i;
  };
  std::vector<std::size_t> wrench, quaternion, omega;
  for (const char* c : {"fx", "fy", "fz", "tx", "ty", "tz"}) wrench.push_back(require(std::string("wrench.") + c));
  for (const char* c : {"w", "x", "y", "z"}) quaternion.push_back(require(std::string("orientation.") + c));
  for (const char* c : {"x", "y", "z"}) {
    if (const auto i = find(std::string("angular_velocity.") + c)) omega.push_back(*i);
  }
  const bool has_omega = omega.size() == 3;

  std::vector<Row> rows;
  for (std::size_t l = 1; l < lines.size(); ++l) {
    const int line = static_cast<int>(l) + 1;
    if (trim_field(lines[l]).empty()) continue;
    const auto fields = split_fields(lines[l]);
    if (fields.size() != header.size()) {
      throw LogError(fmt::format("{}:{}: error: {} fields, but the header names {} columns", path, line, fields.size(),
                                 header.size()));
    }
    auto value = [&](std::size_t column) {
      double v = 0.0;
      if (!parse_number(fields[column], v) || !std::isfinite(v)) {
        throw LogError(fmt::format("{}:{}: error: column '{}': '{}' is not a finite number", path, line, header[column],
                                   fields[column]));
      }
      return v;
    };
    Row row;
    row.line = line;
    for (int i = 0; i < 6; ++i) row.reading[i] = options.sign * value(wrench[static_cast<std::size_t>(i)]);
    row.orientation =
        Eigen::Quaterniond(value(quaternion[0]), value(quaternion[1]), value(quaternion[2]), value(quaternion[3]));
    if (std::abs(row.orientation.norm() - 1.0) > kUnitTolerance) {
      throw LogError(fmt::format("{}:{}: error: orientation.w .x .y .z is not a unit quaternion (norm {:.6g})", path,
                                 line, row.orientation.norm()));
    }
    row.orientation.normalize();
    if (has_omega) row.angular_speed = Eigen::Vector3d(value(omega[0]), value(omega[1]), value(omega[2])).norm();
    rows.push_back(row);
  }

  std::vector<StaticPose> poses;
  const std::size_t min_rows = std::max<std::size_t>(options.min_rows, 2);
  std::size_t first = 0;
  auto close_run = [&](std::size_t last) {  // rows [first, last]
    if (last + 1 - first >= min_rows) poses.push_back(make_pose(rows, first, last, options.sensor_frame));
  };
  for (std::size_t r = 0; r < rows.size(); ++r) {
    const bool moving = rows[r].angular_speed > options.max_angular_speed;
    const bool turned = rows[r].orientation.angularDistance(rows[first].orientation) > options.max_angle;
    if (moving || turned) {
      if (r > first) close_run(r - 1);
      first = moving ? r + 1 : r;
    }
  }
  if (first < rows.size()) close_run(rows.size() - 1);
  return poses;
}

}  // namespace mvdc::sim
