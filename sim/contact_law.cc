#include "sim/contact_law.h"

#include <algorithm>
#include <cmath>

namespace mvdc::sim {

ContactForce contact_law(const ContactParams& c, const PointInside& in, const Eigen::Vector3d& p,
                         const Eigen::Vector3d& v, const FrictionAnchor& anchor, FrictionAnchor& next) {
  ContactForce f;
  const Eigen::Vector3d& n = in.normal;
  const double v_n = n.dot(v);
  const double f_n = std::max(0.0, c.stiffness * in.depth - c.damping * v_n);
  f.normal = f_n * n;
  if (c.frictionless()) {
    next = FrictionAnchor{};
    return f;
  }
  // the tangential spring-damper: the normal one (k_t = K, c_t = D)
  const double k_t = c.tangential_stiffness();
  const double c_t = c.tangential_damping();
  const Eigen::Vector3d a = anchor.active ? anchor.point : p;
  const Eigen::Vector3d d = p - a;
  const Eigen::Vector3d d_t = d - n.dot(d) * n;
  const Eigen::Vector3d v_t = v - v_n * n;
  const Eigen::Vector3d trial = -k_t * d_t - c_t * v_t;
  const double magnitude = trial.norm();
  const double limit = (anchor.active && anchor.sliding ? c.friction : c.static_coefficient()) * f_n;
  next.active = true;
  if (magnitude <= limit) {
    f.friction = trial;
    next.sliding = false;
    next.point = a;
  } else {
    f.friction = (c.friction * f_n / magnitude) * trial;
    next.sliding = true;
    next.point = p + f.friction / k_t;  // the spring alone holds f_t: -k_t (p - anchor) = f_t
  }
  return f;
}

}  // namespace mvdc::sim
