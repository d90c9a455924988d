// The MVDFC graphs written by hand with fixed-size Eigen types: no graph, no virtual calls, no
// run-time sizes. Same equations and the same floating-point operation order as the framework
// (framework/controller.cc, layers/virtual_dynamics.cc, framework/msd_integrator.cc,
// layers/impedance.cc, virtual_forces/*.cc), so that its outputs equal the configured graph's
// bit for bit:
//
//   * a matrix-vector product sums over the columns in order, ((a0 + a1) + a2), which is what
//     Eigen does for the framework's fixed-capacity dynamic types (coefficient-based product,
//     sequential redux); fixed-size Eigen would sum a 3-vector as a0 + (a1 + a2) (unrolled tree),
//     so mul()/mul_transposed()/dot() below spell the order out;
//   * a summed force starts from zero (0 + v turns -0 into +0), like Controller's force_sum;
//   * the low-pass runs even when alpha = 1 (y += 1 * (u - y) is not always u);
//   * the impedance uses (-D) element by element, like Eigen's lazy product of -D.
//
// Precomputed values (M^-1, D from damping_ratio) are computed the way the node factories do.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include <Eigen/Core>
#include <Eigen/LU>

#include "framework/control_output.h"
#include "framework/types.h"

namespace mvdc::bench {

template <int R, int C = 1>
using Mat = Eigen::Matrix<double, R, C>;

#define MVDC_BENCH_INLINE [[gnu::always_inline]] inline

/// y = A x, accumulated over the columns in order.
template <int R, int C>
MVDC_BENCH_INLINE Mat<R> mul(const Mat<R, C>& a, const Mat<C>& x) {
  Mat<R> y = a.col(0) * x[0];
  for (int c = 1; c < C; ++c) y += a.col(c) * x[c];
  return y;
}

/// y = A^T x, accumulated over the rows of A in order.
template <int R, int C>
MVDC_BENCH_INLINE Mat<C> mul_transposed(const Mat<R, C>& a, const Mat<R>& x) {
  Mat<C> y = a.row(0).transpose() * x[0];
  for (int r = 1; r < R; ++r) y += a.row(r).transpose() * x[r];
  return y;
}

template <int N>
MVDC_BENCH_INLINE double dot(const Mat<N>& a, const Mat<N>& b) {
  double s = a[0] * b[0];
  for (int i = 1; i < N; ++i) s += a[i] * b[i];
  return s;
}

/// Every coefficient finite (Eigen's allFinite() of a 3 x 7 matrix is an out-of-line unrolled
/// compare; this is one branch-free pass the compiler vectorizes).
template <int R, int C>
MVDC_BENCH_INLINE bool all_finite(const Mat<R, C>& m) {
  bool ok = true;
  for (int i = 0; i < R * C; ++i) ok &= std::abs(m.data()[i]) <= std::numeric_limits<double>::max();
  return ok;
}

/// D = 2 zeta sqrt(K M) per axis (layers/damping.cc).
template <int N>
inline Mat<N, N> damping_from_ratio(const Mat<N, N>& mass, const Mat<N, N>& stiffness, double zeta) {
  Mat<N, N> d = Mat<N, N>::Zero();
  for (int i = 0; i < N; ++i) d(i, i) = 2.0 * zeta * std::sqrt(stiffness(i, i) * mass(i, i));
  return d;
}

template <int N>
struct LayerParams {
  Mat<N, N> mass = Mat<N, N>::Identity(), stiffness = Mat<N, N>::Zero(), damping = Mat<N, N>::Zero();
};

template <int N>
struct HandParams {
  double period = 0.001;
  Mat<N> target = Mat<N>::Zero();
  // approach layer (only with kProximity)
  LayerParams<N> approach;
  int channel = 0;
  Mat<N> direction = Mat<N>::Zero();  // unit
  double range = 0.05, c_max = 0.0;
  double exponent = 2.0;  // a run-time value, like the node's: pow(x, 2.0) folded to x * x could differ in the last bit
  // force_control layer: force_error_integral
  LayerParams<N> force_control;
  Mat<N> gain = Mat<N>::Zero(), desired = Mat<N>::Zero(), clamp = Mat<N>::Zero();
  double enable_above = 1.0, disable_below = 0.5;
  // admittance layer: delayed_external_force
  LayerParams<N> admittance;
  double alpha = 1.0;
  Mat<N> input_gain = Mat<N>::Ones();
  // impedance
  Mat<N, N> impedance_stiffness = Mat<N, N>::Zero(), impedance_damping = Mat<N, N>::Zero();
};

template <int N, int J>
struct HandInput {
  Mat<J> q, dq;
  Mat<N> x, dx;
  Mat<N, J> jacobian;
  Mat<N> force;
  std::array<double, kMaxProximityChannels> proximity;
};

template <int N, int J>
struct HandOutput {
  Mat<N> task_force = Mat<N>::Zero();
  Mat<J> torque = Mat<J>::Zero();
  std::uint32_t faults = kFaultNone;
};

/// target -> [approach (proximity)] -> force_control (integral) -> admittance (F_ext) -> impedance.
/// kDelay: dead time of delayed_external_force in periods; kClamp: the integral has a clamp.
template <int N, int J, bool kProximity, int kDelay = 0, bool kClamp = false>
class HandMvdfc {
 public:
  struct Motion {
    Mat<N> x = Mat<N>::Zero(), dx = Mat<N>::Zero(), ddx = Mat<N>::Zero();
  };
  struct Layer {
    Mat<N, N> mass_inverse, damping, stiffness;
    Mat<N> e = Mat<N>::Zero(), de = Mat<N>::Zero();
    Motion motion;
  };

