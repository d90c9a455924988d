// Discrete-time integration of a mass-spring-damper in relative coordinates e = x - x_ref:
//
//   M e'' + D e' + K e = f          (M, D, K: axes x axes; f held constant over one period)
//
// kSemiImplicitEuler: e'' = M^-1 (f - D e' - K e); e' += dt e''; e += dt e'. Stable while the
//   period is short against the fastest mode (dt * omega well below 2); first-order accurate.
// kExact: [e; e'](k+1) = Phi [e; e'](k) + Gamma f(k), with Phi = exp(A dt) and Gamma the
//   zero-order-hold input matrix, computed once at build time: exact for a piecewise-constant
//   force at any step size, with no stability limit.
#pragma once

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

  Integrator method() const { return method_; }
  double dt() const { return dt_; }

 private:
  Integrator method_;
  double dt_;
  AxisMatrix mass_inverse_, damping_, stiffness_;
  StateMatrix phi_;
  InputMatrix gamma_;
};

}  // namespace mvdc
