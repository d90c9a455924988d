// The graphs of the benchmarks, their hand-written twins, and one shared input sequence for both.
//
//   kind 2d: graphs/mvdfc.yaml, the paper's 3-layer graph on (x, z), 2 joints;
//   kind 3d: the 4-layer graph of graphs/mvdfc_proximity.yaml on (x, y, z), 7 joints (inline below);
//   kind 3d_full (check only): the 3-D graph with full (non-diagonal) M, D, K, a dead time, a
//     low-pass, an input gain and a clamp, to prove the arithmetic matches in general.
#pragma once

#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "framework/controller.h"
#include "framework/graph_builder.h"
#include "layers/builtins.h"
#include "tests/bench/hand_mvdfc.h"

namespace mvdc::bench {

inline std::string graph_2d_path() { return std::string(MVDC_SOURCE_DIR) + "/graphs/mvdfc.yaml"; }

/// graphs/mvdfc_proximity.yaml on three axes.
inline const char* const kGraph3d = R"(
axes: [x, y, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.5, 0.0, -0.505]
  approach:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 1.5
    virtual_forces:
      - type: proximity
        channel: 0
        direction: [0, 0, -1]
        range: 0.05
        damping: 400
        exponent: 2
  force_control:
    type: virtual_dynamics
    reference: approach
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: force_error_integral
        gain: [0, 0, 20]
        desired_force: [0, 0, 10]
        enable_above: 1
        disable_below: 0.5
  admittance:
    type: virtual_dynamics
    reference: force_control
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
)";

/// The 3-D graph with full matrices and every option of the two lower forces switched on.
inline const char* const kGraph3dFull = R"(
axes: [x, y, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.5, 0.0, -0.505]
  approach:
    type: virtual_dynamics
    reference: target
    mass: [[1.2, 0.1, 0.0], [0.1, 0.9, 0.05], [0.0, 0.05, 1.1]]
    stiffness: [[500, 20, 0], [20, 450, 10], [0, 10, 520]]
    damping: [[40, 2, 0.5], [2, 35, 1], [0.5, 1, 45]]
    virtual_forces:
      - type: proximity
        channel: 2
        direction: [0.1, 0.2, -1]
        range: 0.05
        damping: 400
        exponent: 1.7
  force_control:
    type: virtual_dynamics
    reference: approach
    mass: [[1.0, 0.2, 0.1], [0.2, 1.3, 0.0], [0.1, 0.0, 0.8]]
    stiffness: [[500, 30, 5], [30, 480, 0], [5, 0, 510]]
    damping: [[130, 3, 1], [3, 125, 2], [1, 2, 140]]
    virtual_forces:
      - type: force_error_integral
        gain: [5, 10, 20]
        desired_force: [-2, 3, 10]
        enable_above: 1
        disable_below: 0.5
        clamp: [3, 4, 30]
  admittance:
    type: virtual_dynamics
    reference: force_control
    mass: [[0.9, 0.05, 0.0], [0.05, 1.1, 0.1], [0.0, 0.1, 1.0]]
    stiffness: [[450, 10, 0], [10, 500, 15], [0, 15, 530]]
    damping: [[120, 4, 0], [4, 135, 3], [0, 3, 128]]
    virtual_forces:
      - type: delayed_external_force
        dead_time: 0.003
        cutoff_frequency: 150
        gain: [0.9, 1.0, 1.1]
  impedance:
    type: impedance
    reference: admittance
    stiffness: [[5000, 100, 0], [100, 4800, 50], [0, 50, 5200]]
    damping: [[140, 5, 1], [5, 135, 2], [1, 2, 150]]
)";

inline std::shared_ptr<const Graph> graph_2d() { return load_graph_file(graph_2d_path(), builtin_registry()); }
inline std::shared_ptr<const Graph> graph_3d() {
  return load_graph_string(kGraph3d, builtin_registry(), "<bench 3-D graph>");
}
inline std::shared_ptr<const Graph> graph_3d_full() {
  return load_graph_string(kGraph3dFull, builtin_registry(), "<bench 3-D full graph>");
}

