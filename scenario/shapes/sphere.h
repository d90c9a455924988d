// A sphere's geometry and keys (its ShapeType: sphere.cc): `center`, `radius`.
#pragma once

#include <Eigen/Core>

#include "scenario/shapes/shape_keys.h"

namespace mvdc::sim {

struct ShapeType;

struct SphereGeometry {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< m, world
  double radius = 0.0;                               ///< m

  static const ShapeType& type();  ///< sphere.cc
  static const ShapeKeys& keys() {
    static const ShapeKeys k{"sphere", "a sphere", {shape_center_key(), shape_radius_key()}};
    return k;
  }
};

}  // namespace mvdc::sim