  explicit HandMvdfc(const HandParams<N>& p) : p_(p) {
    auto init = [](Layer& l, const LayerParams<N>& lp) {
      // MsdIntegrator inverts the run-time sized mass (LU); do the same for the same bits
      const AxisMatrix m = lp.mass;
      const AxisMatrix inverse = m.inverse();
      l.mass_inverse = inverse;
      l.damping = lp.damping;
      l.stiffness = lp.stiffness;
    };
    init(approach_, p.approach);
    init(force_control_, p.force_control);
    init(admittance_, p.admittance);
    negative_impedance_damping_ = -p.impedance_damping;
  }

  void reset(const HandInput<N, J>& in) {
    target_.x = p_.target;
    target_.dx.setZero();
    target_.ddx.setZero();
    auto start = [&in](Layer& l, const Motion& ref) {  // at the tool, at rest
      l.motion.x = in.x;
      l.motion.dx.setZero();
      l.e = l.motion.x - ref.x;
      l.de = -ref.dx;
      l.motion.ddx = ref.ddx;
    };
    if constexpr (kProximity) start(approach_, target_);
    start(force_control_, kProximity ? approach_.motion : target_);
    start(admittance_, force_control_.motion);
    integral_.setZero();
    active_.setZero();
    filter_.setZero();
    for (auto& slot : ring_) slot.setZero();
    index_ = 0;
    out_ = {};
  }

  const HandOutput<N, J>& step(const HandInput<N, J>& in, double dt) {
    out_.faults = kFaultNone;
    if (!(all_finite(in.q) & all_finite(in.dq) & all_finite(in.x) & all_finite(in.dx) & all_finite(in.jacobian))) {
      out_.faults |= kFaultBadRobotState;
      out_.task_force.setZero();
      out_.torque.setZero();
      return out_;
    }
    const double ratio = dt / p_.period;
    const double periods = std::round(ratio);
    const bool period_ok = std::isfinite(ratio) && periods >= 1.0 && std::abs(ratio - periods) <= 1e-6 * periods;
    const bool force_ok = all_finite(in.force);
    if (!period_ok) out_.faults |= kFaultBadPeriod;
    if (!force_ok) out_.faults |= kFaultBadForceSignal;
    if (period_ok && force_ok) {
      const long count = static_cast<long>(periods);
      for (long s = 0; s < count; ++s) advance(in);
    }
    // with bad inputs the virtual objects hold and the impedance follows its reference at rest
    command(in, !(period_ok && force_ok));
    return out_;
  }

  const Motion& approach() const { return approach_.motion; }
  const Motion& force_control() const { return force_control_.motion; }
  const Motion& admittance() const { return admittance_.motion; }
  const Mat<N>& integral() const { return integral_; }
  const Mat<N>& active() const { return active_; }

 private:
  double damping_at(double distance) const {
    if (!(distance < p_.range)) return 0.0;
    const double closeness = 1.0 - std::max(distance, 0.0) / p_.range;
    return p_.c_max * std::pow(closeness, p_.exponent);
  }

