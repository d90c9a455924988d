#include "scenario/shapes/shape_type.h"

#include <limits>
#include <stdexcept>

namespace mvdc::sim {

// one line per shape: its table, in its own file
const ShapeType& box_shape();
const ShapeType& plane_shape();
const ShapeType& sphere_shape();
const ShapeType& cylinder_shape();

const std::vector<const ShapeType*>& shape_types() {
  static const std::vector<const ShapeType*> all{&box_shape(), &plane_shape(), &sphere_shape(), &cylinder_shape()};
  return all;
}

const ShapeType& shape_type(ObjectSpec::Kind kind) {
  for (const ShapeType* t : shape_types())
    if (t->kind == kind) return *t;
  throw std::logic_error("shape_type: an object kind without a registered shape");
}

std::optional<PointInside> object_inside(const ObjectSpec& o, const Eigen::Vector3d& p) {
  const ShapeType& type = shape_type(o.kind);
  if (!type.placed) return type.inside(o, p);
  const Eigen::Matrix3d frame = type.frame(o);
  std::optional<PointInside> in = type.inside(o, frame.transpose() * (p - o.center));
  if (in) in->normal = frame * in->normal;
  return in;
}

std::pair<double, double> slab(double p, double d, double lo, double hi) {
  const double inf = std::numeric_limits<double>::infinity();
  if (d == 0.0) return p < lo || p > hi ? std::pair(inf, -inf) : std::pair(-inf, inf);
  double t0 = (lo - p) / d, t1 = (hi - p) / d;
  if (t0 > t1) std::swap(t0, t1);
  return {t0, t1};
}

}  // namespace mvdc::sim