/// The hand-written twins' parameters: the same numbers as the YAML above.
inline HandParams<2> hand_params_2d() {
  HandParams<2> p;
  p.target << 0.5, -0.505;
  for (LayerParams<2>* l : {&p.force_control, &p.admittance}) {
    l->mass = Mat<2, 2>::Identity();
    l->stiffness = 500.0 * Mat<2, 2>::Identity();
    l->damping = damping_from_ratio(l->mass, l->stiffness, 3.0);
  }
  p.gain << 0.0, 20.0;
  p.desired << 0.0, 10.0;
  p.impedance_stiffness = 5000.0 * Mat<2, 2>::Identity();
  p.impedance_damping = damping_from_ratio(Mat<2, 2>::Identity().eval(), p.impedance_stiffness, 1.0);
  return p;
}

inline HandParams<3> hand_params_3d() {
  HandParams<3> p;
  p.target << 0.5, 0.0, -0.505;
  p.approach.mass = Mat<3, 3>::Identity();
  p.approach.stiffness = 500.0 * Mat<3, 3>::Identity();
  p.approach.damping = damping_from_ratio(p.approach.mass, p.approach.stiffness, 1.5);
  p.channel = 0;
  p.direction << 0.0, 0.0, -1.0;
  p.range = 0.05;
  p.c_max = 400.0;
  p.exponent = 2.0;
  for (LayerParams<3>* l : {&p.force_control, &p.admittance}) {
    l->mass = Mat<3, 3>::Identity();
    l->stiffness = 500.0 * Mat<3, 3>::Identity();
    l->damping = damping_from_ratio(l->mass, l->stiffness, 3.0);
  }
  p.gain << 0.0, 0.0, 20.0;
  p.desired << 0.0, 0.0, 10.0;
  p.impedance_stiffness = 5000.0 * Mat<3, 3>::Identity();
  p.impedance_damping = damping_from_ratio(Mat<3, 3>::Identity().eval(), p.impedance_stiffness, 1.0);
  return p;
}

inline HandParams<3> hand_params_3d_full() {
  HandParams<3> p;
  p.target << 0.5, 0.0, -0.505;
  p.approach.mass << 1.2, 0.1, 0.0, 0.1, 0.9, 0.05, 0.0, 0.05, 1.1;
  p.approach.stiffness << 500, 20, 0, 20, 450, 10, 0, 10, 520;
  p.approach.damping << 40, 2, 0.5, 2, 35, 1, 0.5, 1, 45;
  p.channel = 2;
  const Mat<3> u(0.1, 0.2, -1.0);
  const AxisVector dynamic_u = u;  // normalized like the node factory: run-time sized norm()
  p.direction = dynamic_u / dynamic_u.norm();
  p.range = 0.05;
  p.c_max = 400.0;
  p.exponent = 1.7;
  p.force_control.mass << 1.0, 0.2, 0.1, 0.2, 1.3, 0.0, 0.1, 0.0, 0.8;
  p.force_control.stiffness << 500, 30, 5, 30, 480, 0, 5, 0, 510;
  p.force_control.damping << 130, 3, 1, 3, 125, 2, 1, 2, 140;
  p.gain << 5, 10, 20;
  p.desired << -2, 3, 10;
  p.clamp << 3, 4, 30;
  p.admittance.mass << 0.9, 0.05, 0.0, 0.05, 1.1, 0.1, 0.0, 0.1, 1.0;
  p.admittance.stiffness << 450, 10, 0, 10, 500, 15, 0, 15, 530;
  p.admittance.damping << 120, 4, 0, 4, 135, 3, 0, 3, 128;
  volatile double cutoff = 150.0,
                  period = 0.001;  // run time, like the factory: exp() folded by the compiler may round differently
  p.alpha = 1.0 - std::exp(-2.0 * M_PI * cutoff * period);
  p.input_gain << 0.9, 1.0, 1.1;
  p.impedance_stiffness << 5000, 100, 0, 100, 4800, 50, 0, 50, 5200;
  p.impedance_damping << 140, 5, 1, 5, 135, 2, 1, 2, 150;
  return p;
}

