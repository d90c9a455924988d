// Discrete-time integration of a mass-spring-damper in relative coordinates e = x - x_ref:
//
//   M e'' + D e' + K e = f          (M, D, K: axes x axes; f held constant over one period)
//
// kSemiImplicitEuler: e'' = M^-1 (f - D e' - K e); e' += dt e''; e += dt e'. Stable while the
//   period is short against the fastest mode (dt * omega well below 2); first-order accurate.
// kExact: [e; e'](k+1) = Phi [e; e'](k) + Gamma f(k), with Phi = exp(A dt) and Gamma the
//   zero-order-hold input matrix, computed once at build time: exact for a piecewise-constant
//   force at any step size, with no stability limit.
//
// Run-time gains (bumpless retuning, docs/tasks.md): a node keeps its integrator's coefficients in
// its state (pack / unpack, plain doubles) and replaces them with set_diagonal, which needs no
// allocation; for kExact it recomputes Phi and Gamma per axis (diagonal gains decouple the axes).
#pragma once

#include <span>
#include <string>

#include "framework/types.h"

namespace mvdc {

enum class Integrator { kSemiImplicitEuler, kExact };

/// Integrator names as written in YAML: "semi_implicit_euler", "exact".
std::string integrator_name(Integrator integrator);

class MsdIntegrator {
 public:
  using StateMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2 * kMaxAxes, 2 * kMaxAxes>;
  using InputMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, 2 * kMaxAxes, kMaxAxes>;

  /// Precomputes everything for period `dt` (s). `mass` must be invertible.
  MsdIntegrator(Integrator method, const AxisMatrix& mass, const AxisMatrix& damping, const AxisMatrix& stiffness,
                double dt);

  /// Advances (e, de) by one period under force f; no allocation.
  void step(AxisVector& e, AxisVector& de, const AxisVector& f) const;
  /// e'' = M^-1 (f - D de - K e)
  void acceleration(const AxisVector& e, const AxisVector& de, const AxisVector& f, AxisVector& dde) const;

  /// Doubles pack() writes: M^-1, D, K (axes x axes each, column-major), then for kExact Phi
  /// (2 axes x 2 axes) and Gamma (2 axes x axes).
  std::size_t packed_size() const;
  /// Writes the coefficients into `out` (packed_size() doubles).
  void pack(std::span<double> out) const;
  /// Loads coefficients that pack() wrote from an integrator of the same method, axes and period;
  /// no allocation.
  void unpack(std::span<const double> in);
  /// Replaces the gains with diagonal ones (M_ii > 0, D_ii >= 0, K_ii >= 0; kg, N*s/m, N/m) and
  /// recomputes the discretization; no allocation. kExact: per axis, Phi and Gamma from the
  /// exponential of the 3 x 3 augmented matrix [[0, 1, 0], [-k/m, -d/m, 1/m], [0, 0, 0]] dt.
  void set_diagonal(const AxisVector& mass, const AxisVector& damping, const AxisVector& stiffness);

  Integrator method() const { return method_; }
  int axes() const { return static_cast<int>(mass_inverse_.rows()); }
  double dt() const { return dt_; }

 private:
  Integrator method_;
  double dt_;
  AxisMatrix mass_inverse_, damping_, stiffness_;
  StateMatrix phi_;
  InputMatrix gamma_;
};

}  // namespace mvdc
