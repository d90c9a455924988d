#include "sim/proximity_sensor.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace mvdc::sim {

namespace {

// Closest hit that is not a robot link (bullet-notes §4).
struct NotRobotRay : btCollisionWorld::ClosestRayResultCallback {
  using ClosestRayResultCallback::ClosestRayResultCallback;
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    const auto* obj = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    if (btMultiBodyLinkCollider::upcast(obj) != nullptr) return false;
    return ClosestRayResultCallback::needsCollision(proxy);
  }
};

}  // namespace

ProximitySensor::ProximitySensor(const World& world, const RobotModel& robot, const Eigen::Vector3d& direction,
                                 double max_range)
    : world_(world), robot_(robot), max_range_(max_range) {
  if (!(direction.norm() > 0.0) || !direction.allFinite()) {
    throw std::invalid_argument("ProximitySensor: direction must be a finite non-zero vector");
  }
  if (!(max_range > 0.0) || !std::isfinite(max_range)) {
    throw std::invalid_argument("ProximitySensor: max_range must be > 0 m, got " + std::to_string(max_range));
  }
  direction_ = direction.normalized();
}

double ProximitySensor::measure() const {
  const Eigen::Vector3d from = robot_.tool_point_world();
  const Eigen::Vector3d to = from + max_range_ * direction_;
  const btVector3 bfrom = to_bt(from), bto = to_bt(to);
  NotRobotRay cb(bfrom, bto);
  world_.bullet().rayTest(bfrom, bto, cb);
  if (!cb.hasHit()) return std::numeric_limits<double>::infinity();
  return cb.m_closestHitFraction * max_range_;
}

}  // namespace mvdc::sim
