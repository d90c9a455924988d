#include "framework/tool_identification.h"

#include <cmath>

#include <fmt/format.h>
#include <Eigen/SVD>

namespace mvdc {
namespace {

Eigen::Matrix3d cross_matrix(const Eigen::Vector3d& v) {
  Eigen::Matrix3d m;
  m << 0.0, -v.z(), v.y(), v.z(), 0.0, -v.x(), -v.y(), v.x(), 0.0;
  return m;
}

// sigma_max / sigma_min of a (tall) matrix; infinity when it is rank deficient.
double condition_number(const Eigen::MatrixXd& a) {
  const Eigen::VectorXd s = Eigen::JacobiSVD<Eigen::MatrixXd>(a).singularValues();
  const double smallest = s(s.size() - 1);
  return smallest > 0.0 ? s(0) / smallest : INFINITY;
}

double rms(const Eigen::VectorXd& v) { return std::sqrt(v.squaredNorm() / static_cast<double>(v.size())); }

}  // namespace

ToolEstimate identify_tool(const std::vector<StaticWrenchSample>& samples, const Eigen::Vector3d& gravity) {
  const auto n = static_cast<Eigen::Index>(samples.size());
  if (n < 3) {
    throw IllPosedPoses(
        fmt::format("{} static pose{} found; identify-tool needs at least 3 orientations of the tool, held still", n,
                    n == 1 ? "" : "s"));
  }
  const double g = gravity.norm();
  if (!(g > 0.0) || !std::isfinite(g)) throw IllPosedPoses("gravity is zero or not finite");

  // Unknowns scaled so that every column is of order 1: (m g, b_f) and (m g c, b_t).
  Eigen::MatrixXd force_matrix(3 * n, 4), moment_matrix(3 * n, 6);
  Eigen::VectorXd forces(3 * n), moments(3 * n);
  for (Eigen::Index i = 0; i < n; ++i) {
    const auto& s = samples[static_cast<std::size_t>(i)];
    const Eigen::Vector3d down = s.sensor_rotation.transpose() * gravity / g;  // unit gravity, sensor frame
    force_matrix.block<3, 1>(3 * i, 0) = down;
    force_matrix.block<3, 3>(3 * i, 1).setIdentity();
    moment_matrix.block<3, 3>(3 * i, 0) = -cross_matrix(down);
    moment_matrix.block<3, 3>(3 * i, 3).setIdentity();
    forces.segment<3>(3 * i) = s.reading.head<3>();
    moments.segment<3>(3 * i) = s.reading.tail<3>();
  }

  ToolEstimate e;
  e.force_condition = condition_number(force_matrix);
  e.moment_condition = condition_number(moment_matrix);
  const double worst = std::max(e.force_condition, e.moment_condition);
  if (!(worst <= kMaxToolCondition)) {
    throw IllPosedPoses(fmt::format(
        "the {} poses do not turn gravity enough in the sensor frame (condition number {:.3g} > {:g}): hold the "
        "tool in at least 3 orientations whose gravity directions are clearly apart (tilts of 30 deg or more "
        "about different axes; a turn about the vertical adds nothing)",
        n, worst, kMaxToolCondition));
  }
  const Eigen::Vector4d fx = force_matrix.colPivHouseholderQr().solve(forces);
  const Eigen::Matrix<double, 6, 1> mx = moment_matrix.colPivHouseholderQr().solve(moments);
  e.mass = fx(0) / g;
  if (!(e.mass > 0.0)) {
    throw IllPosedPoses(fmt::format(
        "the estimated mass {:.4g} kg is not positive: the readings do not follow gravity (is the sign of the "
        "reading, or the sensor frame, right?)",
        e.mass));
  }
  e.center_of_mass = mx.head<3>() / fx(0);
  e.bias.head<3>() = fx.tail<3>();
  e.bias.tail<3>() = mx.tail<3>();
  e.force_residual = rms(force_matrix * fx - forces);
  e.moment_residual = rms(moment_matrix * mx - moments);
  return e;
}

}  // namespace mvdc
