// A finite cylinder: `center`, `radius`, `length` (end cap to end cap), `axis` (world); its own
// frame takes local z to the axis, as Environment::add_cylinder does (cylinder.h).
#include <algorithm>
#include <cmath>
#include <limits>

#include <fmt/format.h>
#include <Eigen/Geometry>

#include "scenario/scenario_sections.h"
#include "scenario/shapes/shape_type.h"

namespace mvdc::sim {

namespace {

using scenario_sections::read_fixed;

const CylinderGeometry& cylinder(const ObjectSpec& o) { return geometry<CylinderGeometry>(o); }

void read(MappingReader& r, ObjectSpec& o, Diagnostics& d) {
  CylinderGeometry& g = o.geometry.emplace<CylinderGeometry>();
  if (auto n = r.require("center")) {
    if (auto v = read_fixed<3>(*n, d)) g.center = *v;
  }
  if (auto n = r.require("radius", "in m")) {
    if (auto v = read_positive(*n, d)) g.radius = *v;
  }
  if (auto n = r.require("length", "end cap to end cap, in m")) {
    if (auto v = read_positive(*n, d)) {
      // the simulator works with half the length
      if (0.5 * *v > 0.0) g.length = *v;
      else d.error(n->mark(), n->path(), fmt::format("half of {:g} m is 0 in double precision", *v));
    }
  }
  if (auto n = r.require("axis", "the world direction of the cylinder's axis")) {
    if (auto v = read_fixed<3>(*n, d)) {
      if (v->norm() > 0.0) g.axis = v->normalized();
      else d.error(n->mark(), n->path(), "must not be zero");
    }
  }
}

Eigen::Vector3d origin(const ObjectSpec& o) { return cylinder(o).center; }

Eigen::Matrix3d frame(const ObjectSpec& o) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), cylinder(o).axis).toRotationMatrix();
}

std::optional<PointInside> inside(const ObjectSpec& o, const Eigen::Vector3d& local) {
  return inside_cylinder(local, cylinder(o).radius, 0.5 * cylinder(o).length);
}

// The parameter interval where |q + t e|^2 <= r^2, for 2-vectors q and e (t0 > t1: none).
std::pair<double, double> disc(const Eigen::Vector2d& q, const Eigen::Vector2d& e, double r) {
  const double inf = std::numeric_limits<double>::infinity();
  const double a = e.squaredNorm(), b = q.dot(e), c = q.squaredNorm() - r * r;
  if (a == 0.0) return c <= 0.0 ? std::pair(-inf, inf) : std::pair(inf, -inf);
  const double disc2 = b * b - a * c;
  if (disc2 < 0.0) return {inf, -inf};
  const double root = std::sqrt(disc2);
  return {(-b - root) / a, (-b + root) / a};
}

bool ray_meets(const ObjectSpec& o, const Eigen::Vector3d& q, const Eigen::Vector3d& e) {
  const CylinderGeometry& g = cylinder(o);
  double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
  for (const auto& [t0, t1] :
       {slab(q.z(), e.z(), -0.5 * g.length, 0.5 * g.length), disc(q.head<2>(), e.head<2>(), g.radius)}) {
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return t_near <= t_far;
}

// Whether some direction n in the arc of unit 2-vectors u with q.u > r (the outward normals of a
// circle of radius r about the origin that face the point q, |q| > r) has n.e > 0.
bool arc_faces(const Eigen::Vector2d& q, double r, const Eigen::Vector2d& e) {
  if (!(e.norm() > kShapeFacing)) return false;
  const double sin_half = std::sqrt(std::max(0.0, 1.0 - (r * r) / q.squaredNorm()));  // sine of the arc's half angle
  return q.normalized().dot(e.normalized()) > -sin_half + kShapeFacing;
}

// along a normal of the part of its surface (caps, side) the tool starts in front of
bool can_push(const ObjectSpec& o, const PushQuery& s) {
  const CylinderGeometry& g = cylinder(o);
  if (s.in && s.in->depth > 0.0) return s.in->normal.dot(s.push) > kShapeFacing;
  const double h = 0.5 * g.length;
  if (s.q.z() >= h && s.e.z() > kShapeFacing) return true;
  if (s.q.z() <= -h && s.e.z() < -kShapeFacing) return true;
  return s.q.head<2>().norm() >= g.radius && arc_faces(s.q.head<2>(), g.radius, s.e.head<2>());
}

std::optional<double> face_alignment(const ObjectSpec&, const Eigen::Vector3d&) { return std::nullopt; }

// its tangent plane at the nearest surface (the analysis notes the curvature it leaves out)
std::optional<AlignedFace> aligned_face(const ObjectSpec& o, const Eigen::Vector3d& p, const std::vector<bool>&) {
  return tangent_face(o, p);
}

bool within_face(const ObjectSpec& o, int, const Eigen::Vector3d& p) { return object_inside(o, p).has_value(); }

const char* unmodelled(const ObjectSpec&) { return nullptr; }

Outline outline(const ObjectSpec&, int, int) { return {}; }  // not drawn

Environment::ObjectId add(Environment& env, const ObjectSpec& o) {
  const CylinderGeometry& g = cylinder(o);
  return env.add_cylinder(g.center, g.radius, g.length, g.axis, o.contact);
}

void grow(ObjectSpec& o, double by) {
  CylinderGeometry& g = std::get<CylinderGeometry>(o.geometry);
  g.radius += by;
  g.length += 2.0 * by;
}

}  // namespace

const ShapeType& CylinderGeometry::type() {
  static const ShapeType type{
      keys().name, keys().names(), true,         read,        origin,     frame,   inside, ray_meets,
      can_push,    face_alignment, aligned_face, within_face, unmodelled, outline, add,    grow};
  return type;
}

}  // namespace mvdc::sim
