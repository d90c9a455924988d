#include "sim/analysis/contact_face.h"

#include <limits>

namespace mvdc::analysis {

int world_component(const std::string& axis) {
  if (axis == "x") return 0;
  if (axis == "y") return 1;
  if (axis == "z") return 2;
  return -1;
}

Eigen::Vector3d to_world(const AxisVector& x, const std::vector<std::string>& axes) {
  Eigen::Vector3d p = Eigen::Vector3d::Zero();
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const int w = world_component(axes[a]);
    if (w >= 0) p[w] = x[static_cast<Eigen::Index>(a)];
  }
  return p;
}

std::optional<Face> face_containing(const std::vector<sim::ObjectSpec>& objects, const Eigen::Vector3d& p,
                                    const std::vector<bool>& world_in_task) {
  for (std::size_t k = 0; k < objects.size(); ++k) {
    const sim::ObjectSpec& o = objects[k];
    if (!o.present) continue;
    if (o.kind == sim::ObjectSpec::Kind::kPlane) {
      if (o.normal.dot(p) < o.offset) return Face{static_cast<int>(k), o.normal, o.offset, -1};
      continue;
    }
    const Eigen::Vector3d d = (p - o.center).cwiseAbs();
    if (!((d.array() < o.half_extents.array()).all())) continue;
    Face best;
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
          best = Face{static_cast<int>(k), n, offset, a};
        }
      }
    }
    if (best.object >= 0) return best;
  }
  return std::nullopt;
}

AxisVector normal_on_axes(const Face& face, const std::vector<std::string>& axes) {
  AxisVector nt = AxisVector::Zero(static_cast<Eigen::Index>(axes.size()));
  for (std::size_t a = 0; a < axes.size(); ++a) {
    const int w = world_component(axes[a]);
    if (w >= 0) nt[static_cast<Eigen::Index>(a)] = face.normal[w];
  }
  return nt;
}

std::vector<double> proximity_in_contact(const std::vector<sim::ProximitySpec>& sensors, const Face& face) {
  std::vector<double> d(kMaxProximityChannels, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < sensors.size() && i < d.size(); ++i) {
    if (sensors[i].direction.dot(face.normal) < 0.0) d[i] = 0.0;
  }
  return d;
}

}  // namespace mvdc::analysis
