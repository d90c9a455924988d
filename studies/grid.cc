#include "studies/grid.h"

#include <limits>

#include <fmt/format.h>

namespace mvdc::studies {

double Grid::points(const std::vector<long>& sizes) {
  double points = 1.0;
  for (long s : sizes) points *= static_cast<double>(s);
  return points;
}

Grid::Grid(std::vector<long> sizes, long max_points, long parts) : sizes_(std::move(sizes)) {
  const double total = points(sizes_);
  // (a long holds less than 2^63, the double of LONG_MAX)
  if (total / static_cast<double>(parts) > static_cast<double>(max_points) ||
      !(total < static_cast<double>(std::numeric_limits<long>::max()))) {
    std::string shape;
    for (long s : sizes_) shape += fmt::format("{}{}", shape.empty() ? "" : " x ", s);
    throw GridTooLarge(parts > 1 ? fmt::format("{} = {:.4g} points, {:.4g} in each of {} parts; at most {} per part",
                                               shape, total, total / static_cast<double>(parts), parts, max_points)
                                 : fmt::format("{} = {:.4g} points; at most {}", shape, total, max_points),
                       total);
  }
  size_ = static_cast<long>(total);
}

std::vector<long> Grid::at(long index) const {
  std::vector<long> out(sizes_.size());
  for (std::size_t axis = sizes_.size(); axis-- > 0;) {
    out[axis] = index % sizes_[axis];
    index /= sizes_[axis];
  }
  return out;
}

long Grid::index(const std::vector<long>& indices) const {
  long out = 0;
  for (std::size_t axis = 0; axis < sizes_.size(); ++axis) out = out * sizes_[axis] + indices[axis];
  return out;
}

}  // namespace mvdc::studies
