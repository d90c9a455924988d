// Free motion of the simulated arm against an independent RK4 integration of the closed-form
// 2-link dynamics M(q) qdd + C(q, qd) qd + G(q) = tau (gravity on, compensation off).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/simulation.h"

namespace mvdc::sim {
namespace {

using Vec2 = Eigen::Vector2d;
using Torque = std::function<Vec2(double)>;

// Textbook planar 2-link arm in the plane coordinates (u, w) = (x, -z): angles measured from +u
// toward +w, gravity g = 9.81 along +w (world -z). Links: l = 0.5, m = 1, COM at l/2, I = m l^2/12.
struct ClosedForm {
  double l1 = 0.5, l2 = 0.5, m1 = 1.0, m2 = 1.0, g = 9.81;

  Vec2 qdd(const Vec2& q, const Vec2& qd, const Vec2& tau) const {
    const double a1 = l1 / 2, a2 = l2 / 2, I1 = m1 * l1 * l1 / 12, I2 = m2 * l2 * l2 / 12;
    const double c1 = std::cos(q[0]), c2 = std::cos(q[1]), s2 = std::sin(q[1]), c12 = std::cos(q[0] + q[1]);
    Eigen::Matrix2d M;
    M(0, 0) = m1 * a1 * a1 + I1 + m2 * (l1 * l1 + a2 * a2 + 2 * l1 * a2 * c2) + I2;
    M(0, 1) = M(1, 0) = m2 * (a2 * a2 + l1 * a2 * c2) + I2;
    M(1, 1) = m2 * a2 * a2 + I2;
    const double h = m2 * l1 * a2 * s2;
    const Vec2 Cqd(-h * (2 * qd[0] * qd[1] + qd[1] * qd[1]), h * qd[0] * qd[0]);
    // V = -g (m1 a1 s1 + m2 (l1 s1 + a2 s12))
    const Vec2 G(-g * (m1 * a1 * c1 + m2 * (l1 * c1 + a2 * c12)), -g * m2 * a2 * c12);
    return M.ldlt().solve(tau - Cqd - G);
  }

  // RK4 over one hold interval of length dt with constant tau, n substeps.
  void step(Vec2& q, Vec2& qd, const Vec2& tau, double dt, int n) const {
    const double h = dt / n;
    for (int i = 0; i < n; ++i) {
      const Vec2 k1q = qd, k1v = qdd(q, qd, tau);
      const Vec2 k2q = qd + h / 2 * k1v, k2v = qdd(q + h / 2 * k1q, qd + h / 2 * k1v, tau);
      const Vec2 k3q = qd + h / 2 * k2v, k3v = qdd(q + h / 2 * k2q, qd + h / 2 * k2v, tau);
      const Vec2 k4q = qd + h * k3v, k4v = qdd(q + h * k3q, qd + h * k3v, tau);
      q += h / 6 * (k1q + 2 * k2q + 2 * k3q + k4q);
      qd += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
  }
};

JointVector jv(const Vec2& v) {
  JointVector out(2);
  out << v[0], v[1];
  return out;
}

struct RunResult {
  double max_err = 0.0;  // max |q_bullet - q_ref| over the run, rad
  double us_per_ms = 0.0;
};

// control_dt: torque hold interval; substeps: physics steps per control period.
RunResult compare(const Torque& tau_of_t, const Vec2& q0, double control_dt, int substeps, double duration) {
  SimulationConfig cfg;
  cfg.control_dt = control_dt;
  cfg.substeps = substeps;
  PlanarArmParams p;
  p.gravity_compensation = false;
  Simulation sim(cfg, p);
  sim.set_joint_state(jv(q0), jv(Vec2::Zero()));
  ClosedForm ref;
  Vec2 q = q0, qd = Vec2::Zero();
  RunResult run;
  const long n = std::lround(duration / control_dt);
  double sim_seconds = 0.0;
  for (long k = 0; k < n; ++k) {
    const Vec2 tau = tau_of_t(static_cast<double>(k) * control_dt);
    const auto t0 = std::chrono::steady_clock::now();
    sim.advance(jv(tau));
    sim_seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ref.step(q, qd, tau, control_dt, 20 * substeps);
    const JointVector qs = sim.robot().joint_positions();
    run.max_err = std::max(run.max_err, std::max(std::abs(qs[0] - q[0]), std::abs(qs[1] - q[1])));
  }
  run.us_per_ms = sim_seconds * 1e6 / (duration * 1e3);
  return run;
}

const Torque kAggressive = [](double t) {
  return Vec2(2.0 + 1.5 * std::sin(2 * std::numbers::pi * t), 0.5 * std::cos(3 * std::numbers::pi * t));
};
const Torque kGentle = [](double) { return Vec2(0.5, 0.2); };

TEST(FreeMotion, AggressiveSwingMatchesClosedFormModel) {
  const RunResult r1 = compare(kAggressive, Vec2::Zero(), 1e-3, 1, 1.0);
  const RunResult r01 = compare(kAggressive, Vec2::Zero(), 1e-4, 1, 1.0);
  std::printf(
      "[ measured ] aggressive swing, max |dq| over 1 s: %.4g rad at 1 ms, %.4g rad at 0.1 ms (ratio %.2f); "
      "%.2f / %.2f us per ms of sim\n",
      r1.max_err, r01.max_err, r1.max_err / r01.max_err, r1.us_per_ms, r01.us_per_ms);
  EXPECT_LT(r1.max_err, 2.6e-2);             // docs/simulator.md §2: 2.28e-2
  EXPECT_GT(r1.max_err, 1.5e-2);             // it is semi-implicit Euler, not something else
  EXPECT_LT(r01.max_err, 2.6e-3);            // docs/simulator.md §2: 2.29e-3
  EXPECT_GT(r1.max_err / r01.max_err, 8.0);  // first order in dt
  EXPECT_LT(r1.max_err / r01.max_err, 12.0);
}

TEST(FreeMotion, SubstepsHoldTheTorqueOverTheControlPeriod) {
  // 1 ms control period, 10 physics steps of 0.1 ms with the torque held: like 0.1 ms stepping.
  const RunResult r = compare(kAggressive, Vec2::Zero(), 1e-3, 10, 1.0);
  std::printf("[ measured ] aggressive swing, 1 ms ZOH x 10 substeps: max |dq| %.4g rad, %.2f us per ms\n", r.max_err,
              r.us_per_ms);
  EXPECT_LT(r.max_err, 2.6e-3);
}

TEST(FreeMotion, GentleCaseFromHanging) {
  const Vec2 hanging(std::numbers::pi / 2, 0.0);
  const RunResult r1 = compare(kGentle, hanging, 1e-3, 1, 1.0);
  const RunResult r01 = compare(kGentle, hanging, 1e-4, 1, 1.0);
  std::printf("[ measured ] gentle case, max |dq| over 1 s: %.4g rad at 1 ms, %.4g rad at 0.1 ms (ratio %.2f)\n",
              r1.max_err, r01.max_err, r1.max_err / r01.max_err);
  EXPECT_LT(r1.max_err, 1.6e-4);   // measured 1.26e-4
  EXPECT_LT(r01.max_err, 1.6e-5);  // measured 1.26e-5
  EXPECT_GT(r1.max_err / r01.max_err, 8.0);
  EXPECT_LT(r1.max_err / r01.max_err, 12.0);
}

}  // namespace
}  // namespace mvdc::sim
