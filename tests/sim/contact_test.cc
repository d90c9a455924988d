// Penalty contact: static pressing on the paper's workpiece, removal / re-contact, damping, plane.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sim/simulation.h"

namespace mvdc::sim {
namespace {

constexpr double kK = 5.0e4;       // N/m
constexpr double kSurface = -0.5;  // m, top face of the workpiece

JointVector jv(double a, double b) {
  JointVector v(2);
  v << a, b;
  return v;
}

// The paper's workpiece: top face z = -0.5, x in [0.3, 0.7].
Environment::ObjectId add_workpiece(Environment& env, double damping = 0.0) {
  return env.add_box(Eigen::Vector3d(0.5, 0.0, kSurface - 0.05), Eigen::Vector3d(0.2, 0.1, 0.05),
                     ContactParams{kK, damping});
}

void start_at(Simulation& sim, double x, double z) {
  AxisVector x0(2);
  x0 << x, z;
  sim.set_joint_state(sim.robot().inverse_kinematics(x0), jv(0, 0));
}

// Presses down with F (N) through J^T (0, -F) with joint damping kd (N*m*s/rad); the robot
// compensates its own gravity.
JointVector press(const Simulation& sim, double F, double kd) {
  const RobotState s = sim.state();
  Eigen::Vector2d f(0.0, -F);
  const Eigen::Vector2d tau = s.J.transpose() * f - kd * Eigen::Vector2d(s.dq[0], s.dq[1]);
  return jv(tau[0], tau[1]);
}

class StaticPressing : public ::testing::TestWithParam<int> {};

TEST_P(StaticPressing, ForceIsKTimesPenetrationAndEqualsTheCommand) {
  const double F = 10.0;
  SimulationConfig cfg;
  cfg.substeps = GetParam();
  cfg.force_sensor.dead_time = 0.01;
  Simulation sim(cfg, PlanarArmParams{});
  const auto box = add_workpiece(sim.environment());
  start_at(sim, 0.5, kSurface + 0.001);

  // No contact before touching.
  sim.advance(press(sim, F, 5.0));
  EXPECT_EQ(sim.true_force_world().norm(), 0.0);

  double us = 0.0;
  for (int k = 0; k < 1500; ++k) {
    const auto t0 = std::chrono::steady_clock::now();
    sim.advance(press(sim, F, 5.0));
    us += std::chrono::duration<double, std::micro>(std::chrono::steady_clock::now() - t0).count();
    if (sim.environment().in_contact()) {
      const double fz = sim.true_force_world().z();
      ASSERT_NEAR(fz / (kK * sim.environment().penetration()), 1.0, 1e-12) << "k=" << k;
    }
  }
  const Environment& env = sim.environment();
  const double fz = sim.true_force_world().z();
  const double pen = env.penetration();
  const double pen_geometric = kSurface - sim.robot().tool_point_world().z();
  std::printf(
      "[ measured ] substeps %d: F_z %.9f N, pen %.9f mm, F/(K pen) %.12f, F/(K pen_geometric) %.9f, "
      "%.2f us per control period\n",
      GetParam(), fz, pen * 1e3, fz / (kK * pen), fz / (kK * pen_geometric), us / 1500);
  EXPECT_NEAR(fz / (kK * pen), 1.0, 1e-6);
  EXPECT_NEAR(fz / (kK * pen_geometric), 1.0, 1e-6);  // the tool point's own depth below the face
  EXPECT_NEAR(fz, F, 1e-6 * F);
  EXPECT_NEAR(sim.true_force_world().x(), 0.0, 1e-12);  // frictionless, flat face
  EXPECT_NEAR(sim.true_force()[1], fz, 0.0);            // task axes (x, z)
  EXPECT_NEAR(sim.sensed().force[1], F, 1e-6 * F);      // delayed by 10 ms, long settled
  EXPECT_NEAR(env.contact_force(box).z(), fz, 0.0);

  // Contact loss: from the next step on the force is exactly zero and the tool falls.
  sim.environment().remove(box);
  EXPECT_FALSE(sim.environment().inserted(box));
  const double z0 = sim.robot().tool_point_world().z();
  double vz_prev = sim.state().dx[1];
  for (int k = 0; k < 50; ++k) {
    sim.advance(press(sim, F, 5.0));
    ASSERT_EQ(sim.true_force_world().x(), 0.0);
    ASSERT_EQ(sim.true_force_world().z(), 0.0) << "k=" << k;
    ASSERT_FALSE(sim.environment().in_contact());
    const double vz = sim.state().dx[1];
    if (k < 20) {
      EXPECT_LT(vz, vz_prev) << "the tool must accelerate downward, k=" << k;
    }
    vz_prev = vz;
  }
  const double drop = z0 - sim.robot().tool_point_world().z();
  std::printf("[ measured ] drop in 50 ms after removal at %.0f N: %.2f mm\n", F, drop * 1e3);
  EXPECT_GT(drop, 0.01);
  // The sensor still shows the pre-removal force for the dead time, then zero.
  EXPECT_EQ(sim.sensed().force[1], 0.0);

  // Re-contact: put the box back, its face just below the tool, and press again.
  const double z_tool = sim.robot().tool_point_world().z();
  sim.environment().set_pose(box, Eigen::Vector3d(0.5, 0.0, z_tool - 0.0005 - 0.05));
  sim.environment().insert(box);
  sim.advance(press(sim, F, 50.0));
  for (int k = 0; k < 3000; ++k) sim.advance(press(sim, F, 5.0));
  EXPECT_NEAR(sim.true_force_world().z(), F, 1e-5 * F);
  EXPECT_NEAR(sim.true_force_world().z() / (kK * sim.environment().penetration()), 1.0, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Substeps, StaticPressing, ::testing::Values(1, 10));

TEST(Contact, NoForceWhileTheToolPointIsAboveTheFace) {
  // The tip sphere (r = 5 mm) already overlaps the box when the tool point is 2 mm above it: the
  // radius is accounted for, so there is no force until the tool point itself crosses the face.
  SimulationConfig cfg;
  PlanarArmParams p;
  Simulation sim(cfg, p);
  add_workpiece(sim.environment());
  start_at(sim, 0.5, kSurface + 0.002);
  sim.advance(jv(0, 0));
  EXPECT_EQ(sim.true_force_world().norm(), 0.0);
  EXPECT_FALSE(sim.environment().in_contact());
  start_at(sim, 0.5, kSurface - 0.0002);
  sim.advance(jv(0, 0));
  EXPECT_NEAR(sim.environment().penetration(), 0.0002, 1e-12);
  EXPECT_NEAR(sim.true_force_world().z(), kK * 0.0002, 1e-8);
}

TEST(Contact, DampingAddsToTheSpringWhileApproaching) {
  const double D = 50.0;
  SimulationConfig cfg;
  Simulation sim(cfg, PlanarArmParams{});
  add_workpiece(sim.environment(), D);
  start_at(sim, 0.5, kSurface + 0.0005);
  // Drop onto the face with the press command; check f = K pen - D v_n on the first contact steps.
  bool checked = false;
  for (int k = 0; k < 200 && !checked; ++k) {
    const double vz_before = sim.state().dx[1];  // velocity the hook sees (start of the step)
    sim.advance(press(sim, 20.0, 0.0));
    if (sim.environment().in_contact()) {
      const double expected = kK * sim.environment().penetration() - D * vz_before;
      EXPECT_LT(vz_before, 0.0);
      EXPECT_NEAR(sim.true_force_world().z(), expected, 1e-9 * std::abs(expected));
      EXPECT_GT(sim.true_force_world().z(), kK * sim.environment().penetration());
      checked = true;
    }
  }
  EXPECT_TRUE(checked);
}

TEST(Contact, InfinitePlane) {
  const double F = 20.0;
  SimulationConfig cfg;
  Simulation sim(cfg, PlanarArmParams{});
  sim.environment().add_plane(Eigen::Vector3d(0, 0, 1), kSurface, ContactParams{kK, 0.0});
  start_at(sim, 0.5, kSurface + 0.001);
  for (int k = 0; k < 1500; ++k) sim.advance(press(sim, F, 5.0));
  EXPECT_NEAR(sim.true_force_world().z(), F, 1e-6 * F);
  EXPECT_NEAR(sim.environment().penetration(), F / kK, 1e-6 * F / kK);
  EXPECT_NEAR(kSurface - sim.robot().tool_point_world().z(), F / kK, 1e-6 * F / kK);
}

TEST(Contact, RejectsBadParameters) {
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  EXPECT_THROW(sim.environment().add_box(Eigen::Vector3d::Zero(), Eigen::Vector3d(0.1, 0.0, 0.1)),
               std::invalid_argument);
  EXPECT_THROW(
      sim.environment().add_box(Eigen::Vector3d::Zero(), Eigen::Vector3d::Constant(0.1), ContactParams{-1.0, 0}),
      std::invalid_argument);
  EXPECT_THROW(sim.environment().remove(7), std::out_of_range);
  EXPECT_THROW(sim.advance(JointVector::Zero(3)), std::invalid_argument);
}

}  // namespace
}  // namespace mvdc::sim

namespace mvdc::sim {
namespace {

// Joint-space inertia of the paper arm (l = 0.5 m, m = 1 kg, COM mid-link, I = m l^2/12).
Eigen::Matrix2d mass_matrix(double q2) {
  const double l1 = 0.5, a2 = 0.25, m2 = 1.0, I = 1.0 * 0.25 / 12.0, a1 = 0.25, m1 = 1.0;
  Eigen::Matrix2d M;
  M(0, 0) = m1 * a1 * a1 + I + m2 * (l1 * l1 + a2 * a2 + 2 * l1 * a2 * std::cos(q2)) + I;
  M(0, 1) = M(1, 0) = m2 * (a2 * a2 + l1 * a2 * std::cos(q2)) + I;
  M(1, 1) = m2 * a2 * a2 + I;
  return M;
}

struct StepResponse {
  double first_peak = 0.0;  // N
  double period = 0.0;      // s, mean over the first 5 periods
  double decay = 0.0;       // (peak 6 - F1) / (peak 1 - F1)
  double m_eff = 0.0;       // kg, 1 / (J M^-1 J^T)_zz
};

// Settles at 10 N, then steps the command to 20 N without joint damping; samples f_z every 0.1 ms.
StepResponse force_step(double D) {
  SimulationConfig cfg;
  cfg.control_dt = 1e-4;
  Simulation sim(cfg, PlanarArmParams{});
  add_workpiece(sim.environment(), D);
  start_at(sim, 0.5, kSurface + 0.0001);
  for (int k = 0; k < 10000; ++k) sim.advance(press(sim, 10.0, 5.0));
  StepResponse r;
  const RobotState s = sim.state();
  r.m_eff = 1.0 / (s.J * mass_matrix(s.q[1]).inverse() * s.J.transpose())(1, 1);
  std::vector<double> f;
  for (int k = 0; k < 1200; ++k) {
    sim.advance(press(sim, 20.0, 0.0));
    f.push_back(sim.true_force_world().z());
  }
  std::vector<double> peaks, up_crossings;
  for (std::size_t k = 1; k + 1 < f.size(); ++k) {
    if (f[k] > 20.0 && f[k] >= f[k - 1] && f[k] > f[k + 1]) peaks.push_back(f[k]);
    if (f[k - 1] < 20.0 && f[k] >= 20.0) {  // interpolated upward crossing of the new mean
      up_crossings.push_back((static_cast<double>(k) - (f[k] - 20.0) / (f[k] - f[k - 1])) * cfg.control_dt);
    }
  }
  r.first_peak = peaks.at(0);
  r.decay = (peaks.at(5) - 20.0) / (peaks.at(0) - 20.0);
  r.period = (up_crossings.at(6) - up_crossings.at(1)) / 5.0;
  return r;
}

TEST(ContactDynamics, ForceStepIsTheIdealSpringMassSystem) {
  const StepResponse r = force_step(0.0);
  const double T_ideal = 2 * std::numbers::pi * std::sqrt(r.m_eff / kK);
  std::printf(
      "[ measured ] force step 10->20 N, D = 0: m_eff %.4f kg, period %.3f ms (ideal %.3f), first peak %.3f N, "
      "decay over 5 periods %.4f\n",
      r.m_eff, r.period * 1e3, T_ideal * 1e3, r.first_peak, r.decay);
  EXPECT_NEAR(r.period, T_ideal, 0.005 * T_ideal);
  EXPECT_NEAR(r.first_peak, 30.0, 0.3);
  EXPECT_NEAR(r.decay, 1.0, 0.03);  // no artificial damping
}

TEST(ContactDynamics, DampingGivesTheAnalyticDecay) {
  const double D = 20.0;
  const StepResponse r = force_step(D);
  const double zeta = D / (2 * std::sqrt(kK * r.m_eff));
  const double expected = std::exp(-2 * std::numbers::pi * zeta * 5 / std::sqrt(1 - zeta * zeta));
  std::printf("[ measured ] force step 10->20 N, D = %.0f: zeta %.4f, decay over 5 periods %.4f (analytic %.4f)\n", D,
              zeta, r.decay, expected);
  EXPECT_NEAR(r.decay, expected, 0.05 * expected);
}

}  // namespace
}  // namespace mvdc::sim

namespace mvdc::sim {
namespace {

TEST(Contact, SlidingToolSeesTheCurrentDepthAndLosesContactPastTheEdge) {
  // Press with 10 N while a lateral force drags the tool along +x over the edge at x = 0.7. The
  // penetration the hook uses must be the tool point's current depth below the face it entered
  // through, the top, at the start of each step (no stale manifold points), also in the last
  // steps where the side face is nearer (the side never pushes the tool on along +x), and contact
  // must end once the tool point leaves the box.
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  add_workpiece(sim.environment());
  start_at(sim, 0.65, kSurface + 0.0001);
  double max_err = 0.0;
  bool left = false;
  int steps_top = 0, steps_side = 0;  // steps inside with the top / the side face the nearer
  for (int k = 0; k < 3000 && !left; ++k) {
    const Eigen::Vector3d p = sim.robot().tool_point_world();
    const RobotState s = sim.state();
    const Eigen::Vector2d tau = s.J.transpose() * Eigen::Vector2d(5.0, -10.0) - 5.0 * Eigen::Vector2d(s.dq[0], s.dq[1]);
    sim.advance(jv(tau[0], tau[1]));
    const double below_top = kSurface - p.z(), inside_side = 0.7 - p.x();
    const Eigen::Vector3d f = sim.true_force_world();
    if (below_top > 0.0 && inside_side > 0.0) {
      ASSERT_TRUE(sim.environment().in_contact()) << "k=" << k;
      max_err = std::max(max_err, std::abs(sim.environment().penetration() - below_top));
      ++(below_top < inside_side ? steps_top : steps_side);
      EXPECT_NEAR(f.x(), 0.0, 1e-9);
      EXPECT_NEAR(f.z(), kK * below_top, 1e-6);
    }
    if (inside_side < 0.0) {
      EXPECT_FALSE(sim.environment().in_contact()) << "x = " << p.x();
      EXPECT_EQ(f.norm(), 0.0);
      left = true;
    }
  }
  std::printf(
      "[ measured ] sliding over the edge: %d steps with the top face the nearer, %d with the side face, "
      "max |pen - depth below the top| %.3g m\n",
      steps_top, steps_side, max_err);
  EXPECT_TRUE(left);
  EXPECT_GT(steps_top, 50);
  EXPECT_GE(steps_side, 1);
  EXPECT_LT(max_err, 1e-12);
}

}  // namespace
}  // namespace mvdc::sim
