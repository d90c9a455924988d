// Simulated proximity sensor: a ray from the robot's tool point along a fixed world direction.
#pragma once

#include <optional>

#include <Eigen/Core>

#include "sim/robot_model.h"
#include "sim/world.h"

namespace mvdc::sim {

class ProximitySensor {
 public:
  /// direction: world frame (normalized here; must be non-zero); max_range: m (> 0).
  /// Throws std::invalid_argument on bad arguments.
  ProximitySensor(const World& world, const RobotModel& robot, const Eigen::Vector3d& direction, double max_range);

  /// Distance, m, from the tool point along the direction to the first surface of an object that
  /// is not a robot link (any btMultiBodyLinkCollider is ignored), or +infinity when nothing lies
  /// within max_range. Never negative, never NaN:
  ///   - the tool point outside every object: the distance to the first surface the ray enters
  ///     (within 1e-6 m of a box or half-space face, computed from the face itself: Bullet's ray
  ///     misses a face it starts that close to);
  ///   - the tool point inside or on a box or half-space (in contact, the tip pressed into it) and
  ///     the direction pointing into that object's nearest face (u . n < 0, n its outward normal):
  ///     0, touching. The penetration itself is the force sensor's to report;
  ///   - inside, the direction along or away from the nearest face (u . n >= 0): the ray as above,
  ///     not seeing the object it starts in.
  /// Static objects' AABBs must be current (Environment keeps them so; call World::update_aabbs()
  /// after moving other objects by hand).
  double measure() const;

  const Eigen::Vector3d& direction() const { return direction_; }
  double max_range() const { return max_range_; }

 private:
  /// The gap along the ray, m (0 when inside), when p (world, m) lies inside a box or half-space,
  /// or within 1e-6 m before one of its faces, that the direction looks into; nullopt otherwise.
  std::optional<double> near_face(const Eigen::Vector3d& p) const;

  const World& world_;
  const RobotModel& robot_;
  Eigen::Vector3d direction_;
  double max_range_;
};

}  // namespace mvdc::sim
