// A sphere: `center`, `radius` (sphere.h).
#include <algorithm>
#include <cmath>
#include <numbers>

#include "scenario/scenario_sections.h"
#include "scenario/shapes/shape_type.h"

namespace mvdc::sim {

namespace {

using scenario_sections::read_fixed;

const SphereGeometry& sphere(const ObjectSpec& o) { return geometry<SphereGeometry>(o); }

void read(MappingReader& r, ObjectSpec& o, Diagnostics& d) {
  SphereGeometry& g = o.geometry.emplace<SphereGeometry>();
  if (auto n = r.require("center")) {
    if (auto v = read_fixed<3>(*n, d)) g.center = *v;
  }
  if (auto n = r.require("radius", "in m")) {
    if (auto v = read_positive(*n, d)) g.radius = *v;
  }
}

Eigen::Vector3d origin(const ObjectSpec& o) { return sphere(o).center; }

Eigen::Matrix3d frame(const ObjectSpec&) { return Eigen::Matrix3d::Identity(); }

std::optional<PointInside> inside(const ObjectSpec& o, const Eigen::Vector3d& local) {
  return inside_sphere(local, sphere(o).radius);
}

bool ray_meets(const ObjectSpec& o, const Eigen::Vector3d& q, const Eigen::Vector3d& e) {
  const double r = sphere(o).radius;
  const double a = e.squaredNorm(), b = q.dot(e), c = q.squaredNorm() - r * r;
  const double disc2 = b * b - a * c;
  if (disc2 < 0.0) return false;
  const double t_near = std::max(0.0, (-b - std::sqrt(disc2)) / a);
  const double t_far = (-b + std::sqrt(disc2)) / a;
  return t_near <= t_far;
}

// along a normal of the cap of its surface the tool starts in front of
bool can_push(const ObjectSpec& o, const PushQuery& s) {
  const double r = sphere(o).radius;
  if (s.in && s.in->depth > 0.0) return s.q.dot(s.e) > 0.0;
  const double m = s.q.norm();
  const double sin_half = std::sqrt(std::max(0.0, 1.0 - (r * r) / (m * m)));
  return m > 0.0 && s.q.dot(s.e) / m > -sin_half + kShapeFacing;
}

std::optional<double> face_alignment(const ObjectSpec&, const Eigen::Vector3d&) { return std::nullopt; }

// its tangent plane at the nearest surface (the analysis notes the curvature it leaves out)
std::optional<AlignedFace> aligned_face(const ObjectSpec& o, const Eigen::Vector3d& p, const std::vector<bool>&) {
  return tangent_face(o, p);
}

bool within_face(const ObjectSpec& o, int, const Eigen::Vector3d& p) { return object_inside(o, p).has_value(); }

const char* unmodelled(const ObjectSpec&) { return nullptr; }

// its great circle in the plane of the axes, 48 points
Outline outline(const ObjectSpec& o, int h, int v) {
  const SphereGeometry& g = sphere(o);
  Outline points;
  for (int k = 0; k < 48; ++k) {
    const double a = 2.0 * std::numbers::pi * k / 48.0;
    points.emplace_back(g.center[h] + g.radius * std::cos(a), g.center[v] + g.radius * std::sin(a));
  }
  return points;
}

Environment::ObjectId add(Environment& env, const ObjectSpec& o) {
  return env.add_sphere(sphere(o).center, sphere(o).radius, o.contact);
}

void grow(ObjectSpec& o, double by) { std::get<SphereGeometry>(o.geometry).radius += by; }

}  // namespace

const ShapeType& SphereGeometry::type() {
  static const ShapeType type{
      keys().name, keys().names(), true,         read,        origin,     frame,   inside, ray_meets,
      can_push,    face_alignment, aligned_face, within_face, unmodelled, outline, add,    grow};
  return type;
}

}  // namespace mvdc::sim
