// Simulated proximity sensor: a ray from the robot's tool point along a fixed world direction.
#pragma once

#include <Eigen/Core>

#include "sim/robot_model.h"
#include "sim/world.h"

namespace mvdc::sim {

class ProximitySensor {
 public:
  /// direction: world frame (normalized here; must be non-zero); max_range: m (> 0).
  /// Throws std::invalid_argument on bad arguments.
  ProximitySensor(const World& world, const RobotModel& robot, const Eigen::Vector3d& direction, double max_range);

  /// Distance, m, from the tool point to the first hit that is not a robot link (any
  /// btMultiBodyLinkCollider is ignored), or +infinity when nothing lies within max_range.
  /// Static objects' AABBs must be current (Environment keeps them so; call World::update_aabbs()
  /// after moving other objects by hand).
  double measure() const;

  const Eigen::Vector3d& direction() const { return direction_; }
  double max_range() const { return max_range_; }

 private:
  const World& world_;
  const RobotModel& robot_;
  Eigen::Vector3d direction_;
  double max_range_;
};

}  // namespace mvdc::sim
