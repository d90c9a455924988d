// The penalty contact law of one (tool point, object) pair (docs/simulator.md §3): a linear
// spring-damper along the outward normal and regularised Coulomb friction in the tangent plane.
//
// Normal:   F_n = max(0, K depth - D v_n)            (N; v_n > 0 when separating)
// Friction: a stick-slip "anchor" spring. On first contact the anchor is the tool point. With
//   d_t = (p - anchor) projected on the tangent plane and v_t the tangential velocity, the trial
//   force is f_trial = -k_t d_t - c_t v_t, k_t = K, c_t = D (the tangential spring-damper is the
//   normal one, so its stability at the physics step is the normal spring's). Sticking while
//   |f_trial| <= mu_s F_n: f_t = f_trial. Otherwise sliding: f_t = mu_k F_n f_trial / |f_trial|,
//   and the anchor is dragged so that the spring alone holds f_t (anchor = p + f_t / k_t). A
//   sliding contact sticks again once |f_trial| <= mu_k F_n. The anchor is forgotten when the
//   contact ends.
#pragma once

#include <Eigen/Core>

#include "sim/point_inside.h"

namespace mvdc::sim {

struct ContactParams {
  double stiffness = 5.0e4;  ///< K, N/m (> 0)
  double damping = 0.0;      ///< D, N*s/m (>= 0)
  double friction = 0.0;     ///< Coulomb coefficient while sliding, mu_k (>= 0; 0: frictionless)
  /// Coulomb coefficient while sticking, mu_s (>= friction); < 0: the same as `friction`.
  double static_friction = -1.0;

  /// mu_s as used: static_friction, or friction when static_friction < 0.
  double static_coefficient() const { return static_friction < 0.0 ? friction : static_friction; }
  bool frictionless() const { return friction == 0.0 && static_coefficient() == 0.0; }
  /// The sticking anchor spring-damper: k_t = K (N/m), c_t = D (N*s/m), the normal one.
  double tangential_stiffness() const { return stiffness; }
  double tangential_damping() const { return damping; }
};

/// The friction state of one pair between physics steps.
struct FrictionAnchor {
  bool active = false;                              ///< in contact since the anchor was last reset
  bool sliding = false;                             ///< the last step slid (its limit is then mu_k F_n, else mu_s F_n)
  Eigen::Vector3d point = Eigen::Vector3d::Zero();  ///< the anchor, m, world
};

/// The force of the object ON the tool, N, world.
struct ContactForce {
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();    ///< F_n n
  Eigen::Vector3d friction = Eigen::Vector3d::Zero();  ///< f_t, in the tangent plane
  Eigen::Vector3d total() const { return normal + friction; }
};

/// One evaluation of the law for a tool point p (m, world) moving at v (m/s, world) that lies
/// `in.depth` (> 0) inside the object, whose outward normal there is `in.normal`. `anchor` is the
/// state at the start of the step; `next` receives the state after it (it may be `anchor` itself;
/// pass another object to evaluate without advancing). No allocation.
ContactForce contact_law(const ContactParams& c, const PointInside& in, const Eigen::Vector3d& p,
                         const Eigen::Vector3d& v, const FrictionAnchor& anchor, FrictionAnchor& next);

}  // namespace mvdc::sim
