// A box: `center`, `size` (full extents along its own axes), `orientation` (box.h).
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

const BoxGeometry& box(const ObjectSpec& o) { return geometry<BoxGeometry>(o); }

void read(MappingReader& r, ObjectSpec& o, Diagnostics& d) {
  BoxGeometry& g = o.geometry.emplace<BoxGeometry>();
  if (auto n = r.require("center")) {
    if (auto v = read_fixed<3>(*n, d)) g.center = *v;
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
      else g.half_extents = half;
    }
  }
  if (auto n = r.take("orientation")) {
    // the forms and convention of a graph's task_frame (framework/task_frame.h); on every axis,
    // so that no rotation is refused for mixing axes
    g.rotation = read_task_frame(*n, task_frame_axis_names(), d).rotation;
  }
}

Eigen::Vector3d origin(const ObjectSpec& o) { return box(o).center; }

Eigen::Matrix3d frame(const ObjectSpec& o) { return box(o).rotation; }

std::optional<PointInside> inside(const ObjectSpec& o, const Eigen::Vector3d& local) {
  return inside_box(local, box(o).half_extents);
}

bool ray_meets(const ObjectSpec& o, const Eigen::Vector3d& q, const Eigen::Vector3d& e) {
  const Eigen::Vector3d& half = box(o).half_extents;
  double t_near = 0.0, t_far = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const auto [t0, t1] = slab(q[a], e[a], -half[a], half[a]);
    t_near = std::max(t_near, t0);
    t_far = std::min(t_far, t1);
  }
  return t_near <= t_far;
}

// along the normal of a face the tool starts in front of
bool can_push(const ObjectSpec& o, const PushQuery& s) {
  const Eigen::Vector3d& half = box(o).half_extents;
  if (s.in && s.in->depth > 0.0) return s.q.dot(s.e) > 0.0;
  for (int a = 0; a < 3; ++a) {
    if (s.q[a] >= half[a] && s.e[a] > kShapeFacing) return true;
    if (s.q[a] <= -half[a] && s.e[a] < -kShapeFacing) return true;
  }
  return false;
}

std::optional<double> face_alignment(const ObjectSpec& o, const Eigen::Vector3d& direction) {
  double best = 0.0;
  for (int k = 0; k < 3; ++k) best = std::max(best, std::abs(box(o).rotation.col(k).dot(direction)));
  return best;
}

// as the simulator's point-in-box penalty: the face of least depth (the box taken world-aligned)
std::optional<AlignedFace> aligned_face(const ObjectSpec& o, const Eigen::Vector3d& p,
                                        const std::vector<bool>& world_in_task) {
  const BoxGeometry& g = box(o);
  const Eigen::Vector3d d = (p - g.center).cwiseAbs();
  if (!((d.array() < g.half_extents.array()).all())) return std::nullopt;
  std::optional<AlignedFace> best;
  double best_depth = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (!world_in_task[static_cast<std::size_t>(a)]) continue;
    for (double s : {1.0, -1.0}) {
      Eigen::Vector3d n = Eigen::Vector3d::Zero();
      n[a] = s;
      const double offset = s * g.center[a] + g.half_extents[a];
      const double depth = offset - n.dot(p);
      if (depth < best_depth) {
        best_depth = depth;
        best = AlignedFace{n, offset, a};
      }
    }
  }
  return best;
}

// within the face's edges along the other two world axes
bool within_face(const ObjectSpec& o, int axis, const Eigen::Vector3d& p) {
  const BoxGeometry& g = box(o);
  for (int a = 0; a < 3; ++a)
    if (a != axis && std::abs(p[a] - g.center[a]) > g.half_extents[a]) return false;
  return true;
}

const char* unmodelled(const ObjectSpec& o) {
  return box(o).rotation != Eigen::Matrix3d::Identity() ? "a rotated box" : nullptr;
}

// The convex hull of points in a plane, counter-clockwise (Andrew's monotone chain).
Outline convex_hull(Outline p) {
  std::sort(p.begin(), p.end());
  p.erase(std::unique(p.begin(), p.end()), p.end());
  if (p.size() < 3) return p;
  const auto cross = [](const auto& o, const auto& a, const auto& b) {
    return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
  };
  Outline hull(2 * p.size());
  std::size_t k = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  for (std::size_t i = p.size() - 1, lower = k + 1; i-- > 0;) {
    while (k >= lower && cross(hull[k - 2], hull[k - 1], p[i]) <= 0) --k;
    hull[k++] = p[i];
  }
  hull.resize(k - 1);
  return hull;
}

// the convex hull of its eight corners
Outline outline(const ObjectSpec& o, int h, int v) {
  const BoxGeometry& g = box(o);
  Outline points;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d local((corner & 1 ? 1 : -1) * g.half_extents.x(), (corner & 2 ? 1 : -1) * g.half_extents.y(),
                                (corner & 4 ? 1 : -1) * g.half_extents.z());
    const Eigen::Vector3d p = g.center + g.rotation * local;
    points.emplace_back(p[h], p[v]);
  }
  return convex_hull(std::move(points));
}

Environment::ObjectId add(Environment& env, const ObjectSpec& o) {
  const BoxGeometry& g = box(o);
  return env.add_box(g.center, g.half_extents, o.contact, Eigen::Quaterniond(g.rotation));
}

void grow(ObjectSpec& o, double by) { std::get<BoxGeometry>(o.geometry).half_extents.array() += by; }

}  // namespace

const ShapeType& BoxGeometry::type() {
  static const ShapeType type{
      keys().name, keys().names(), true,         read,        origin,     frame,   inside, ray_meets,
      can_push,    face_alignment, aligned_face, within_face, unmodelled, outline, add,    grow};
  return type;
}

}  // namespace mvdc::sim
