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
// its state (pack, plain doubles; packed() reads them in place) and replaces them with
// set_diagonal, which needs no allocation; for kExact it recomputes Phi and Gamma per axis
// (diagonal gains decouple the axes).
//
// The step itself is a size-specialised kernel (msd_step / msd_acceleration below, framework/
// axis_kernels.h) that works in place on plain arrays: a node runs it on its state pool with the
// coefficients pack() wrote there, with no copy of the integrator.
#pragma once

#include <span>
#include <string>

#include "framework/axis_kernels.h"
#include "framework/types.h"

namespace mvdc {

enum class Integrator { kSemiImplicitEuler, kExact };

/// Integrator names as written in YAML: "semi_implicit_euler", "exact".
std::string integrator_name(Integrator integrator);

/// Where an integrator's coefficients are: column-major arrays of M^-1, D, K (n x n each) and,
/// for kExact, Phi (2n x 2n) and Gamma (2n x n). Either an MsdIntegrator's own
/// (MsdIntegrator::coefficients) or the packed copy in a node's state (MsdIntegrator::packed).
struct MsdCoefficients {
  Integrator method;
  int axes;
  double dt;  ///< s
  const double* mass_inverse;
  const double* damping;
  const double* stiffness;
  const double* phi;    ///< kExact only
  const double* gamma;  ///< kExact only
};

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

  /// The integrator's own coefficients (valid while it lives).
  MsdCoefficients coefficients() const;
  /// The coefficients in `packed` (pack()'s layout, from an integrator of this method, axes and
  /// period), read in place.
  MsdCoefficients packed(std::span<const double> packed) const {
    const auto n = static_cast<std::size_t>(axes());
    const double* p = packed.data();
    const bool exact = method_ == Integrator::kExact;
    return {method_,
            axes(),
            dt_,
            p,
            p + n * n,
            p + 2 * n * n,
            exact ? p + 3 * n * n : nullptr,
            exact ? p + 7 * n * n : nullptr};
  }

  /// Doubles pack() writes: M^-1, D, K (axes x axes each, column-major), then for kExact Phi
  /// (2 axes x 2 axes) and Gamma (2 axes x axes).
  std::size_t packed_size() const {
    const auto n = static_cast<std::size_t>(axes());
    return 3 * n * n + (method_ == Integrator::kExact ? 6 * n * n : 0);
  }
  /// Writes the coefficients into `out` (packed_size() doubles).
  void pack(std::span<double> out) const;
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

/// e'' = M^-1 (f - D e' - K e), n = c.axes values each; dde must not alias the inputs.
template <int N>
[[gnu::always_inline]] inline void msd_acceleration(const MsdCoefficients& c, const double* e, const double* de,
                                                    const double* f, double* dde) {
  const int n = kernels::count<N>(c.axes);
  double t[kMaxAxes];
  for (int r = 0; r < n; ++r)
    t[r] = (f[r] - kernels::row_dot<N>(c.damping, n, r, de)) - kernels::row_dot<N>(c.stiffness, n, r, e);
  kernels::multiply<N>(c.mass_inverse, n, t, dde);
}

/// Advances (e, e') by one period c.dt under the force f held over it, in place.
template <int N>
[[gnu::always_inline]] inline void msd_step(const MsdCoefficients& c, double* e, double* de, const double* f) {
  const int n = kernels::count<N>(c.axes);
  if (c.method == Integrator::kSemiImplicitEuler) {
    double dde[kMaxAxes];
    msd_acceleration<N>(c, e, de, f, dde);
    for (int r = 0; r < n; ++r) de[r] += c.dt * dde[r];
    for (int r = 0; r < n; ++r) e[r] += c.dt * de[r];
    return;
  }
  // [e; e'] <- Phi [e; e'] + Gamma f, through Eigen's product for the fixed-capacity types (the
  // order of the results before the kernels)
  using State = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 2 * kMaxAxes, 1>;
  State z(2 * n), next(2 * n);
  for (int r = 0; r < n; ++r) {
    z[r] = e[r];
    z[n + r] = de[r];
  }
  next.noalias() = Eigen::Map<const MsdIntegrator::StateMatrix>(c.phi, 2 * n, 2 * n) * z;
  next.noalias() +=
      Eigen::Map<const MsdIntegrator::InputMatrix>(c.gamma, 2 * n, n) * Eigen::Map<const AxisVector>(f, n);
  for (int r = 0; r < n; ++r) {
    e[r] = next[r];
    de[r] = next[n + r];
  }
}

}  // namespace mvdc
