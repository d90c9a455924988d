// Coulomb friction of the penalty contact (sim/contact_law.h, docs/simulator.md §3): the law in
// closed form, then the 2-link arm on a frictional plane: sliding at constant speed, sticking
// below the static limit, the break-away peak, energy of a free slide, frictionless = unchanged.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sim/contact_law.h"
#include "sim/simulation.h"

namespace mvdc::sim {
namespace {

constexpr double kK = 5.0e4;       // N/m, normal stiffness (and k_t)
constexpr double kSurface = -0.5;  // m, the plane z = -0.5
constexpr double kPress = 10.0;    // N, pressed down on the tool

JointVector jv(double a, double b) {
  JointVector v(2);
  v << a, b;
  return v;
}

ContactParams params(double mu_k, double mu_s = -1.0, double damping = 0.0) {
  ContactParams c;
  c.stiffness = kK;
  c.damping = damping;
  c.friction = mu_k;
  c.static_friction = mu_s;
  return c;
}

// --- the law alone -------------------------------------------------------------------------

const PointInside kTop{2e-4, Eigen::Vector3d::UnitZ()};  // 0.2 mm under a face with normal +z: F_n = 10 N

TEST(ContactLaw, FirstContactAnchorsAtTheToolPointAndSticks) {
  const Eigen::Vector3d p(0.4, 0.0, -0.5002), v(0.0, 0.0, 0.0);
  FrictionAnchor next;
  const ContactForce f = contact_law(params(0.3), kTop, p, v, FrictionAnchor{}, next);
  EXPECT_EQ(f.normal, Eigen::Vector3d(0, 0, 10.0));
  EXPECT_EQ(f.friction, Eigen::Vector3d::Zero());
  EXPECT_TRUE(next.active);
  EXPECT_FALSE(next.sliding);
  EXPECT_EQ(next.point, p);
}

TEST(ContactLaw, StickingIsTheTangentialSpringDamper) {
  const double D = 20.0;
  const FrictionAnchor anchor{true, false, Eigen::Vector3d(0.4, 0.0, -0.5)};
  const Eigen::Vector3d p(0.4 + 1e-5, 0.0, -0.5002), v(0.01, 0.0, 0.0);  // 10 um off, 1 cm/s
  FrictionAnchor next;
  const ContactForce f = contact_law(params(0.3, -1.0, D), kTop, p, v, anchor, next);
  // F_n = K 2e-4 - D * 0 = 10 N; trial = -K 1e-5 - D 0.01 = -0.7 N, below 3 N: sticks
  EXPECT_NEAR(f.normal.z(), 10.0, 1e-12);
  EXPECT_NEAR(f.friction.x(), -0.5 - 0.2, 1e-12);
  EXPECT_EQ(f.friction.y(), 0.0);
  EXPECT_EQ(f.friction.z(), 0.0);  // the normal part of p - anchor is projected out
  EXPECT_FALSE(next.sliding);
  EXPECT_EQ(next.point, anchor.point);
}

TEST(ContactLaw, SlidingIsMuKTimesTheNormalForceAndDragsTheAnchor) {
  const FrictionAnchor anchor{true, false, Eigen::Vector3d(0.4, 0.0, -0.5)};
  const Eigen::Vector3d p(0.4 + 3e-4, 4e-4, -0.5002), v(0.0, 0.0, 0.0);  // trial 25 N along (-3, -4)/5
  FrictionAnchor next;
  const ContactForce f = contact_law(params(0.3), kTop, p, v, anchor, next);
  EXPECT_NEAR(f.friction.norm(), 3.0, 1e-12);
  EXPECT_NEAR(f.friction.x(), -3.0 * 0.6, 1e-12);
  EXPECT_NEAR(f.friction.y(), -3.0 * 0.8, 1e-12);
  EXPECT_TRUE(next.sliding);
  // the spring alone holds the sliding force: -K (p - anchor) = f_t
  EXPECT_NEAR((-kK * (p - next.point)).x(), f.friction.x(), 1e-9);
  EXPECT_NEAR((-kK * (p - next.point)).y(), f.friction.y(), 1e-9);
  // at the same point the trial is then exactly mu_k F_n: the contact sticks again with that force
  FrictionAnchor after;
  const ContactForce g = contact_law(params(0.3), kTop, p, v, next, after);
  EXPECT_FALSE(after.sliding);
  EXPECT_NEAR(g.friction.norm(), 3.0, 1e-9);
}

TEST(ContactLaw, StaticLimitWhileStickingKineticWhileSliding) {
  const ContactParams c = params(0.3, 0.5);  // limits 3 N sliding, 5 N sticking
  const Eigen::Vector3d a(0.4, 0.0, -0.5), v(0.0, 0.0, 0.0);
  auto at = [&](double trial, bool sliding, FrictionAnchor& next) {
    const Eigen::Vector3d p = a + Eigen::Vector3d(trial / kK, 0.0, -2e-4);
    return contact_law(c, kTop, p, v, FrictionAnchor{true, sliding, a}, next);
  };
  FrictionAnchor next;
  EXPECT_NEAR(at(4.0, false, next).friction.x(), -4.0, 1e-9);  // sticking holds 4 N < 5 N
  EXPECT_FALSE(next.sliding);
  EXPECT_NEAR(at(5.5, false, next).friction.x(), -3.0, 1e-12);  // breaks away: drops to 3 N
  EXPECT_TRUE(next.sliding);
  EXPECT_NEAR(at(4.0, true, next).friction.x(), -3.0, 1e-12);  // sliding: 4 N > 3 N keeps sliding
  EXPECT_TRUE(next.sliding);
  EXPECT_NEAR(at(2.5, true, next).friction.x(), -2.5, 1e-9);  // below 3 N: sticks again
  EXPECT_FALSE(next.sliding);
}

TEST(ContactLaw, FrictionlessIsTheNormalSpringDamperBitForBit) {
  const double D = 20.0, depth = 3.7e-4, vz = -0.013;
  const PointInside in{depth, Eigen::Vector3d::UnitZ()};
  FrictionAnchor next{true, true, Eigen::Vector3d(1, 2, 3)};
  const ContactForce f = contact_law(params(0.0, -1.0, D), in, Eigen::Vector3d(0.4, 0.0, -0.5 - depth),
                                     Eigen::Vector3d(0.3, 0.0, vz), FrictionAnchor{}, next);
  EXPECT_EQ(f.normal.z(), std::max(0.0, kK * depth - D * vz));  // the formula before friction existed
  EXPECT_EQ(f.normal.x(), 0.0);
  EXPECT_EQ(f.friction, Eigen::Vector3d::Zero());
  EXPECT_FALSE(next.active);
}

// --- the arm on a frictional plane ------------------------------------------------------------

struct Arm {
  explicit Arm(const ContactParams& c, SimulationConfig cfg = {}) : sim(cfg, PlanarArmParams{}) {
    plane = sim.environment().add_plane(Eigen::Vector3d::UnitZ(), kSurface, c);
  }
  void start(double x, double z, double vx = 0.0) {
    AxisVector x0(2);
    x0 << x, z;
    const JointVector q = sim.robot().inverse_kinematics(x0);
    sim.set_joint_state(q, jv(0, 0));
    const RobotState s = sim.state();
    const Eigen::Vector2d dq = Eigen::Matrix2d(s.J).inverse() * Eigen::Vector2d(vx, 0.0);
    sim.set_joint_state(q, jv(dq[0], dq[1]));
  }
  // Holds the world force (fx, fz) on the tool through J^T, with joint damping kd (N*m*s/rad).
  void advance(double fx, double fz, double kd) {
    const RobotState s = sim.state();
    const Eigen::Vector2d tau = s.J.transpose() * Eigen::Vector2d(fx, fz) - kd * Eigen::Vector2d(s.dq[0], s.dq[1]);
    sim.advance(jv(tau[0], tau[1]));
  }
  Eigen::Vector3d friction() const { return sim.true_friction_force_world(); }
  Eigen::Vector3d normal() const { return sim.true_force_world() - sim.true_friction_force_world(); }
  Simulation sim;
  Environment::ObjectId plane = -1;
};

TEST(Friction, ConstantSpeedSlidingIsMuKTimesTheNormalForceAgainstTheMotion) {
  const double mu = 0.3, speed = 0.05;  // m/s
  Arm arm(params(mu));
  arm.start(0.4, kSurface);
  double max_rel = 0.0, worst_direction = 1.0, v_sum = 0.0;
  int sliding = 0;
  for (int k = 0; k < 1000; ++k) {
    const double t = k * arm.sim.control_dt();
    const RobotState s = arm.sim.state();
    const double x_ref = 0.4 + speed * std::max(0.0, t - 0.1);
    const double v_ref = t > 0.1 ? speed : 0.0;
    const double vx = s.dx[0];
    // a stiff PD on x toward the moving reference, a damped 10 N press on z
    arm.advance(3000.0 * (x_ref - s.x[0]) + 200.0 * (v_ref - vx), -kPress - 20.0 * s.dx[1], 0.0);
    if (t < 0.3) continue;
    ASSERT_TRUE(arm.sim.environment().sliding(arm.plane)) << "t = " << t;
    const Eigen::Vector3d ft = arm.friction(), fn = arm.normal();
    max_rel = std::max(max_rel, std::abs(ft.norm() / (mu * fn.norm()) - 1.0));
    worst_direction = std::min(worst_direction, -ft.normalized().x());  // 1: exactly against +x
    EXPECT_GT(vx, 0.0);
    EXPECT_NEAR(ft.dot(fn), 0.0, 1e-9);
    v_sum += vx;
    ++sliding;
  }
  std::printf(
      "[ measured ] sliding at %.3f m/s (mean %.5f): max | |f_t| / (mu F_n) - 1 | = %.3g over %d steps, "
      "min cos(f_t, -x) = %.15f\n",
      speed, v_sum / sliding, max_rel, sliding, worst_direction);
  EXPECT_LT(max_rel, 1e-6);
  EXPECT_GT(worst_direction, 1.0 - 1e-12);
  EXPECT_NEAR(v_sum / sliding, speed, 0.01 * speed);
}

TEST(Friction, TangentialPushBelowTheStaticLimitSticks) {
  // The push rises smoothly over 0.2 s: a step of 2 N would overshoot to ~4 N in the lightly damped
  // stick spring, above the limit.
  const double mu = 0.3, push = 2.0;  // N, below mu F_n = 3 N
  Arm arm(params(mu));
  arm.start(0.4, kSurface);
  for (int k = 0; k < 300; ++k) arm.advance(0.0, -kPress, 5.0);  // press and settle
  const Environment& env = arm.sim.environment();
  ASSERT_TRUE(env.friction_anchor(arm.plane).active);
  const Eigen::Vector3d anchor = env.friction_anchor(arm.plane).point;
  double max_d = 0.0, max_fn = 0.0;
  for (int k = 0; k < 1000; ++k) {
    const double ramp = std::min(1.0, k * arm.sim.control_dt() / 0.2);
    arm.advance(push * 0.5 * (1.0 - std::cos(std::numbers::pi * ramp)), -kPress, 5.0);
    ASSERT_FALSE(env.sliding(arm.plane)) << "k = " << k;
    ASSERT_EQ(env.friction_anchor(arm.plane).point, anchor);
    max_d = std::max(max_d, std::abs(arm.sim.robot().tool_point_world().x() - anchor.x()));
    max_fn = std::max(max_fn, arm.normal().norm());
  }
  // While sticking |k_t d_t + c_t v_t| <= mu_s F_n with c_t = D = 0: |d_t| <= mu_s F_n / k_t.
  const double bound = mu * max_fn / kK;
  const double d_end = arm.sim.robot().tool_point_world().x() - anchor.x();
  std::printf(
      "[ measured ] sticking under %.1f N: max |x - anchor| %.2f um (bound mu_s F_n,max / k_t = %.2f um), "
      "at rest %.4f um (push / k_t = %.4f um), f_t %.9f N\n",
      push, max_d * 1e6, bound * 1e6, d_end * 1e6, push / kK * 1e6, arm.friction().x());
  EXPECT_LE(max_d, bound);
  EXPECT_NEAR(d_end, push / kK, 1e-3 * push / kK);
  EXPECT_NEAR(arm.friction().x(), -push, 1e-4);
}

TEST(Friction, StaticAboveKineticGivesTheBreakAwayPeak) {
  const double mu_k = 0.3, mu_s = 0.5, rate = 10.0;  // N/s push ramp
  Arm arm(params(mu_k, mu_s));
  arm.start(0.4, kSurface);
  for (int k = 0; k < 300; ++k) arm.advance(0.0, -kPress, 5.0);
  const Environment& env = arm.sim.environment();
  double peak = 0.0, peak_fn = 0.0, max_rel_kinetic = 0.0;
  int break_step = -1, sliding = 0;
  for (int k = 0; k < 2000 && (break_step < 0 || k < break_step + 200); ++k) {
    const double push = rate * k * arm.sim.control_dt();
    arm.advance(push, -kPress, 5.0);
    const double ft = arm.friction().norm(), fn = arm.normal().norm();
    if (break_step < 0) {
      if (env.sliding(arm.plane)) {
        break_step = k;
      } else if (ft > peak) {
        peak = ft;
        peak_fn = fn;
      }
    }
    if (env.sliding(arm.plane)) {
      max_rel_kinetic = std::max(max_rel_kinetic, std::abs(ft / (mu_k * fn) - 1.0));
      ++sliding;
    }
  }
  ASSERT_GE(break_step, 0);
  std::printf(
      "[ measured ] break-away at %.3f s: peak |f_t| %.4f N = %.5f F_n (mu_s %.2f), then sliding %d steps at "
      "mu_k F_n to %.3g\n",
      break_step * arm.sim.control_dt(), peak, peak / peak_fn, mu_s, sliding, max_rel_kinetic);
  // the peak is mu_s F_n to within one step of the ramp (rate * dt = 0.01 N)
  EXPECT_LE(peak, mu_s * peak_fn * (1.0 + 1e-12));
  EXPECT_GE(peak, mu_s * peak_fn - 0.05);
  EXPECT_GT(sliding, 150);
  EXPECT_LT(max_rel_kinetic, 1e-6);
}

// The energy of the arm pressing with a constant world force (0, 0, fz) on the frictional plane,
// without gravity: kinetic + the press's potential + both contact springs (the tangential one from
// the anchor the next step starts from), plus the term of the discrete scheme, (h/2) v . F(q).
// Symplectic Euler with the force of the step's start (v' = v + h M^-1 F(q), q' = q + h v') keeps
// exactly E + (h/2) v . F for a linear spring, not E itself: at the first contact step, for
// instance, the tool moves h v before the anchor spring acts, which stores 0.5 k_t (h v)^2 (1 mJ at
// 0.2 m/s) in E, and the (h/2) v . F term takes exactly that back.
struct Energy {
  double plain = 0.0;     // J, E
  double discrete = 0.0;  // J, E + (h/2) v . F
};
Energy energy(Arm& arm, double fz) {
  const RobotState s = arm.sim.state();
  const Eigen::Vector2d dq(s.dq[0], s.dq[1]);
  const double kinetic = 0.5 * dq.dot(PlanarArm::mass_matrix(PlanarArmParams{}, s.q[1]) * dq);
  const Eigen::Vector3d p = arm.sim.robot().tool_point_world();
  const Eigen::Vector3d v(s.dx[0], 0.0, s.dx[1]);
  const double depth = std::max(0.0, kSurface - p.z());
  Eigen::Vector3d force(0.0, 0.0, fz + kK * depth);  // the press and the normal spring, N
  double tangential = 0.0;
  const FrictionAnchor& a = arm.sim.environment().friction_anchor(arm.plane);
  if (a.active) {
    const Eigen::Vector3d d = p - a.point;
    const Eigen::Vector3d d_t = d - d.z() * Eigen::Vector3d::UnitZ();
    tangential = 0.5 * kK * d_t.squaredNorm();
    force -= kK * d_t;
  }
  Energy e;
  e.plain = kinetic - fz * p.z() + 0.5 * kK * depth * depth + tangential;
  e.discrete = e.plain + 0.5 * arm.sim.control_dt() * v.dot(force);
  return e;
}

TEST(Friction, FreeSlideLosesEnergyAndNeverGainsAny) {
  const double mu = 0.3, v0 = 0.2;  // m/s
  SimulationConfig cfg;
  cfg.gravity = Eigen::Vector3d::Zero();
  Arm arm(params(mu), cfg);
  arm.start(0.4, kSurface - kPress / kK, v0);  // at the normal equilibrium, sliding along +x
  const Energy e0 = energy(arm, -kPress);
  const RobotState s0 = arm.sim.state();
  const Eigen::Vector2d dq0(s0.dq[0], s0.dq[1]);
  const double kinetic0 = 0.5 * dq0.dot(PlanarArm::mass_matrix(PlanarArmParams{}, s0.q[1]) * dq0);
  double low = e0.discrete, worst_rise = 0.0, low_plain = e0.plain, worst_rise_plain = 0.0;
  double worst_rise_sticking = 0.0;
  int stop_step = -1;
  bool slid = false;
  for (int k = 0; k < 1000; ++k) {
    arm.advance(0.0, -kPress, 0.0);
    const Energy e = energy(arm, -kPress);
    const bool sliding = arm.sim.environment().sliding(arm.plane);
    worst_rise = std::max(worst_rise, e.discrete - low);  // above the lowest energy so far
    low = std::min(low, e.discrete);
    worst_rise_plain = std::max(worst_rise_plain, e.plain - low_plain);
    low_plain = std::min(low_plain, e.plain);
    slid = slid || sliding;
    if (stop_step < 0 && slid && !sliding) stop_step = k;
    if (stop_step >= 0) worst_rise_sticking = std::max(worst_rise_sticking, e.discrete - low);
  }
  const Energy e1 = energy(arm, -kPress);
  std::printf(
      "[ measured ] free slide from %.2f m/s: energy %.6f -> %.6f J (dissipated %.6f J of %.6f J kinetic), stops "
      "after %d steps; largest rise above the running minimum: E + (h/2) v.F %.3g J (%.3g J while sticking), "
      "E %.3g J\n",
      v0, e0.discrete, e1.discrete, e0.discrete - e1.discrete, kinetic0, stop_step, worst_rise, worst_rise_sticking,
      worst_rise_plain);
  EXPECT_GT(stop_step, 10);
  EXPECT_GT(e0.discrete - e1.discrete, 0.99 * kinetic0);  // the kinetic energy is gone, but for the stick spring's
  EXPECT_LT(worst_rise, 1e-8);  // measured 5.1e-10 J (rounding, and M(q) varying within a step)
}

TEST(Friction, FrictionlessPlaneForceIsTheNormalFormulaBitForBit) {
  const double D = 20.0;
  Arm arm(params(0.0, -1.0, D));
  arm.start(0.4, kSurface + 0.0005);
  int in_contact = 0;
  for (int k = 0; k < 600; ++k) {
    const Eigen::Vector3d p = arm.sim.robot().tool_point_world();
    const RobotState s = arm.sim.state();
    const double vz = s.dx[1];
    const double t = k * arm.sim.control_dt();
    // a PD drags the tool along x (a sine of 2 cm), 20 N press
    arm.advance(2000.0 * (0.4 + 0.02 * std::sin(10.0 * t) - s.x[0]) - 50.0 * s.dx[0], -20.0, 0.0);
    const double depth = kSurface - p.z();
    const Eigen::Vector3d f = arm.sim.true_force_world();
    EXPECT_EQ(arm.friction(), Eigen::Vector3d::Zero());
    EXPECT_EQ(f.x(), 0.0);
    if (depth > 0.0) {
      EXPECT_EQ(f.z(), std::max(0.0, kK * depth - D * vz)) << "k = " << k;
      ++in_contact;
    } else {
      EXPECT_EQ(f.z(), 0.0);
    }
  }
  EXPECT_GT(in_contact, 500);
}

TEST(Friction, AnchorIsForgottenWhenContactEnds) {
  Arm arm(params(0.3));
  arm.start(0.4, kSurface);
  for (int k = 0; k < 100; ++k) arm.advance(0.0, -kPress, 5.0);
  EXPECT_TRUE(arm.sim.environment().friction_anchor(arm.plane).active);
  for (int k = 0; k < 200; ++k) arm.advance(0.0, +kPress, 5.0);  // lift off
  EXPECT_FALSE(arm.sim.environment().in_contact());
  EXPECT_FALSE(arm.sim.environment().friction_anchor(arm.plane).active);
  EXPECT_EQ(arm.friction(), Eigen::Vector3d::Zero());
}

TEST(Friction, ControlInstantForceIsTheNextStepsForce) {
  Arm arm(params(0.3, 0.5, 20.0));
  arm.start(0.4, kSurface + 0.0002);
  int sliding = 0;
  for (int k = 0; k < 800; ++k) {
    const double t = k * arm.sim.control_dt();
    const Eigen::Vector3d now = arm.sim.environment().contact_force_now();
    arm.advance(8.0 * std::sin(8.0 * t), -kPress, 2.0);
    ASSERT_EQ(arm.sim.true_force_world(), now) << "k = " << k;
    if (arm.sim.environment().sliding(arm.plane)) ++sliding;
  }
  EXPECT_GT(sliding, 10);  // both regimes were exercised
}

}  // namespace
}  // namespace mvdc::sim
