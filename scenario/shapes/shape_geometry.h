// An environment object's geometry: one of the shapes (scenario/shapes/<shape>.h). The variant
// is the shapes' registration: its index finds the shape's ShapeType (shape_type.h) and keys.
#pragma once

#include <cstddef>
#include <utility>
#include <variant>
#include <vector>

#include "scenario/shapes/box.h"
#include "scenario/shapes/cylinder.h"
#include "scenario/shapes/plane.h"
#include "scenario/shapes/sphere.h"

namespace mvdc::sim {

/// Every shape, in the order the messages list them (one line per shape).
using ShapeGeometry = std::variant<BoxGeometry, PlaneGeometry, SphereGeometry, CylinderGeometry>;

/// Every shape's keys, in the variant's order.
inline const std::vector<const ShapeKeys*>& shape_keys() {
  static const std::vector<const ShapeKeys*> all = []<std::size_t... I>(std::index_sequence<I...>) {
    return std::vector<const ShapeKeys*>{&std::variant_alternative_t<I, ShapeGeometry>::keys()...};
  }
  (std::make_index_sequence<std::variant_size_v<ShapeGeometry>>{});
  return all;
}

}  // namespace mvdc::sim
