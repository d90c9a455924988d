// Size-specialised loops for the control step (docs/performance.md).
//
// A kernel is a template on the axis count N: 1, 2, 3 or 6 are fixed at build time, so the
// compiler unrolls the loops and keeps the values in registers; Eigen::Dynamic is the fallback for
// any other count, read at run time. with_axis_count() picks the instantiation once per call.
//
// Matrices are column-major n x n arrays of doubles (an AxisMatrix's data(), or a node's packed
// state). The products keep the operation order of Eigen's coefficient-based product on the
// fixed-capacity types of framework/types.h: y_r = ((a_r0 x_0 + a_r1 x_1) + a_r2 x_2) + ...
// (fixed-size Eigen would sum a 3-vector as a_r0 x_0 + (a_r1 x_1 + a_r2 x_2)), so a kernel gives the
// same bits as the Eigen expression it replaces.
#pragma once

#include <cmath>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "framework/types.h"

namespace mvdc::kernels {

/// The axis count a kernel runs with: N itself, or `n` for Eigen::Dynamic.
template <int N>
[[gnu::always_inline]] inline int count(int n) {
  if constexpr (N == Eigen::Dynamic) return n;
  else return N;
}

/// Calls f(std::integral_constant<int, N>{}) with N = n for n in {1, 2, 3, 6}, Eigen::Dynamic
/// otherwise.
template <class F>
[[gnu::always_inline]] inline decltype(auto) with_axis_count(int n, F&& f) {
  switch (n) {
    case 1: return f(std::integral_constant<int, 1>{});
    case 2: return f(std::integral_constant<int, 2>{});
    case 3: return f(std::integral_constant<int, 3>{});
    case 6: return f(std::integral_constant<int, 6>{});
    default: return f(std::integral_constant<int, Eigen::Dynamic>{});
  }
}

/// Row r of the column-major n x n matrix `a` times x, summed over the columns in order.
template <int N>
[[gnu::always_inline]] inline double row_dot(const double* a, int n_, int r, const double* x) {
  const int n = count<N>(n_);
  double s = a[r] * x[0];
  for (int c = 1; c < n; ++c) s += a[r + c * n] * x[c];
  return s;
}

/// y = A x (A column-major n x n); y must not alias x.
template <int N>
[[gnu::always_inline]] inline void multiply(const double* a, int n_, const double* x, double* y) {
  const int n = count<N>(n_);
  for (int r = 0; r < n; ++r) y[r] = row_dot<N>(a, n, r, x);
}

/// y = a + b, element by element.
template <int N>
[[gnu::always_inline]] inline void add(const double* a, const double* b, int n_, double* y) {
  const int n = count<N>(n_);
  for (int r = 0; r < n; ++r) y[r] = a[r] + b[r];
}

/// Whether all n values are finite, in one branch-free pass: |v| <= DBL_MAX is false for NaN and
/// +-inf (Eigen's allFinite() on a run-time sized matrix is an out-of-line (x - x == x - x).all()).
[[gnu::always_inline]] inline bool all_finite(const double* v, Eigen::Index n) {
  bool ok = true;
  for (Eigen::Index i = 0; i < n; ++i) ok &= std::abs(v[i]) <= std::numeric_limits<double>::max();
  return ok;
}

template <class Derived>
[[gnu::always_inline]] inline bool all_finite(const Eigen::PlainObjectBase<Derived>& m) {
  return all_finite(m.data(), m.size());
}

/// all_finite of task-space vectors of one size, unrolled for the kernel sizes.
template <class... Vectors>
[[gnu::always_inline]] inline bool all_finite_axes(const AxisVector& first, const Vectors&... rest) {
  const auto n = static_cast<int>(first.size());
  return with_axis_count(n, [&](auto axes) {
    constexpr int N = decltype(axes)::value;
    return (all_finite(first.data(), count<N>(n)) && ... && all_finite(rest.data(), count<N>(n)));
  });
}

}  // namespace mvdc::kernels
