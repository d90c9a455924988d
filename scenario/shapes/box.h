// A box's geometry and keys (its ShapeType: box.cc): `center`, `size`, `orientation`.
#pragma once

#include <Eigen/Core>

#include "scenario/shapes/shape_keys.h"

namespace mvdc::sim {

struct ShapeType;

struct BoxGeometry {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();        ///< m, world
  Eigen::Vector3d half_extents = Eigen::Vector3d::Zero();  ///< m, along its own axes
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  ///< its axes in the world (columns)

  static const ShapeType& type();  ///< box.cc
  static const ShapeKeys& keys() {
    static const ShapeKeys k{
        "box",
        "a box",
        {shape_center_key(),
         custom_param("size", "list of 3 numbers", "m",
                      "full extents along its own x, y, z, each positive (required for a box)"),
         with_default_text(custom_param("orientation", "mapping", "",
                                        "its axes in the world, as `rotation_axis` (list of 3, not zero) with "
                                        "`rotation_angle` (deg, right-handed), or `rpy` (deg: R = Rz(yaw) Ry(pitch) "
                                        "Rx(roll)), the forms of a graph's task_frame"),
                           "the world axes")}};
    return k;
  }
};

}  // namespace mvdc::sim
