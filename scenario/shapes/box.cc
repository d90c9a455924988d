// A box: `center`, `size` (full extents along its own axes), `orientation`.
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

void read(MappingReader& r, ObjectSpec& o, Diagnostics& d) {
  if (auto n = r.require("center")) {
    if (auto v = read_fixed<3>(*n, d)) o.center = *v;
  }
  if (auto n = r.require("size", "full extents along x, y, z in m")) {
    if (auto v = read_fixed<3>(*n, d)) {
      // the simulator works with half the extents: each must stay a positive, finite number
      const Eigen::Vector3d half = 0.5 * *v;
      if (!(v->array() > 0.0).all()) d.error(n->mark(), n->path(), "every extent must be positive");
      else if (!(half.array() > 0.0).all() || !half.allFinite())
        d.error(n->mark(), n->path(),
                fmt::format("half extents ({:g}, {:g}, {:g}) m: every half extent must be a positive finite number",
                            half.x(), half.y(), half.z()));
      else o.half_extents = half;
    }
  }
  if (auto n = r.take("orientation")) {
    // the forms and convention of a graph's task_frame (framework/task_frame.h); on every axis,
    // so that no rotation is refused for mixing axes
    o.rotation = read_task_frame(*n, task_frame_axis_names(), d).rotation;
  }
}

Eigen::Matrix3d frame(const ObjectSpec& o) { return o.rotation; }

std::optional<PointInside> inside(const ObjectSpec& o, const Eigen::Vector3d& local) {
  return inside_box(local, o.half_extents);
}

bool ray_meets(const ObjectSpec& o, const Eigen::Vector3d& q, const Eigen::Vector3d& e) {
  double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const auto [t0, t1] = slab(q[a], e[a], -o.half_extents[a], o.half_extents[a]);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return t_near <= t_far;
}

// along the normal of a face the tool starts in front of
bool can_push(const ObjectSpec& o, const PushQuery& s) {
  if (s.in && s.in->depth > 0.0) return s.q.dot(s.e) > 0.0;
  for (int a = 0; a < 3; ++a) {
    if (s.q[a] >= o.half_extents[a] && s.e[a] > kShapeFacing) return true;
    if (s.q[a] <= -o.half_extents[a] && s.e[a] < -kShapeFacing) return true;
  }
  return false;
}

std::optional<double> face_alignment(const ObjectSpec& o, const Eigen::Vector3d& direction) {
  double best = 0.0;
  for (int k = 0; k < 3; ++k) best = std::max(best, std::abs(o.rotation.col(k).dot(direction)));
  return best;
}

// as the simulator's point-in-box penalty: the face of least depth (the box taken world-aligned)
std::optional<AlignedFace> aligned_face(const ObjectSpec& o, const Eigen::Vector3d& p,
                                        const std::vector<bool>& world_in_task) {
  const Eigen::Vector3d d = (p - o.center).cwiseAbs();
  if (!((d.array() < o.half_extents.array()).all())) return std::nullopt;
  std::optional<AlignedFace> best;
  double best_depth = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (!world_in_task[static_cast<std::size_t>(a)]) continue;
    for (double s : {1.0, -1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[a] = s;
      const double offset = s * o.center[a] + o.half_extents[a];
      const double depth = offset - n.dot(p);
      if (depth < best_depth) {
        best_depth = depth;
        best = AlignedFace{n, offset, a};
      }
    }
  }
  return best;
}

Environment::ObjectId add(Environment& env, const ObjectSpec& o) {
  return env.add_box(o.center, o.half_extents, o.contact, Eigen::Quaterniond(o.rotation));
}

}  // namespace

const ShapeType& box_shape() {
  static const ShapeType type{"box",
                              ObjectSpec::Kind::kBox,
                              {"center", "size", "orientation"},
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
