// A finite cylinder's geometry and keys (its ShapeType: cylinder.cc): `center`, `radius`,
// `length` (end cap to end cap), `axis` (world).
#pragma once

#include <Eigen/Core>

#include "scenario/shapes/shape_keys.h"

namespace mvdc::sim {

struct ShapeType;

struct CylinderGeometry {
  Eigen::Vector3d center = Eigen::Vector3d::Zero();  ///< m, world
  double radius = 0.0;                               ///< m
  double length = 0.0;                               ///< m, end cap to end cap
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();   ///< unit, world

  static const ShapeType& type();  ///< cylinder.cc
  static const ShapeKeys& keys() {
    static const ShapeKeys k{
        "cylinder",
        "a cylinder",
        {shape_center_key(), shape_radius_key(),
         custom_param("length", "number", "m", "along its axis, end cap to end cap, positive (required)"),
         custom_param("axis", "list of 3 numbers", "",
                      "world direction of its axis, not zero, any length (required for a cylinder)")}};
    return k;
  }
};

}  // namespace mvdc::sim
