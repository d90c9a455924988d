// A sphere: `center`, `radius`.
#include <algorithm>
#include <cmath>

#include "scenario/scenario_sections.h"
#include "scenario/shapes/shape_type.h"

namespace mvdc::sim {

namespace {

using scenario_sections::read_fixed;

void read(MappingReader& r, ObjectSpec& o, Diagnostics& d) {
  if (auto n = r.require("center")) {
    if (auto v = read_fixed<3>(*n, d)) o.center = *v;
  }
  if (auto n = r.require("radius", "in m")) {
    if (auto v = read_positive(*n, d)) o.radius = *v;
  }
}

Eigen::Matrix3d frame(const ObjectSpec&) { return Eigen::Matrix3d::Identity(); }

std::optional<PointInside> inside(const ObjectSpec& o, const Eigen::Vector3d& local) {
  return inside_sphere(local, o.radius);
}

bool ray_meets(const ObjectSpec& o, const Eigen::Vector3d& q, const Eigen::Vector3d& e) {
  const double a = e.squaredNorm(), b = q.dot(e), c = q.squaredNorm() - o.radius * o.radius;
  const double disc2 = b * b - a * c;
  if (disc2 < 0.0) return false;
  const double t_near = std::max(0.0, (-b - std::sqrt(disc2)) / a);
  const double t_far = (-b + std::sqrt(disc2)) / a;
  return t_near <= t_far;
}

// along a normal of the cap of its surface the tool starts in front of
bool can_push(const ObjectSpec& o, const PushQuery& s) {
  if (s.in && s.in->depth > 0.0) return s.q.dot(s.e) > 0.0;
  const double m = s.q.norm();
  const double sin_half = std::sqrt(std::max(0.0, 1.0 - (o.radius * o.radius) / (m * m)));
  return m > 0.0 && s.q.dot(s.e) / m > -sin_half + kShapeFacing;
}

std::optional<double> face_alignment(const ObjectSpec&, const Eigen::Vector3d&) { return std::nullopt; }

std::optional<AlignedFace> aligned_face(const ObjectSpec&, const Eigen::Vector3d&, const std::vector<bool>&) {
  return std::nullopt;
}

Environment::ObjectId add(Environment& env, const ObjectSpec& o) {
  return env.add_sphere(o.center, o.radius, o.contact);
}

}  // namespace

const ShapeType& sphere_shape() {
  static const ShapeType type{"sphere",
                              ObjectSpec::Kind::kSphere,
                              {"center", "radius"},
                              true,
                              read,
                              frame,
                              inside,
                              ray_meets,
                              can_push,
                              face_alignment,
                              aligned_face,
                              add};
  return type;
}

}  // namespace mvdc::sim