using Hand2d = HandMvdfc<2, 2, false>;
using Hand3d = HandMvdfc<3, 7, true>;
using Hand3dFull = HandMvdfc<3, 7, true, 3, true>;

/// One control instant, in both shapes.
template <int N, int J>
struct Sample {
  RobotState robot;
  SensorSignals sensors;
  HandInput<N, J> hand;
};

/// A deterministic sequence that exercises every branch: the tool oscillates through the surface
/// at z = -0.5 (the integral switches on and resets), the proximity distance enters and leaves the
/// range, every value is "irrational" (no exact zeros but the gains'). `faults`: every 97th sample
/// carries a non-finite force or robot state (the check only).
template <int N, int J>
std::vector<Sample<N, J>> make_samples(int count, bool faults = false) {
  std::vector<Sample<N, J>> out(static_cast<std::size_t>(count));
  for (int k = 0; k < count; ++k) {
    Sample<N, J>& s = out[static_cast<std::size_t>(k)];
    const double t = 1e-3 * k;
    HandInput<N, J>& h = s.hand;
    for (int j = 0; j < J; ++j) {
      h.q[j] = 0.4 * std::sin(0.9 * t + 0.7 * j) - 0.2 * j;
      h.dq[j] = 0.3 * std::cos(1.7 * t + 0.3 * j);
      for (int a = 0; a < N; ++a) h.jacobian(a, j) = 0.5 * std::cos(0.37 * (a + 1) * (j + 2) + 0.2 * t);
    }
    const double z = -0.5 + 0.012 * std::sin(2.0 * M_PI * 1.3 * t) + 0.003 * std::sin(2.0 * M_PI * 7.1 * t);
    for (int a = 0; a < N - 1; ++a) h.x[a] = (a == 0 ? 0.5 : 0.0) + 0.01 * std::sin(2.3 * t + a);
    h.x[N - 1] = z;
    h.dx = mul(h.jacobian, h.dq);
    const double pressed = std::max(0.0, 5e4 * (-0.5 - z));
    for (int a = 0; a < N - 1; ++a) h.force[a] = 0.3 * std::sin(3.1 * t + 2.0 * a);
    h.force[N - 1] = pressed + 0.2 * std::sin(11.0 * t);
    h.proximity.fill(std::numeric_limits<double>::infinity());
    h.proximity[0] = std::max(0.0, z + 0.5) * 4.0 + 0.001;    // 1 mm .. ~6 cm: in and out of range
    h.proximity[2] = 0.06 * (0.5 + 0.5 * std::sin(5.0 * t));  // 0 .. 6 cm
    if (faults && k % 97 == 96) {
      if ((k / 97) % 2 == 0) h.force[0] = std::numeric_limits<double>::quiet_NaN();
      else h.dq[0] = std::numeric_limits<double>::infinity();
    }
    s.robot.resize(N, J);
    s.robot.q = h.q;
    s.robot.dq = h.dq;
    s.robot.x = h.x;
    s.robot.dx = h.dx;
    s.robot.J = h.jacobian;
    s.sensors = SensorSignals(N);
    s.sensors.force = h.force;
    s.sensors.proximity = h.proximity;
  }
  return out;
}

/// Bitwise equality of doubles (+0 and -0 differ, NaN equals the same NaN).
inline bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

template <typename A, typename B>
bool same_bits(const Eigen::MatrixBase<A>& a, const Eigen::MatrixBase<B>& b) {
  if (a.size() != b.size()) return false;
  for (Eigen::Index i = 0; i < a.size(); ++i) {
    if (!same_bits(a.derived().coeff(i), b.derived().coeff(i))) return false;
  }
  return true;
}

}  // namespace mvdc::bench
