#include "sim/proximity_sensor.h"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "sim/point_inside.h"

namespace mvdc::sim {

namespace {

// Bullet's ray test misses a face the ray starts closer than about 1e-8 m to (measured: a box face
// 1e-8 m ahead reads +inf, 1e-7 m reads 9.997e-8 m). Within this distance of a face the sensor
// measures the gap itself (docs/simulator.md §4).
constexpr double kNearFace = 1e-6;  // m

// Closest hit that is not a robot link (docs/simulator.md §4), nor an object the ray starts inside
// (Bullet reports such an object for some shapes, e.g. the plane's exit, and not for others).
struct ClosestObjectRay : btCollisionWorld::ClosestRayResultCallback {
  ClosestObjectRay(const Eigen::Vector3d& from, const Eigen::Vector3d& to)
      : ClosestRayResultCallback(to_bt(from), to_bt(to)), start(from) {}
  bool needsCollision(btBroadphaseProxy* proxy) const override {
    const auto* obj = static_cast<const btCollisionObject*>(proxy->m_clientObject);
    if (btMultiBodyLinkCollider::upcast(obj) != nullptr) return false;
    if (point_inside(*obj, start)) return false;
    return ClosestRayResultCallback::needsCollision(proxy);
  }
  Eigen::Vector3d start;  // m, world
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

std::optional<double> ProximitySensor::near_face(const Eigen::Vector3d& p) const {
  // q lies kNearFace ahead of p on the ray: inside an object whose nearest face the ray looks
  // into, the face is at most kNearFace ahead (or p is past it, inside): the gap along the ray.
  const Eigen::Vector3d q = p + kNearFace * direction_;
  std::optional<double> gap;
  const btCollisionObjectArray& objects = world_.bullet().getCollisionObjectArray();
  for (int i = 0; i < objects.size(); ++i) {
    const btCollisionObject* obj = objects[i];
    if (btMultiBodyLinkCollider::upcast(obj) != nullptr) continue;
    const std::optional<PointInside> in = point_inside(*obj, q);
    if (!in) continue;
    const double into = -direction_.dot(in->normal);  // cosine between the ray and the inward normal
    if (!(into > 0.0)) continue;
    const double d = std::max(0.0, kNearFace - in->depth / into);
    gap = gap ? std::min(*gap, d) : d;
  }
  return gap;
}

double ProximitySensor::measure() const {
  const Eigen::Vector3d from = robot_.tool_point_world();
  if (const std::optional<double> gap = near_face(from)) return *gap;
  const Eigen::Vector3d to = from + max_range_ * direction_;
  ClosestObjectRay cb(from, to);
  world_.bullet().rayTest(to_bt(from), to_bt(to), cb);
  if (!cb.hasHit()) return std::numeric_limits<double>::infinity();
  return cb.m_closestHitFraction * max_range_;
}

}  // namespace mvdc::sim
