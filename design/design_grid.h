// The grid of a design (docs/design.md): the product of every parameter's values() in
// declaration order, the last parameter varying fastest; a point's index is its row.
#pragma once

#include <string>
#include <vector>

#include "design/design_spec.h"
#include "studies/grid.h"

namespace mvdc::design {

/// The most points one design may have.
inline constexpr long kMaxDesignPoints = 100'000;

struct DesignGrid {
  std::vector<std::vector<std::string>> axes;  ///< per parameter, its values() (YAML texts)
  studies::Grid points;                        ///< the points: one axis per parameter
  long size = 0;                               ///< points (0: no parameter)

  /// The values (one per parameter) of point `point`, 0 <= point < size.
  std::vector<std::string> at(long point) const;
};

/// The spec's grid. Throws ConfigError (at the first parameter) above kMaxDesignPoints.
DesignGrid design_grid(const DesignSpec& spec);

}  // namespace mvdc::design
