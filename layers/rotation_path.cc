#include "layers/rotation_path.h"

#include <cmath>

namespace mvdc {

Eigen::Quaterniond rotation_exp(const Eigen::Vector3d& v) {
  const double angle = v.norm();
  if (!(angle > 0.0)) return Eigen::Quaterniond::Identity();
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle, v / angle));
}

Eigen::Vector3d rotation_log(const Eigen::Quaterniond& q) {
  const Eigen::AngleAxisd a(q);
  return a.angle() * a.axis();
}

// The angular velocity and acceleration of R(t) = R0 Exp(theta(t)) in R0's frame, from theta and its
// first two derivatives: omega = J_l(theta) theta', alpha = J_l(theta) theta'' + (d/dt J_l) theta',
// with the left Jacobian J_l = I + a [theta]x + b [theta]x^2, a = (1 - cos n) / n^2,
// b = (n - sin n) / n^3, n = |theta| (docs/conventions.md, "Rotations"). Below n = 0.05 their
// series (truncation below 1e-14).
RotationRates rotation_rates(const Eigen::Vector3d& theta, const Eigen::Vector3d& dtheta,
                             const Eigen::Vector3d& ddtheta) {
  const double n2 = theta.squaredNorm(), n = std::sqrt(n2);
  double a, b, da, db;  // a, b and a'(n) / n, b'(n) / n
  if (n < 0.05) {
    a = 0.5 - n2 / 24.0 + n2 * n2 / 720.0 - n2 * n2 * n2 / 40320.0;
    b = 1.0 / 6.0 - n2 / 120.0 + n2 * n2 / 5040.0 - n2 * n2 * n2 / 362880.0;
    da = -1.0 / 12.0 + n2 / 180.0 - n2 * n2 / 6720.0;
    db = -1.0 / 60.0 + n2 / 1260.0 - n2 * n2 / 60480.0;
  } else {
    const double c = std::cos(n), si = std::sin(n), n4 = n2 * n2;
    a = (1.0 - c) / n2;
    b = (n - si) / (n2 * n);
    da = (n * si - 2.0 * (1.0 - c)) / n4;
    db = (1.0 - c) / n4 - 3.0 * (n - si) / (n4 * n);
  }
  const auto jl = [&](const Eigen::Vector3d& v) -> Eigen::Vector3d {
    const Eigen::Vector3d tv = theta.cross(v);
    return v + a * tv + b * theta.cross(tv);
  };
  const Eigen::Vector3d tv = theta.cross(dtheta);
  const double p = theta.dot(dtheta);  // n n'
  const Eigen::Vector3d djl = da * p * tv + db * p * theta.cross(tv) + b * dtheta.cross(tv);
  return {jl(dtheta), jl(ddtheta) + djl};
}

}  // namespace mvdc
