// Planar arm: kinematics, Jacobian, IK, gravity torque and gravity compensation.
#include "sim/planar_arm.h"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/simulation.h"

namespace mvdc::sim {
namespace {

JointVector jv(double a, double b) {
  JointVector v(2);
  v << a, b;
  return v;
}

TEST(PlanarArm, ForwardKinematicsMatchesClosedFormAndBullet) {
  World world;
  PlanarArm arm(world);
  const double qs[][2] = {{0.0, 0.0}, {0.3, 0.7}, {1.5658, -1.6659}, {-2.0, 2.5}, {3.0, -0.4}};
  for (const auto& q : qs) {
    arm.set_joint_state(jv(q[0], q[1]), jv(0.0, 0.0));
    const double x = 0.5 * std::cos(q[0]) + 0.5 * std::cos(q[0] + q[1]);
    const double z = -(0.5 * std::sin(q[0]) + 0.5 * std::sin(q[0] + q[1]));
    const Eigen::Vector2d fk = arm.forward_kinematics(Eigen::Vector2d(q[0], q[1]));
    EXPECT_NEAR(fk.x(), x, 1e-15);
    EXPECT_NEAR(fk.y(), z, 1e-15);
    const Eigen::Vector3d p = arm.tool_point_world();  // Bullet's link frames
    EXPECT_NEAR(p.x(), x, 1e-12);
    EXPECT_NEAR(p.y(), 0.0, 1e-12);
    EXPECT_NEAR(p.z(), z, 1e-12);
  }
}

TEST(PlanarArm, BasePositionOffsetsTheToolPoint) {
  World world;
  PlanarArmParams p;
  p.base_position = Eigen::Vector3d(0.1, 0.2, -0.3);
  PlanarArm arm(world, p);
  arm.set_joint_state(jv(0.3, 0.7), jv(0.0, 0.0));
  const Eigen::Vector2d fk = arm.forward_kinematics(Eigen::Vector2d(0.3, 0.7));
  EXPECT_NEAR(arm.tool_point_world().x(), fk.x(), 1e-12);
  EXPECT_NEAR(arm.tool_point_world().y(), 0.2, 1e-12);
  EXPECT_NEAR(arm.tool_point_world().z(), fk.y(), 1e-12);
  EXPECT_NEAR(fk.x(), 0.1 + 0.5 * std::cos(0.3) + 0.5 * std::cos(1.0), 1e-15);
}

TEST(PlanarArm, JacobianMatchesFiniteDifferences) {
  World world;
  PlanarArm arm(world);
  const double h = 1e-6;
  const double qs[][2] = {{0.0, 0.0}, {0.3, 0.7}, {1.5658, -1.6659}, {-2.0, 2.5}};
  for (const auto& qa : qs) {
    const Eigen::Vector2d q(qa[0], qa[1]);
    const Eigen::Matrix2d J = arm.jacobian(q);
    for (int j = 0; j < 2; ++j) {
      Eigen::Vector2d dq = Eigen::Vector2d::Zero();
      dq[j] = h;
      const Eigen::Vector2d col = (arm.forward_kinematics(q + dq) - arm.forward_kinematics(q - dq)) / (2 * h);
      EXPECT_NEAR(J(0, j), col[0], 1e-9);
      EXPECT_NEAR(J(1, j), col[1], 1e-9);
    }
    // fill_state and the 3-D Jacobian agree with it.
    arm.set_joint_state(jv(q[0], q[1]), jv(0.4, -1.1));
    RobotState s;
    arm.fill_state(s);
    ASSERT_EQ(s.J.rows(), 2);
    ASSERT_EQ(s.J.cols(), 2);
    EXPECT_NEAR((s.J - J).norm(), 0.0, 1e-15);
    EXPECT_NEAR((s.dx - J * Eigen::Vector2d(0.4, -1.1)).norm(), 0.0, 1e-15);
    EXPECT_NEAR((s.x - arm.forward_kinematics(q)).norm(), 0.0, 1e-12);
    const PointJacobian J3 = arm.tool_jacobian_world();
    EXPECT_NEAR((J3.row(0) - J.row(0)).norm() + J3.row(1).norm() + (J3.row(2) - J.row(1)).norm(), 0.0, 1e-15);
  }
}

TEST(PlanarArm, InverseKinematicsGivesThePaperStart) {
  World world;
  PlanarArm arm(world);
  AxisVector x(2);
  x << 0.5, -0.45;
  const JointVector q = arm.inverse_kinematics(x);
  const Eigen::Vector2d fk = arm.forward_kinematics(Eigen::Vector2d(q[0], q[1]));
  EXPECT_NEAR(fk.x(), 0.5, 1e-12);
  EXPECT_NEAR(fk.y(), -0.45, 1e-12);
  // Elbow near (0.0024, -0.5): link 1 hangs down from the base.
  const double ex = 0.5 * std::cos(q[0]), ez = -0.5 * std::sin(q[0]);
  EXPECT_NEAR(ex, 0.0024, 2e-4);
  EXPECT_NEAR(ez, -0.5, 1e-4);
  EXPECT_LT(q[1], 0.0);
  // The other elbow reaches the same point.
  const Eigen::Vector2d up = arm.inverse_kinematics(Eigen::Vector2d(0.5, -0.45), Elbow::kUp);
  EXPECT_GT(up[1], 0.0);
  EXPECT_NEAR((arm.forward_kinematics(up) - Eigen::Vector2d(0.5, -0.45)).norm(), 0.0, 1e-12);
  // Out of reach.
  EXPECT_THROW(arm.inverse_kinematics(Eigen::Vector2d(1.2, 0.0), Elbow::kDown), std::invalid_argument);
}

TEST(PlanarArm, GravityTorqueIsTheGradientOfThePotential) {
  World world;
  PlanarArm arm(world);
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  auto V = [](const Eigen::Vector2d& q) {  // m g z of both COMs
    const double z1 = -0.25 * std::sin(q[0]);
    const double z2 = -(0.5 * std::sin(q[0]) + 0.25 * std::sin(q[0] + q[1]));
    return 9.81 * (z1 + z2);
  };
  const double h = 1e-6;
  for (const Eigen::Vector2d& q :
       {Eigen::Vector2d(0.0, 0.0), Eigen::Vector2d(0.3, 0.7), Eigen::Vector2d(1.57, -1.67)}) {
    const Eigen::Vector2d G = arm.gravity_torque(q, g);
    EXPECT_NEAR(G[0], (V(q + Eigen::Vector2d(h, 0)) - V(q - Eigen::Vector2d(h, 0))) / (2 * h), 1e-8);
    EXPECT_NEAR(G[1], (V(q + Eigen::Vector2d(0, h)) - V(q - Eigen::Vector2d(0, h))) / (2 * h), 1e-8);
  }
  // Horizontal arm: G1 = -g (m1 l1/2 + m2 (l1 + l2/2)) = -9.81 * 1.0, G2 = -g m2 l2/2.
  const Eigen::Vector2d G0 = arm.gravity_torque(Eigen::Vector2d(0, 0), g);
  EXPECT_NEAR(G0[0], -9.81, 1e-14);
  EXPECT_NEAR(G0[1], -9.81 * 0.25, 1e-14);
}

TEST(PlanarArm, GravityCompensationHoldsTheArmStill) {
  for (int substeps : {1, 10}) {
    SimulationConfig cfg;
    cfg.substeps = substeps;
    PlanarArmParams p;
    p.gravity_compensation = true;
    Simulation sim(cfg, p);
    const JointVector q0 = jv(0.3, 0.7);  // far from hanging: large G
    sim.set_joint_state(q0, jv(0, 0));
    double drift = 0.0;
    for (int k = 0; k < 2000; ++k) {
      sim.advance(jv(0, 0));
      drift = std::max(drift, (sim.robot().joint_positions() - q0).cwiseAbs().maxCoeff());
    }
    EXPECT_LT(drift, 1e-10) << "substeps " << substeps;
    std::printf("[ measured ] gravity-compensated drift over 2 s (substeps %d): %.3g rad\n", substeps, drift);
  }
  // Switched off, the same arm falls.
  SimulationConfig cfg;
  PlanarArmParams p;
  p.gravity_compensation = false;
  Simulation sim(cfg, p);
  sim.set_joint_state(jv(0.3, 0.7), jv(0, 0));
  for (int k = 0; k < 100; ++k) sim.advance(jv(0, 0));
  EXPECT_GT(sim.robot().joint_positions()[0] - 0.3, 0.1);  // swings down (q1 grows)
}

TEST(PlanarArm, RejectsBadParametersAndSizes) {
  World world;
  PlanarArmParams p;
  p.tip_radius = 0.0;
  EXPECT_THROW(PlanarArm(world, p), std::invalid_argument);
  p = PlanarArmParams{};
  p.l1 = -1.0;
  EXPECT_THROW(PlanarArm(world, p), std::invalid_argument);
  PlanarArm arm(world);
  EXPECT_THROW(arm.apply_joint_torques(JointVector::Zero(3)), std::invalid_argument);
  EXPECT_THROW(arm.set_joint_state(JointVector::Zero(1), JointVector::Zero(2)), std::invalid_argument);
}

}  // namespace
}  // namespace mvdc::sim
