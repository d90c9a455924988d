#include "sim/point_inside.h"

#include <cmath>
#include <limits>

namespace mvdc::sim {

std::optional<PointInside> point_inside(const btCollisionObject& object, const Eigen::Vector3d& p) {
  const btTransform& pose = object.getWorldTransform();
  const btVector3 local = pose.invXform(to_bt(p));
  const btCollisionShape* shape = object.getCollisionShape();
  if (shape->getShapeType() == BOX_SHAPE_PROXYTYPE) {
    const btVector3 half = static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin();
    int face = 0;
    double least = std::numeric_limits<double>::infinity();  // m, to the nearest face
    for (int i = 0; i < 3; ++i) {
      const double gap = half[i] - std::abs(local[i]);
      if (gap < 0.0) return std::nullopt;
      if (gap < least) {
        least = gap;
        face = i;
      }
    }
    btVector3 n(0, 0, 0);
    n[face] = local[face] < 0.0 ? -1.0 : 1.0;
    return PointInside{least, to_eigen(pose.getBasis() * n)};
  }
  if (shape->getShapeType() == STATIC_PLANE_PROXYTYPE) {
    const auto* plane = static_cast<const btStaticPlaneShape*>(shape);
    const double depth = plane->getPlaneConstant() - plane->getPlaneNormal().dot(local);
    if (depth < 0.0) return std::nullopt;
    return PointInside{depth, to_eigen(pose.getBasis() * plane->getPlaneNormal())};
  }
  return std::nullopt;
}

}  // namespace mvdc::sim
