#include "scenario/shapes/shape_type.h"

#include <cstddef>
#include <limits>

namespace mvdc::sim {

const std::vector<const ShapeType*>& shape_types() {
  // each alternative's table, in its own file
  static const std::vector<const ShapeType*> all = []<std::size_t... I>(std::index_sequence<I...>) {
    return std::vector<const ShapeType*>{&std::variant_alternative_t<I, ShapeGeometry>::type()...};
  }
  (std::make_index_sequence<std::variant_size_v<ShapeGeometry>>{});
  return all;
}

const ShapeType& shape_type(const ObjectSpec& o) { return *shape_types()[o.geometry.index()]; }

std::vector<ObjectSpec> objects_for_tool(const std::vector<ObjectSpec>& objects, const ToolShape& tool) {
  std::vector<ObjectSpec> out = objects;
  if (tool.kind == ToolKind::kSphere)
    for (ObjectSpec& o : out) shape_type(o).grow(o, tool.radius);
  return out;
}

std::optional<PointInside> object_inside(const ObjectSpec& o, const Eigen::Vector3d& p) {
  const ShapeType& type = shape_type(o);
  if (!type.placed) return type.inside(o, p);
  const Eigen::Matrix3d frame = type.frame(o);
  std::optional<PointInside> in = type.inside(o, frame.transpose() * (p - type.origin(o)));
  if (in) in->normal = frame * in->normal;
  return in;
}

std::optional<AlignedFace> tangent_face(const ObjectSpec& o, const Eigen::Vector3d& p) {
  const std::optional<PointInside> in = object_inside(o, p);
  if (!in) return std::nullopt;
  return AlignedFace{in->normal, in->normal.dot(p) + in->depth, -1};  // through p + depth n, on the surface
}

std::pair<double, double> slab(double p, double d, double lo, double hi) {
  const double inf = std::numeric_limits<double>::infinity();
  if (d == 0.0) return p < lo || p > hi ? std::pair(inf, -inf) : std::pair(-inf, inf);
  double t0 = (lo - p) / d, t1 = (hi - p) / d;
  if (t0 > t1) std::swap(t0, t1);
  return {t0, t1};
}

}  // namespace mvdc::sim
