#include "framework/task_frame.h"

#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "framework/graph_keys.h"
#include "framework/param_decl.h"

namespace mvdc {

namespace {

constexpr double kDegree = M_PI / 180.0;
// |R_ij| below this mixes nothing: 1e-12 is far below any intended coupling and far above the
// rounding of cos/sin of a rotation about a world axis
constexpr double kMixTolerance = 1e-12;

std::string number_text(double v) { return fmt::format("{:g}", v); }

// What rotation keeps the graph's axes among themselves, for the message: the rotation axis of a
// graph with one or two of x, y, z (or of rx, ry, rz).
std::string allowed_rotation(const std::vector<int>& index, const std::vector<std::string>& axis_names) {
  static const char* const names[] = {"x", "y", "z"};
  for (int offset : {0, 3}) {
    std::vector<int> present;
    for (int i : index)
      if (i >= offset && i < offset + 3) present.push_back(i - offset);
    if (present.size() == 1) {
      return fmt::format("a graph on [{}] can only be rotated about {}", join_names(axis_names),
                         names[present.front()]);
    }
    if (present.size() == 2) {
      return fmt::format("a graph on [{}] can only be rotated about {}", join_names(axis_names),
                         names[3 - present[0] - present[1]]);
    }
  }
  return "rotate only within them";
}

}  // namespace

const std::vector<std::string>& task_frame_axis_names() {
  static const std::vector<std::string> names{"x", "y", "z", "rx", "ry", "rz"};
  return names;
}

std::vector<ParamDecl> rotation_params(std::string_view frame, std::string_view matrix) {
  return {
      fixed_list_param(
          "rotation_axis", 3, "",
          fmt::format("the rotation axis in {} coordinates (any length but zero), with rotation_angle", frame)),
      number_param("rotation_angle", "deg", "the rotation about rotation_axis, right-handed"),
      fixed_list_param(
          "rpy", 3, "deg",
          fmt::format("roll, pitch, yaw: {} = Rz(yaw) Ry(pitch) Rx(roll), about the {} axes", matrix, frame)),
  };
}

std::optional<Rotation> read_rotation(const ConfigNode& node, const KeySection& keys, Diagnostics& diagnostics) {
  MappingReader reader(node, diagnostics);
  if (!reader.ok()) return std::nullopt;
  reader.declare_keys(keys.names());
  const std::size_t errors_at_start = diagnostics.size();
  const ParamValues values = read_params(keys.keys, reader, 3, diagnostics);
  reader.finish();
  if (diagnostics.size() != errors_at_start) return std::nullopt;
  const bool by_axis = values.given("rotation_axis") || values.given("rotation_angle");
  const bool by_rpy = values.given("rpy");
  if (by_axis && by_rpy) {
    diagnostics.error(node.mark(), node.path(), "give either rotation_axis and rotation_angle, or rpy, not both");
    return std::nullopt;
  }
  if (!by_axis && !by_rpy) {
    diagnostics.error(node.mark(), node.path(), "expected rotation_axis and rotation_angle, or rpy");
    return std::nullopt;
  }
  Rotation rotation;
  if (by_axis) {
    if (!values.given("rotation_axis") || !values.given("rotation_angle")) {
      const char* missing = values.given("rotation_axis") ? "rotation_angle" : "rotation_axis";
      diagnostics.error(
          node.mark(), node.path(),
          fmt::format("missing required key '{}' (rotation_axis and rotation_angle go together)", missing));
      return std::nullopt;
    }
    const AxisVector& axis = values.vector("rotation_axis");
    const Eigen::Vector3d u(axis[0], axis[1], axis[2]);
    if (!(u.norm() > 0.0)) {
      diagnostics.error(values.mark("rotation_axis"), values.path("rotation_axis"), "must not be zero");
      return std::nullopt;
    }
    const double angle = values.number("rotation_angle");
    rotation.matrix = Eigen::AngleAxisd(angle * kDegree, u.normalized()).toRotationMatrix();
    rotation.description = fmt::format("{} deg about [{}, {}, {}]", number_text(angle), number_text(u[0]),
                                       number_text(u[1]), number_text(u[2]));
  } else {
    const AxisVector& rpy = values.vector("rpy");
    rotation.matrix = rpy_matrix(rpy[0], rpy[1], rpy[2]);
    rotation.description =
        fmt::format("rpy [{}, {}, {}] deg", number_text(rpy[0]), number_text(rpy[1]), number_text(rpy[2]));
  }
  return rotation;
}

Eigen::Matrix3d rpy_matrix(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw * kDegree, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch * kDegree, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll * kDegree, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Eigen::Vector3d matrix_rpy(const Eigen::Matrix3d& r) {
  // R = Rz(y) Ry(p) Rx(r): R(2,0) = -sin p, R(2,1) = cos p sin r, R(2,2) = cos p cos r,
  // R(1,0) = cos p sin y, R(0,0) = cos p cos y
  const double pitch = std::atan2(-r(2, 0), std::hypot(r(2, 1), r(2, 2)));
  if (std::hypot(r(0, 0), r(1, 0)) < 1e-12) {  // pitch +-90 deg: only yaw -+ roll is defined; roll = 0
    return Eigen::Vector3d(0.0, pitch, std::atan2(-r(0, 1), r(1, 1))) / kDegree;
  }
  return Eigen::Vector3d(std::atan2(r(2, 1), r(2, 2)), pitch, std::atan2(r(1, 0), r(0, 0))) / kDegree;
}

TaskFrame read_task_frame(const ConfigNode& node, const std::vector<std::string>& axis_names,
                          Diagnostics& diagnostics) {
  TaskFrame frame;
  frame.mark = node.mark();
  const std::optional<Rotation> rotation = read_rotation(node, task_frame_keys(), diagnostics);
  if (!rotation) return frame;
  const Eigen::Matrix3d& r = rotation->matrix;
  frame.description = rotation->description;
  // the graph's axes as indices into x, y, z, rx, ry, rz
  const auto& known = task_frame_axis_names();
  std::vector<int> index;
  for (const std::string& name : axis_names) {
    const auto it = std::find(known.begin(), known.end(), name);
    if (it == known.end()) {
      diagnostics.error(node.mark(), node.path(),
                        fmt::format("a task frame rotates the axes x, y, z, rx, ry, rz; the graph's axis '{}' is none "
                                    "of them",
                                    name));
      return frame;
    }
    index.push_back(static_cast<int>(it - known.begin()));
  }
  // R on translations and rotations alike: block-diagonal (R, R) over x, y, z, rx, ry, rz
  Eigen::Matrix<double, 6, 6> full = Eigen::Matrix<double, 6, 6>::Zero();
  full.topLeftCorner<3, 3>() = r;
  full.bottomRightCorner<3, 3>() = r;
  for (int world = 0; world < 6; ++world) {
    if (std::find(index.begin(), index.end(), world) != index.end()) continue;
    for (std::size_t a = 0; a < index.size(); ++a) {
      if (std::abs(full(world, index[a])) > kMixTolerance || std::abs(full(index[a], world)) > kMixTolerance) {
        diagnostics.error(node.mark(), node.path(),
                          fmt::format("the rotation ({}) mixes axis '{}', which is not an axis of the graph, into "
                                      "its axes [{}]; {}",
                                      frame.description, known[static_cast<std::size_t>(world)], join_names(axis_names),
                                      allowed_rotation(index, axis_names)));
        return frame;
      }
    }
  }
  const int n = static_cast<int>(index.size());
  frame.on_axes.setZero(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < n; ++j)
      frame.on_axes(i, j) = full(index[static_cast<std::size_t>(i)], index[static_cast<std::size_t>(j)]);
  }
  frame.rotation = r;
  // an identity (angle 0) rotates nothing: the controller then skips the rotation altogether
  frame.rotated = !frame.on_axes.isIdentity(0.0);
  if (!frame.rotated) frame.on_axes.resize(0, 0);
  return frame;
}

}  // namespace mvdc