  // one force into a summed force, with the framework's non-finite guard
  void add_force(Mat<N>& sum, Mat<N> value) {
    if (!all_finite(value)) {
      out_.faults |= kFaultNonFiniteState;
      value.setZero();
    }
    sum = Mat<N>::Zero();
    sum += value;
  }

  void advance_layer(Layer& l, const Motion& ref, const Mat<N>& f) {
    const double dt = p_.period;
    Mat<N> dde = mul(l.mass_inverse, Mat<N>(f - mul(l.damping, l.de) - mul(l.stiffness, l.e)));
    l.de += dt * dde;
    l.e += dt * l.de;
    dde = mul(l.mass_inverse, Mat<N>(f - mul(l.damping, l.de) - mul(l.stiffness, l.e)));
    l.motion.x = ref.x + l.e;
    l.motion.dx = ref.dx + l.de;
    l.motion.ddx = ref.ddx + dde;
    if (!(all_finite(l.motion.x) & all_finite(l.motion.dx) & all_finite(l.motion.ddx))) {
      out_.faults |= kFaultNonFiniteState;
    }
  }

  void advance(const HandInput<N, J>& in) {
    // stage 1: every force from the motion at the period start
    Mat<N> approach_sum;
    if constexpr (kProximity) {
      const double c = damping_at(in.proximity[static_cast<std::size_t>(p_.channel)]);
      const double approach = dot(approach_.motion.dx, p_.direction);
      Mat<N> f = Mat<N>::Zero();
      if (c > 0.0 && approach > 0.0) f = -c * approach * p_.direction;
      add_force(approach_sum, f);
    }
    Mat<N> integral_force;
    for (int a = 0; a < N; ++a) {
      const double sensed = in.force[a];
      const double sign = p_.desired[a] < 0.0 ? -1.0 : 1.0;
      const double contact = sign * sensed;
      double& integral = integral_[a];
      double& active = active_[a];
      if (active == 0.0 && contact > p_.enable_above) active = 1.0;
      if (active != 0.0 && contact < p_.disable_below) {
        active = 0.0;
        integral = 0.0;
      }
      if (active != 0.0) {
        integral += p_.gain[a] * (sensed - p_.desired[a]) * p_.period;
        if constexpr (kClamp) integral = std::clamp(integral, -p_.clamp[a], p_.clamp[a]);
      }
      integral_force[a] = integral;
    }
    Mat<N> force_control_sum;
    add_force(force_control_sum, integral_force);
    ring_[index_] = in.force;
    const int read = (index_ + 1) % (kDelay + 1);
    // without a filter the delayed sample itself, bit for bit
    if (p_.alpha == 1.0) filter_ = ring_[static_cast<std::size_t>(read)];
    else filter_ += p_.alpha * (ring_[static_cast<std::size_t>(read)] - filter_);
    index_ = read;
    Mat<N> admittance_sum;
    add_force(admittance_sum, p_.input_gain.cwiseProduct(filter_));
    // stage 2: the layers from the top
    if constexpr (kProximity) advance_layer(approach_, target_, approach_sum);
    advance_layer(force_control_, kProximity ? approach_.motion : target_, force_control_sum);
    advance_layer(admittance_, force_control_.motion, admittance_sum);
  }

  void command(const HandInput<N, J>& in, bool held) {
    const Motion& ref = admittance_.motion;
    Mat<N> task_force = held ? mul(negative_impedance_damping_, Mat<N>(in.dx))
                             : mul(negative_impedance_damping_, Mat<N>(in.dx - ref.dx));
    task_force -= mul(p_.impedance_stiffness, Mat<N>(in.x - ref.x));
    const Mat<J> torque = mul_transposed(in.jacobian, task_force);
    out_.task_force.setZero();
    out_.task_force += task_force;
    out_.torque.setZero();
    out_.torque += torque;
    if (!(all_finite(out_.torque) & all_finite(out_.task_force))) {
      out_.faults |= kFaultNonFiniteCommand;
      out_.torque.setZero();
      out_.task_force.setZero();
    }
  }

  HandParams<N> p_;
  Mat<N, N> negative_impedance_damping_;
  Motion target_;
  Layer approach_, force_control_, admittance_;
  Mat<N> integral_ = Mat<N>::Zero(), active_ = Mat<N>::Zero(), filter_ = Mat<N>::Zero();
  std::array<Mat<N>, kDelay + 1> ring_{};
  int index_ = 0;
  HandOutput<N, J> out_;
};

}  // namespace mvdc::bench
