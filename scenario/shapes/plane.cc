// A half-space: `normal` (outward), `offset` (n.p <= offset is inside), in world coordinates (plane.h).
#include <cmath>

#include "scenario/scenario_sections.h"
#include "scenario/shapes/shape_type.h"

namespace mvdc::sim {

namespace {

using scenario_sections::read_fixed;
using scenario_sections::read_into;

const PlaneGeometry& plane(const ObjectSpec& o) { return geometry<PlaneGeometry>(o); }

void read(MappingReader& r, ObjectSpec& o, Diagnostics& d) {
  PlaneGeometry& g = o.geometry.emplace<PlaneGeometry>();
  if (auto n = r.require("normal")) {
    if (auto v = read_fixed<3>(*n, d)) {
      if (v->norm() > 0.0) g.normal = v->normalized();
      else d.error(n->mark(), n->path(), "must not be zero");
    }
  }
  read_into(r, "offset", g.offset, [&](const ConfigNode& n) { return read_number(n, d); });
}

Eigen::Vector3d origin(const ObjectSpec&) { return Eigen::Vector3d::Zero(); }

Eigen::Matrix3d frame(const ObjectSpec&) { return Eigen::Matrix3d::Identity(); }

std::optional<PointInside> inside(const ObjectSpec& o, const Eigen::Vector3d& p) {
  return inside_half_space(p, plane(o).normal, plane(o).offset);
}

bool ray_meets(const ObjectSpec& o, const Eigen::Vector3d&, const Eigen::Vector3d& e) {
  return plane(o).normal.dot(e) < 0.0;
}

// along its normal, inside or not
bool can_push(const ObjectSpec& o, const PushQuery& s) { return plane(o).normal.dot(s.push) > kShapeFacing; }

std::optional<double> face_alignment(const ObjectSpec& o, const Eigen::Vector3d& direction) {
  return std::abs(plane(o).normal.dot(direction));
}

std::optional<AlignedFace> aligned_face(const ObjectSpec& o, const Eigen::Vector3d& p, const std::vector<bool>&) {
  const PlaneGeometry& g = plane(o);
  if (g.normal.dot(p) < g.offset) return AlignedFace{g.normal, g.offset, -1};
  return std::nullopt;
}

bool within_face(const ObjectSpec&, int, const Eigen::Vector3d&) { return true; }

const char* unmodelled(const ObjectSpec&) { return nullptr; }

// the section n.p = offset through the plane of the axes (its other coordinate 0): a strip 10 m
// long and 5 m deep on the inside (n.p <= offset); none when the normal is across that plane
Outline outline(const ObjectSpec& o, int h, int v) {
  const PlaneGeometry& g = plane(o);
  const Eigen::Vector2d n(g.normal[h], g.normal[v]);
  if (n.norm() < 1e-9) return {};
  const Eigen::Vector2d u = n.normalized(), along(-u.y(), u.x());
  const Eigen::Vector2d p0 = u * (g.offset / n.norm());
  Outline points;
  for (const Eigen::Vector2d& q :
       {Eigen::Vector2d(p0 - 5.0 * along), Eigen::Vector2d(p0 + 5.0 * along),
        Eigen::Vector2d(p0 + 5.0 * along - 5.0 * u), Eigen::Vector2d(p0 - 5.0 * along - 5.0 * u)})
    points.emplace_back(q.x(), q.y());
  return points;
}

Environment::ObjectId add(Environment& env, const ObjectSpec& o) {
  return env.add_plane(plane(o).normal, plane(o).offset, o.contact);
}

void grow(ObjectSpec& o, double by) { std::get<PlaneGeometry>(o.geometry).offset += by; }

}  // namespace

const ShapeType& PlaneGeometry::type() {
  static const ShapeType type{
      keys().name, keys().names(), false,        read,        origin,     frame,   inside, ray_meets,
      can_push,    face_alignment, aligned_face, within_face, unmodelled, outline, add,    grow};
  return type;
}

}  // namespace mvdc::sim
