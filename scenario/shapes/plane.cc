// A half-space: `normal` (outward), `offset` (n.p <= offset is inside), in world coordinates.
#include <cmath>

#include "scenario/scenario_sections.h"
#include "scenario/shapes/shape_type.h"

namespace mvdc::sim {

namespace {

using scenario_sections::read_fixed;
using scenario_sections::read_into;

void read(MappingReader& r, ObjectSpec& o, Diagnostics& d) {
  if (auto n = r.require("normal")) {
    if (auto v = read_fixed<3>(*n, d)) {
      if (v->norm() > 0.0) o.normal = v->normalized();
      else d.error(n->mark(), n->path(), "must not be zero");
    }
  }
  read_into(r, "offset", o.offset, [&](const ConfigNode& n) { return read_number(n, d); });
}

Eigen::Matrix3d frame(const ObjectSpec&) { return Eigen::Matrix3d::Identity(); }

std::optional<PointInside> inside(const ObjectSpec& o, const Eigen::Vector3d& p) {
  return inside_half_space(p, o.normal, o.offset);
}

bool ray_meets(const ObjectSpec& o, const Eigen::Vector3d&, const Eigen::Vector3d& e) { return o.normal.dot(e) < 0.0; }

// along its normal, inside or not
bool can_push(const ObjectSpec& o, const PushQuery& s) { return o.normal.dot(s.push) > kShapeFacing; }

std::optional<double> face_alignment(const ObjectSpec& o, const Eigen::Vector3d& direction) {
  return std::abs(o.normal.dot(direction));
}

std::optional<AlignedFace> aligned_face(const ObjectSpec& o, const Eigen::Vector3d& p, const std::vector<bool>&) {
  if (o.normal.dot(p) < o.offset) return AlignedFace{o.normal, o.offset, -1};
  return std::nullopt;
}

Environment::ObjectId add(Environment& env, const ObjectSpec& o) {
  return env.add_plane(o.normal, o.offset, o.contact);
}

}  // namespace

const ShapeType& plane_shape() {
  static const ShapeType type{
      "plane",  ObjectSpec::Kind::kPlane, {"normal", "offset"}, false, read, frame, inside, ray_meets,
      can_push, face_alignment,           aligned_face,         add};
  return type;
}

}  // namespace mvdc::sim
