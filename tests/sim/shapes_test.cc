// The environment's shapes (sim/point_inside.h): the normal force is K x depth along the
// closed-form outward normal on a rotated box face, a sphere, a cylinder's side and its end caps,
// in the physics step and at the control instant alike; friction stays in the tangent plane of a
// curved surface; a step made of two boxes loses and regains contact under a sliding tool; the
// proximity ray reads the gap to each shape.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/simulation.h"

namespace mvdc::sim {
namespace {

constexpr double kK = 5.0e4;  // N/m
constexpr double kDeg = std::numbers::pi / 180.0;

JointVector jv(double a, double b) {
  JointVector v(2);
  v << a, b;
  return v;
}

ContactParams stiff(double mu = 0.0) {
  ContactParams c;
  c.stiffness = kK;
  c.friction = mu;
  return c;
}

// Puts the 2-link arm's tool point at p (p.y() must be 0, the arm's plane), at rest.
void place(Simulation& sim, const Eigen::Vector3d& p) {
  ASSERT_EQ(p.y(), 0.0);
  AxisVector x(2);
  x << p.x(), p.z();
  sim.set_joint_state(sim.robot().inverse_kinematics(x), jv(0, 0));
  ASSERT_NEAR((sim.robot().tool_point_world() - p).norm(), 0.0, 1e-12);
}

// The force at the tool point p, at rest: contact_force_now() and the next physics step's, which
// must be the same to the bit.
Eigen::Vector3d force_at(Simulation& sim, const Eigen::Vector3d& p) {
  place(sim, p);
  const Eigen::Vector3d now = sim.environment().contact_force_now();
  sim.advance(jv(0, 0));
  EXPECT_EQ(sim.true_force_world(), now);
  return now;
}

void expect_force(const Eigen::Vector3d& f, double depth, const Eigen::Vector3d& normal) {
  const Eigen::Vector3d expected = kK * depth * normal;
  EXPECT_LT((f - expected).norm(), 1e-9) << "force " << f.transpose() << ", expected " << expected.transpose();
}

TEST(Shapes, RotatedBoxFaceIsKTimesDepthAlongTheRotatedNormal) {
  // A box rotated 20 deg about y (a slope in the arm's plane) and one rotated 35 deg about a skew
  // axis, placed so that the point 0.3 mm under its top face (local +z) lies in the plane y = 0.
  const Eigen::Vector3d half(0.2, 0.1, 0.05);
  for (const Eigen::AngleAxisd& r : {Eigen::AngleAxisd(20.0 * kDeg, Eigen::Vector3d::UnitY()),
                                     Eigen::AngleAxisd(35.0 * kDeg, Eigen::Vector3d(1, 2, 3).normalized())}) {
    const Eigen::Matrix3d R = r.toRotationMatrix();
    for (double depth : {1e-5, 3e-4, 2e-3}) {
      Simulation sim(SimulationConfig{}, PlanarArmParams{});
      const Eigen::Vector3d local(0.04, -0.02, half.z() - depth);
      const Eigen::Vector3d target(0.5, 0.0, -0.5);
      const Eigen::Vector3d center = target - R * local;
      sim.environment().add_box(center, half, stiff(), Eigen::Quaterniond(R));
      const Eigen::Vector3d f = force_at(sim, target);
      expect_force(f, depth, R.col(2));
      EXPECT_NEAR(sim.environment().penetration(), depth, 1e-12);
    }
  }
}

TEST(Shapes, ABoxKeepsTheFaceThePointEnteredThrough) {
  // Top face z = -0.5, side face x = 0.5. The point (0.4999, -0.5002) is 0.2 mm under the top and
  // 0.1 mm inside the side: entering there at once, the nearest face (the side) pushes 5 N along
  // +x; reached from under the top face (0.499, -0.5001), the top keeps pushing, 10 N along +z.
  const Eigen::Vector3d center(0.4, 0.0, -0.55), half(0.1, 0.1, 0.05);
  const Eigen::Vector3d near_edge(0.4999, 0.0, -0.5002);
  {
    Simulation sim(SimulationConfig{}, PlanarArmParams{});
    sim.environment().add_box(center, half, stiff());
    expect_force(force_at(sim, near_edge), 1e-4, Eigen::Vector3d::UnitX());
  }
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  const auto box = sim.environment().add_box(center, half, stiff());
  expect_force(force_at(sim, Eigen::Vector3d(0.499, 0.0, -0.5001)), 1e-4, Eigen::Vector3d::UnitZ());
  expect_force(force_at(sim, near_edge), 2e-4, Eigen::Vector3d::UnitZ());
  EXPECT_NEAR(sim.environment().penetration(box), 2e-4, 1e-12);
  // out of the box through the side (not the face it pressed): no force, and the face is forgotten
  EXPECT_EQ(force_at(sim, Eigen::Vector3d(0.5001, 0.0, -0.5002)).norm(), 0.0);
  expect_force(force_at(sim, near_edge), 1e-4, Eigen::Vector3d::UnitX());
  // removed and inserted again: a new contact, by the nearest face (the side kept would push 50 N)
  sim.environment().remove(box);
  sim.environment().insert(box);
  expect_force(force_at(sim, Eigen::Vector3d(0.499, 0.0, -0.5001)), 1e-4, Eigen::Vector3d::UnitZ());
}

TEST(Shapes, SphereIsKTimesDepthAlongTheRadius) {
  const Eigen::Vector3d c(0.5, 0.0, -0.7);
  const double radius = 0.2;
  for (double theta : {0.0, 25.0, -60.0}) {
    for (double depth : {1e-5, 3e-4, 2e-3}) {
      Simulation sim(SimulationConfig{}, PlanarArmParams{});
      sim.environment().add_sphere(c, radius, stiff());
      const Eigen::Vector3d n(std::sin(theta * kDeg), 0.0, std::cos(theta * kDeg));
      Eigen::Vector3d p = c + (radius - depth) * n;
      p.y() = 0.0;
      expect_force(force_at(sim, p), radius - (p - c).norm(), (p - c).normalized());
      EXPECT_NEAR(sim.environment().penetration(), depth, 1e-12);
    }
  }
}

TEST(Shapes, CylinderSideIsKTimesDepthAlongTheRadialNormal) {
  // Axis along y (a crest across the arm's plane), and a skew axis in the horizontal plane.
  const double radius = 0.3, length = 0.4;
  for (const Eigen::Vector3d& axis : {Eigen::Vector3d(0, 1, 0), Eigen::Vector3d(1, 2, 0)}) {
    const Eigen::Vector3d a = axis.normalized();
    for (double theta : {0.0, 20.0, -40.0}) {
      const double depth = 4e-4;
      // radial unit vector u: perpendicular to a, at theta from +z toward the horizontal a x z
      const Eigen::Vector3d side = a.cross(Eigen::Vector3d::UnitZ()).normalized();
      const Eigen::Vector3d u = std::cos(theta * kDeg) * Eigen::Vector3d::UnitZ() + std::sin(theta * kDeg) * side;
      const Eigen::Vector3d target(0.5, 0.0, -0.5);
      const Eigen::Vector3d center = target - (radius - depth) * u - 0.05 * a;  // 5 cm off the middle
      Simulation sim(SimulationConfig{}, PlanarArmParams{});
      sim.environment().add_cylinder(center, radius, length, axis, stiff());
      expect_force(force_at(sim, target), depth, u);
      EXPECT_NEAR(sim.environment().penetration(), depth, 1e-12);
    }
  }
}

TEST(Shapes, CylinderCapIsKTimesDepthAlongTheAxis) {
  const double radius = 0.1, length = 0.2;
  for (const Eigen::Vector3d& axis :
       {Eigen::Vector3d(0, 0, 1), Eigen::Vector3d(std::sin(30 * kDeg), 0, std::cos(30 * kDeg)),
        Eigen::Vector3d(0, 0, -2)}) {
    const Eigen::Vector3d a = axis.normalized();
    for (double depth : {1e-5, 5e-4}) {
      // 3 cm off the axis, depth under the cap that faces up (+a, or -a for the downward axis)
      const Eigen::Vector3d up = a.z() > 0.0 ? a : Eigen::Vector3d(-a);
      const Eigen::Vector3d off = up.cross(Eigen::Vector3d::UnitY()).normalized();
      const Eigen::Vector3d target(0.5, 0.0, -0.5);
      const Eigen::Vector3d center = target - (0.5 * length - depth) * up - 0.03 * off;
      Simulation sim(SimulationConfig{}, PlanarArmParams{});
      sim.environment().add_cylinder(center, radius, length, axis, stiff());
      expect_force(force_at(sim, target), depth, up);
      EXPECT_NEAR(sim.environment().penetration(), depth, 1e-12);
    }
  }
}

TEST(Shapes, CylinderRimTakesTheNearerOfSideAndCap) {
  // Vertical axis, top cap at z = -0.5, side at rho = 0.1: 0.2 mm under the cap and 0.5 mm inside
  // the side the cap is nearer; 0.5 mm under the cap and 0.2 mm inside the side, the side.
  const Eigen::Vector3d center(0.4, 0.0, -0.6);
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  sim.environment().add_cylinder(center, 0.1, 0.2, Eigen::Vector3d::UnitZ(), stiff());
  expect_force(force_at(sim, Eigen::Vector3d(0.4 + 0.1 - 5e-4, 0.0, -0.5 - 2e-4)), 2e-4, Eigen::Vector3d::UnitZ());
  expect_force(force_at(sim, Eigen::Vector3d(0.4 + 0.1 - 2e-4, 0.0, -0.5 - 5e-4)), 2e-4, Eigen::Vector3d::UnitX());
  expect_force(force_at(sim, Eigen::Vector3d(0.4 + 0.1 + 1e-6, 0.0, -0.5 - 5e-4)), 0.0, Eigen::Vector3d::UnitX());
  EXPECT_FALSE(sim.environment().in_contact());
}

TEST(Shapes, RejectsBadShapes) {
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  Environment& env = sim.environment();
  EXPECT_THROW(env.add_sphere(Eigen::Vector3d::Zero(), 0.0), std::invalid_argument);
  EXPECT_THROW(env.add_sphere(Eigen::Vector3d::Zero(), -1.0), std::invalid_argument);
  EXPECT_THROW(env.add_cylinder(Eigen::Vector3d::Zero(), 0.0, 1.0, Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_THROW(env.add_cylinder(Eigen::Vector3d::Zero(), 0.1, 0.0, Eigen::Vector3d::UnitZ()), std::invalid_argument);
  EXPECT_THROW(env.add_cylinder(Eigen::Vector3d::Zero(), 0.1, 1.0, Eigen::Vector3d::Zero()), std::invalid_argument);
  EXPECT_EQ(env.size(), 0);
}

// Presses 10 N down through J^T while a PD drags the tool along x at `speed` from x0.
struct Wiper {
  Simulation& sim;
  double x0, speed;
  void step(int k) {
    const RobotState s = sim.state();
    const double t = k * sim.control_dt();
    const Eigen::Vector2d f(2000.0 * (x0 + speed * t - s.x[0]) + 150.0 * (speed - s.dx[0]), -10.0 - 10.0 * s.dx[1]);
    const Eigen::Vector2d tau = s.J.transpose() * f;
    sim.advance(jv(tau[0], tau[1]));
  }
};

TEST(Shapes, FrictionOnACurvedSurfaceIsTangentialAndMuKTimesTheNormalForce) {
  const double mu = 0.3;
  for (bool sphere : {false, true}) {
    Simulation sim(SimulationConfig{}, PlanarArmParams{});
    const Eigen::Vector3d c(0.5, 0.0, -0.8);  // crest at z = -0.5
    const auto id = sphere ? sim.environment().add_sphere(c, 0.3, stiff(mu))
                           : sim.environment().add_cylinder(c, 0.3, 0.5, Eigen::Vector3d::UnitY(), stiff(mu));
    place(sim, Eigen::Vector3d(0.45, 0.0, -0.8 + std::sqrt(0.09 - 0.05 * 0.05)));
    Wiper w{sim, 0.45, 0.05};
    int sliding = 0;
    double max_rel = 0.0, max_normal = 0.0;
    for (int k = 0; k < 2000; ++k) {
      w.step(k);
      if (!sim.environment().sliding(id)) continue;
      const Eigen::Vector3d p = sim.robot().tool_point_world();
      const Eigen::Vector3d n = (p - c).normalized();  // at the end of the step: only close to the step's normal
      const Eigen::Vector3d ft = sim.environment().friction_force(id);
      const Eigen::Vector3d fn = sim.environment().contact_force(id) - ft;
      max_rel = std::max(max_rel, std::abs(ft.norm() / (mu * fn.norm()) - 1.0));
      max_normal = std::max(max_normal, std::abs(ft.dot(fn.normalized())));
      EXPECT_GT(fn.normalized().dot(n), 1.0 - 1e-6);
      ++sliding;
    }
    std::printf("[ measured ] %s crest: %d sliding steps, max | |f_t| / (mu F_n) - 1 | %.3g, max |f_t . n| %.3g N\n",
                sphere ? "sphere" : "cylinder", sliding, max_rel, max_normal);
    EXPECT_GT(sliding, 1500);
    EXPECT_LT(max_rel, 1e-6);
    EXPECT_LT(max_normal, 1e-9);
  }
}

TEST(Shapes, StepOfTwoBoxesLosesAndRegainsContact) {
  // Box A, top z = -0.5, for x in [0.3, 0.5]; box B, top 5 mm lower, for x in [0.5, 0.7]. The tool
  // wipes from x = 0.45 toward +x at 5 cm/s pressing 10 N: contact with A, none over the drop,
  // then contact with B.
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  Environment& env = sim.environment();
  const auto a = env.add_box(Eigen::Vector3d(0.4, 0.0, -0.55), Eigen::Vector3d(0.1, 0.1, 0.05), stiff(0.3));
  const auto b = env.add_box(Eigen::Vector3d(0.6, 0.0, -0.555), Eigen::Vector3d(0.1, 0.1, 0.05), stiff(0.3));
  place(sim, Eigen::Vector3d(0.45, 0.0, -0.5));
  Wiper w{sim, 0.45, 0.05};
  int phase = 0;  // 0: on A, 1: in the air after A, 2: on B
  int air_steps = 0;
  double x_lost = 0.0, x_regained = 0.0, fz_on_b = 0.0;
  double most_pushed_forward = 0.0;  // N: A's largest force along +x (its friction pulls along -x)
  for (int k = 0; k < 2000; ++k) {
    w.step(k);
    const bool on_a = env.penetration(a) > 0.0, on_b = env.penetration(b) > 0.0;
    most_pushed_forward = std::max(most_pushed_forward, env.contact_force(a).x());
    const double x = sim.robot().tool_point_world().x();
    if (phase == 0 && !on_a && !on_b && x > 0.49) {
      phase = 1;
      x_lost = x;
    } else if (phase == 1) {
      if (on_b) {
        phase = 2;
        x_regained = x;
      } else {
        ++air_steps;
        EXPECT_EQ(sim.true_force_world().norm(), 0.0);
      }
    } else if (phase == 2) {
      EXPECT_FALSE(on_a);
      fz_on_b = env.contact_force(b).z();
    }
  }
  std::printf(
      "[ measured ] step down 5 mm: contact lost at x = %.4f m, %d steps in the air, regained at x = %.4f m; "
      "F_z on the lower box at the end %.4f N; the upper box's largest push along +x %.3g N\n",
      x_lost, air_steps, x_regained, fz_on_b, most_pushed_forward);
  EXPECT_EQ(most_pushed_forward, 0.0);  // its side face never pushes the tool on over the edge
  EXPECT_EQ(phase, 2);
  EXPECT_GT(air_steps, 5);
  EXPECT_GT(x_lost, 0.499);
  EXPECT_LT(x_lost, 0.502);
  EXPECT_GT(x_regained, 0.5);
  EXPECT_NEAR(fz_on_b, 10.0, 0.5);
}

}  // namespace
}  // namespace mvdc::sim

namespace mvdc::sim {
namespace {

TEST(Shapes, ProximityRayReadsTheGapToEveryShape) {
  // A ray straight down from 3 mm above each surface, and the near-face case 0.1 mm inside.
  const double gap = 0.003;
  for (int shape = 0; shape < 3; ++shape) {
    Simulation sim(SimulationConfig{}, PlanarArmParams{});
    Environment& env = sim.environment();
    const Eigen::Vector3d top(0.5, 0.0, -0.5);  // the surface point under the tool
    if (shape == 0) env.add_sphere(top - Eigen::Vector3d(0, 0, 0.2), 0.2, stiff());
    if (shape == 1) env.add_cylinder(top - Eigen::Vector3d(0, 0, 0.3), 0.3, 0.4, Eigen::Vector3d::UnitY(), stiff());
    if (shape == 2) {
      const Eigen::Matrix3d R = Eigen::AngleAxisd(15.0 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
      env.add_box(top - R * Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(0.2, 0.1, 0.05), stiff(),
                  Eigen::Quaterniond(R));
    }
    // `top` lies on every surface, so the ray down from `gap` above it reads `gap`
    const int channel = sim.add_proximity_sensor(-Eigen::Vector3d::UnitZ(), 0.1);
    place(sim, top + Eigen::Vector3d(0, 0, gap));
    sim.world().update_aabbs();
    const double above = sim.proximity_sensor(channel).measure();
    place(sim, top - Eigen::Vector3d(0, 0, 1e-4));
    const double inside = sim.proximity_sensor(channel).measure();
    std::printf("[ measured ] proximity, shape %d: reads the %.3f m gap to %.3g m; %.3g m inside\n", shape, gap,
                above - gap, inside);
    EXPECT_NEAR(above, gap, 1e-9) << "shape " << shape;
    EXPECT_EQ(inside, 0.0) << "shape " << shape;
  }
}

}  // namespace
}  // namespace mvdc::sim
