#include "analysis/contact_face.h"

#include <limits>

#include "scenario/shapes/shape_type.h"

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
    if (const auto face = sim::shape_type(o).aligned_face(o, p, world_in_task))
      return Face{static_cast<int>(k), face->normal, face->offset, face->axis};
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
