// Free modes: roots of the loop at rest (s = 0, z = 1) stay there for every dead time; the
// stability checks leave them out (analysis/delay_margin.h, docs/analysis.md "Free modes").
// Closed forms with a free integrator beside a first-order loop, then the Panda without posture
// or orientation terms against its simulation.
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include "analysis/analyze.h"
#include "analysis/stability_map.h"
#include "scenario/scenario.h"

namespace mvdc::analysis {
namespace {

// x1' = -a x1 + u, u(t) = -k x1(t - T): margin acos(-a / k) / sqrt(k^2 - a^2). `free` more states
// integrate x1 in a chain (x2' = x1, x3' = x2, ...): the motion nothing pulls back, a root at 0
// each (a Jordan chain for two), unseen by the output.
struct Loop {
  Eigen::MatrixXd A, B, C;
};

Loop first_order_with_free_states(double a, double k, int free) {
  const int n = 1 + free;
  Loop l{Eigen::MatrixXd::Zero(n, n), Eigen::MatrixXd::Zero(n, 1), Eigen::MatrixXd::Zero(1, n)};
  l.A(0, 0) = -a;
  for (int i = 1; i < n; ++i) l.A(i, i - 1) = 1.0;
  l.B(0, 0) = 1.0;
  l.C(0, 0) = -k;
  return l;
}

// exact ZOH discretization over dt
Loop sampled(const Loop& c, double dt) {
  const Eigen::Index n = c.A.rows();
  Eigen::MatrixXd M = Eigen::MatrixXd::Zero(n + 1, n + 1);
  M.topLeftCorner(n, n) = c.A * dt;
  M.topRightCorner(n, 1) = c.B * dt;
  const Eigen::MatrixXd E = M.exp();
  return {E.topLeftCorner(n, n), E.topRightCorner(n, 1), c.C};
}

TEST(FreeModes, AFreeIntegratorLeavesTheContinuousMarginAsTheClosedForm) {
  const double a = 2.0, k = 10.0;
  const double expected = std::acos(-a / k) / std::sqrt(k * k - a * a);
  for (int free : {0, 1, 2}) {
    const Loop l = first_order_with_free_states(a, k, free);
    const DelayMargin m = continuous_delay_margin(l.A, l.B, l.C);
    ASSERT_EQ(m.kind, DelayMargin::Kind::kFinite) << free;
    EXPECT_NEAR(m.margin, expected, 1e-9 * expected) << free;
    EXPECT_EQ(m.roots_at_rest, free);
  }
}

// The sampled loop's verdict at the configured dead time: the free integrator's z = 1 made the
// spectral radius 1 (and the verdict "unstable"); without it, it is the first-order loop's.
TEST(FreeModes, TheSpectralRadiusAtTheDeadTimeIsTheLoopsWithoutTheFreeRoots) {
  const double a = 2.0, k = 10.0, dt = 1e-3;
  const Loop bare = sampled(first_order_with_free_states(a, k, 0), dt);
  const DelayMargin bare_margin = discrete_delay_margin(bare.A, bare.B, bare.C, dt);
  for (int free : {1, 2}) {
    const Loop l = sampled(first_order_with_free_states(a, k, free), dt);
    const DelayMargin m = discrete_delay_margin(l.A, l.B, l.C, dt);
    ASSERT_EQ(m.kind, DelayMargin::Kind::kFinite) << free;
    EXPECT_EQ(m.roots_at_rest, free);
    EXPECT_NEAR(m.margin, bare_margin.margin, 1e-9 * bare_margin.margin) << free;
    for (int n : {10, 100}) {
      const double radius = discrete_spectral_radius(bare.A, bare.B, bare.C, n);
      EXPECT_NEAR(discrete_spectral_radius(l.A, l.B, l.C, n, m.roots_at_rest), radius, 1e-9) << free << " " << n;
      EXPECT_GE(discrete_spectral_radius(l.A, l.B, l.C, n), 1.0 - 1e-9) << "the free root itself";
    }
    // beyond the margin the loop's own root is the dominant one, above 1
    const int beyond = static_cast<int>(std::ceil(bare_margin.margin / dt)) + 5;
    EXPECT_GT(discrete_spectral_radius(l.A, l.B, l.C, beyond, m.roots_at_rest), 1.0) << free;
  }
}

// A root at rest of the loop itself (not a separate integrator): still left out, and an unstable
// root beside it is still reported.
TEST(FreeModes, AnUnstableRootBesideAFreeOneIsStillUnstable) {
  Loop l = first_order_with_free_states(-1.0, 0.5, 1);  // x1' = x1 - 0.5 x1: unstable at T = 0
  const DelayMargin m = continuous_delay_margin(l.A, l.B, l.C);
  EXPECT_EQ(m.kind, DelayMargin::Kind::kUnstableWithoutDelay);
  const Loop s = sampled(l, 1e-3);
  EXPECT_EQ(discrete_delay_margin(s.A, s.B, s.C, 1e-3).kind, DelayMargin::Kind::kUnstableWithoutDelay);
}

// graphs/paper/panda_damping.yaml's zeta_3 with an impedance that holds neither the elbow nor the
// tool's orientation: 4 free directions of the 7 joints around the 3 task axes.
sim::ScenarioCase panda_without_posture(double dead_time, double duration) {
  sim::ScenarioOptions o;
  o.cases = {"zeta_3"};
  o.sets = parse_set_arguments(
      {fmt::format("sensors.force.dead_time={:.9g}", dead_time), "sensors.force.noise_std=0",
       fmt::format("duration={:g}", duration), "controller.nodes.impedance.posture_stiffness=0",
       "controller.nodes.impedance.posture_damping=0", "controller.nodes.impedance.orientation_stiffness=0",
       "controller.nodes.impedance.orientation_damping=0"});
  return sim::load_scenario(std::string(MVDC_SOURCE_DIR) + "/graphs/paper/panda_damping.yaml", o).front();
}

TEST(FreeModes, APandaWithoutPostureIsJudgedOnItsForceLoopAsSimulated) {
  const AnalysisReport r = analyze_case(panda_without_posture(0.005, 3.0));
  EXPECT_EQ(r.sampled.roots_at_rest, 4);
  EXPECT_EQ(r.continuous.roots_at_rest, 4);
  for (const AxisReport& ax : r.axes)
    for (const std::complex<double>& p : ax.poles) EXPECT_GT(std::abs(p), 1.0) << ax.axis << ": a free root listed";
  ASSERT_EQ(r.sampled.kind, DelayMargin::Kind::kFinite);
  EXPECT_TRUE(r.configured_stable);
  // the dominant root at 5 ms is a layer's slow root (M = 1 kg, K = 500 N/m, zeta = 3, -3.836 1/s
  // continuous), in the layers' semi-implicit Euler: z^2 - (2 - dt (D + dt K) / M) z + 1 - dt D / M = 0
  const double dt = 1e-3, K = 500.0, D = 6.0 * std::sqrt(K), trace = 2.0 - dt * (D + dt * K), det = 1.0 - dt * D;
  EXPECT_NEAR(r.configured_spectral_radius, 0.5 * (trace + std::sqrt(trace * trace - 4.0 * det)), 1e-12);
  std::printf("[ free ] predicted margin %.2f ms (continuous %.2f ms)\n", r.sampled.margin * 1e3,
              r.continuous.margin * 1e3);
  bool has_note = false;
  for (const std::string& note : r.lin.notes) has_note = has_note || note.rfind("4 free modes (roots at s = 0", 0) == 0;
  EXPECT_TRUE(has_note);
  // the simulation (12 s runs, the envelope-growth criterion): it settles at the configured 5 ms, and
  // its boundary on a 1 ms grid is 67..68 ms, 3.8 % below the predicted 70.05 ms (with the posture
  // and orientation terms: 68..69 ms). The free directions drift over the run, and the pose with them.
  EXPECT_FALSE(simulate_and_judge(panda_without_posture(0.005, 12.0)).unstable());
  EXPECT_FALSE(simulate_and_judge(panda_without_posture(0.067, 12.0)).unstable());
  EXPECT_TRUE(simulate_and_judge(panda_without_posture(0.068, 12.0)).unstable());
  EXPECT_GT(r.sampled.margin, 0.067);
  EXPECT_LT(std::abs(r.sampled.margin - 0.0675) / 0.0675, 0.05);
}

}  // namespace
}  // namespace mvdc::analysis
