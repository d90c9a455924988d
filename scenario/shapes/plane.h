// A half-space's geometry and keys (its ShapeType: plane.cc): `normal`, `offset`, world coordinates.
#pragma once

#include <Eigen/Core>

#include "scenario/shapes/shape_keys.h"

namespace mvdc::sim {

struct ShapeType;

struct PlaneGeometry {
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< outward (unit), world
  double offset = 0.0;                                ///< m: n.p <= offset is inside

  static const ShapeType& type();  ///< plane.cc
  static const ShapeKeys& keys() {
    static const ShapeKeys k{
        "plane",
        "a half-space",
        {custom_param("normal", "list of 3 numbers", "", "outward normal, not zero (required for a plane)"),
         with_default(number_param("offset", "m", "n.p <= offset is inside"), 0.0)}};
    return k;
  }
};

}  // namespace mvdc::sim
