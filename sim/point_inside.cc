#include "sim/point_inside.h"

#include <cmath>
#include <limits>

namespace mvdc::sim {

std::optional<PointInside> inside_box(const Eigen::Vector3d& p, const Eigen::Vector3d& half, int face) {
  int axis = 0;
  double least = std::numeric_limits<double>::infinity();  // m, to the nearest face
  for (int i = 0; i < 3; ++i) {
    const double gap = half[i] - std::abs(p[i]);
    if (gap < 0.0) return std::nullopt;
    if (gap < least) {
      least = gap;
      axis = i;
    }
  }
  Eigen::Vector3d n = Eigen::Vector3d::Zero();
  if (face >= 0 && face < 6) {
    // the given face: depth below its plane (>= the nearest face's, the point being inside)
    axis = face / 2;
    const double side = face % 2 == 1 ? 1.0 : -1.0;
    n[axis] = side;
    return PointInside{half[axis] - side * p[axis], n, face};
  }
  const bool positive = !(p[axis] < 0.0);
  n[axis] = positive ? 1.0 : -1.0;
  return PointInside{least, n, 2 * axis + (positive ? 1 : 0)};
}

std::optional<PointInside> inside_sphere(const Eigen::Vector3d& p, double radius) {
  const double r = p.norm();
  const double depth = radius - r;
  if (depth < 0.0) return std::nullopt;
  return PointInside{depth, r > 0.0 ? Eigen::Vector3d(p / r) : Eigen::Vector3d::UnitZ()};
}

std::optional<PointInside> inside_cylinder(const Eigen::Vector3d& p, double radius, double half_length) {
  const double rho = std::hypot(p.x(), p.y());
  const double side = radius - rho;
  const double cap = half_length - std::abs(p.z());
  if (side < 0.0 || cap < 0.0) return std::nullopt;
  if (cap < side) return PointInside{cap, Eigen::Vector3d(0.0, 0.0, p.z() < 0.0 ? -1.0 : 1.0)};
  return PointInside{side, rho > 0.0 ? Eigen::Vector3d(p.x() / rho, p.y() / rho, 0.0) : Eigen::Vector3d::UnitX()};
}

std::optional<PointInside> inside_half_space(const Eigen::Vector3d& p, const Eigen::Vector3d& n, double offset) {
  const double depth = offset - n.dot(p);
  if (depth < 0.0) return std::nullopt;
  return PointInside{depth, n};
}

std::optional<PointInside> point_inside(const btCollisionObject& object, const Eigen::Vector3d& p, int box_face,
                                        double grown) {
  const btTransform& pose = object.getWorldTransform();
  const Eigen::Vector3d local = to_eigen(pose.invXform(to_bt(p)));
  const btCollisionShape* shape = object.getCollisionShape();
  std::optional<PointInside> in;
  switch (shape->getShapeType()) {
    case BOX_SHAPE_PROXYTYPE:
      in = inside_box(local,
                      to_eigen(static_cast<const btBoxShape*>(shape)->getHalfExtentsWithMargin()) +
                          Eigen::Vector3d::Constant(grown),
                      box_face);
      break;
    case STATIC_PLANE_PROXYTYPE: {
      const auto* plane = static_cast<const btStaticPlaneShape*>(shape);
      in = inside_half_space(local, to_eigen(plane->getPlaneNormal()), plane->getPlaneConstant() + grown);
      break;
    }
    case SPHERE_SHAPE_PROXYTYPE:
      in = inside_sphere(local, static_cast<const btSphereShape*>(shape)->getRadius() + grown);
      break;
    case CYLINDER_SHAPE_PROXYTYPE: {
      const auto* cylinder = static_cast<const btCylinderShape*>(shape);
      const int up = cylinder->getUpAxis();
      const Eigen::Vector3d half = to_eigen(cylinder->getHalfExtentsWithMargin());
      // the cylinder's own frame with its axis as z: (a, b, up) is a cyclic permutation of (x, y, z)
      const int a = (up + 1) % 3, b = (up + 2) % 3;
      in = inside_cylinder(Eigen::Vector3d(local[a], local[b], local[up]), half[a] + grown, half[up] + grown);
      if (in) {
        Eigen::Vector3d n;
        n[a] = in->normal.x();
        n[b] = in->normal.y();
        n[up] = in->normal.z();
        in->normal = n;
      }
      break;
    }
    default: return std::nullopt;
  }
  if (in) in->normal = to_eigen(pose.getBasis() * to_bt(in->normal));
  return in;
}

}  // namespace mvdc::sim
