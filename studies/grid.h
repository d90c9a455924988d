// The points of a study: the product of its axes (a sweep's cases x --param values x samples, a
// stability map's values x dead times, a design's parameter levels), numbered in mixed radix, the
// first axis slowest and the last fastest; a point's number is its job's and its table row's.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace mvdc::studies {

/// A grid with more points per part than allowed. points(): the product of the axis sizes, a
/// double (it need not fit a long), so that the front end can name it in its own message.
class GridTooLarge : public std::length_error {
 public:
  GridTooLarge(const std::string& message, double points) : std::length_error(message), points_(points) {}
  double points() const { return points_; }

 private:
  double points_;
};

class Grid {
 public:
  /// No axis: one point.
  Grid() = default;
  /// Axes of these sizes (each >= 0), first slowest. Throws GridTooLarge when the product of the
  /// sizes over `parts` (the shards it is split into) exceeds `max_points`; the product is taken
  /// in double, so a grid too large for a long is refused, not wrapped.
  Grid(std::vector<long> sizes, long max_points, long parts = 1);

  /// The number of points: the product of the axis sizes.
  long size() const { return size_; }
  std::size_t axes() const { return sizes_.size(); }
  long axis_size(std::size_t axis) const { return sizes_[axis]; }

  /// The per-axis indices of point `index`, 0 <= index < size().
  std::vector<long> at(long index) const;
  /// The point of per-axis indices (the inverse of at).
  long index(const std::vector<long>& indices) const;

  /// The product of `sizes` in double (what the limit is checked with).
  static double points(const std::vector<long>& sizes);

 private:
  std::vector<long> sizes_;
  long size_ = 1;
};

}  // namespace mvdc::studies
