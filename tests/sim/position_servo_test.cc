// The simulated position servo (sim/position_servo.h): its dead time is exact, and on the planar
// 2-link arm a small joint step follows the second-order closed form of its bandwidth and damping.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "sim/position_servo.h"
#include "sim/simulation.h"

namespace mvdc::sim {
namespace {

PositionServo::MassMatrix planar_mass(const PlanarArmParams& arm) {
  return [arm](const JointVector& q) -> JointMatrix { return PlanarArm::mass_matrix(arm, q[1]); };
}

JointVector joints(double a, double b) {
  JointVector v(2);
  v << a, b;
  return v;
}

TEST(PositionServo, TheDeadTimeIsExactlyItsPeriods) {
  // 3 ms at 1 kHz: the command of period k acts at period k + 3; before, the servo holds q0 at rest
  PositionServo servo({30.0, 0.7, 0.003}, 0.001, 2, planar_mass({}));
  EXPECT_EQ(servo.delay_periods(), 3);
  const JointVector q0 = joints(0.2, -0.4);
  servo.reset(q0);
  for (int k = 0; k < 10; ++k) {
    const JointVector command = joints(0.2 + 0.01 * (k + 1), -0.4);
    const JointVector& tau = servo.step(command, joints(0.5 * k, 0.0), q0, JointVector::Zero(2));
    if (k < 3) {
      EXPECT_EQ(servo.position_due(), q0) << k;
      EXPECT_EQ(servo.velocity_due(), JointVector::Zero(2)) << k;
      EXPECT_EQ(tau, JointVector::Zero(2)) << k;
    } else {
      EXPECT_EQ(servo.position_due(), joints(0.2 + 0.01 * (k - 2), -0.4)) << k;
      EXPECT_EQ(servo.velocity_due()[0], 0.5 * (k - 3)) << k;
      EXPECT_NE(tau, JointVector::Zero(2)) << k;
    }
  }
  // no dead time: the command acts in its own period
  PositionServo now({30.0, 0.7, 0.0}, 0.001, 2, planar_mass({}));
  now.reset(q0);
  now.step(joints(0.3, -0.4), JointVector::Zero(2), q0, JointVector::Zero(2));
  EXPECT_EQ(now.position_due(), joints(0.3, -0.4));
}

TEST(PositionServo, TheTorqueIsTheMassMatrixTimesThePdAcceleration) {
  const PlanarArmParams arm;
  PositionServo servo({20.0, 0.5, 0.0}, 0.001, 2, planar_mass(arm));
  servo.reset(joints(0.0, -1.0));
  const JointVector q = joints(0.01, -1.02), dq = joints(0.3, -0.1);
  const JointVector& tau = servo.step(joints(0.02, -1.0), joints(0.1, 0.0), q, dq);
  const double w = 2.0 * std::numbers::pi * 20.0;
  const Eigen::Vector2d a(w * w * 0.01 + w * (0.1 - 0.3), w * w * 0.02 + w * (0.0 + 0.1));
  const Eigen::Vector2d expected = PlanarArm::mass_matrix(arm, -1.02) * a;
  EXPECT_NEAR(tau[0], expected[0], 1e-12);
  EXPECT_NEAR(tau[1], expected[1], 1e-12);
}

TEST(PositionServo, RefusesBadParameters) {
  EXPECT_THROW(PositionServo({0.0, 0.7, 0.0}, 0.001, 2, planar_mass({})), std::invalid_argument);
  EXPECT_THROW(PositionServo({30.0, -0.1, 0.0}, 0.001, 2, planar_mass({})), std::invalid_argument);
  EXPECT_THROW(PositionServo({30.0, 0.7, 0.0025}, 0.001, 2, planar_mass({})), std::invalid_argument);
  EXPECT_THROW(PositionServo({30.0, 0.7, -0.001}, 0.001, 2, planar_mass({})), std::invalid_argument);
}

// The unit step response of q'' + 2 zeta w q' + w^2 q = w^2 u (zeta < 1), t >= 0.
double step_response(double t, double w, double zeta) {
  if (t <= 0.0) return 0.0;
  const double wd = w * std::sqrt(1.0 - zeta * zeta);
  return 1.0 - std::exp(-zeta * w * t) * (std::cos(wd * t) + zeta / std::sqrt(1.0 - zeta * zeta) * std::sin(wd * t));
}

TEST(PositionServo, ASmallStepOnThePlanarArmFollowsTheSecondOrderClosedForm) {
  // the paper's arm at its start pose, gravity compensated, in free space; 1 mrad steps on both
  // joints through a 30 Hz, zeta 0.7 servo with 2 ms of dead time; the joints must follow
  // step(t - 2 ms) of the closed form. What is left is the discretization: the torque held over
  // each 1 ms period and Bullet's semi-implicit Euler step of 1 ms (x += h v_new moves the joint
  // one step early): the response runs about 1 ms ahead of the closed form, and rings a little
  // less. The same numbers come out of that discrete model alone, so the arm adds nothing.
  SimulationConfig config;
  Simulation sim(config, PlanarArmParams{});
  const JointVector q0 = sim.robot().inverse_kinematics(AxisVector(Eigen::Vector2d(0.5, -0.45)));
  sim.set_joint_state(q0, JointVector::Zero(2));
  const double bandwidth = 30.0, zeta = 0.7, dead_time = 0.002;
  PositionServo servo({bandwidth, zeta, dead_time}, 0.001, 2, planar_mass(PlanarArmParams{}));
  servo.reset(q0);
  const JointVector step = joints(0.001, -0.001);
  const double w = 2.0 * std::numbers::pi * bandwidth;
  double worst = 0.0, worst_early = 0.0, overshoot = 0.0, before = 0.0;
  for (int k = 0; k < 300; ++k) {
    const RobotState s = sim.state();
    const double t = k * 0.001;
    for (int j = 0; j < 2; ++j) {
      const double response = (s.q[j] - q0[j]) / step[j];
      worst = std::max(worst, std::abs(response - step_response(t - dead_time, w, zeta)));
      worst_early = std::max(worst_early, std::abs(response - step_response(t - dead_time + 0.001, w, zeta)));
      overshoot = std::max(overshoot, response - 1.0);
      if (k <= 2) before = std::max(before, std::abs(response));  // the dead time: nothing moves before 3 ms
    }
    sim.advance(servo.step(q0 + step, JointVector::Zero(2), s.q, s.dq));
  }
  // measured: 0.0710 of the step against the closed form, 0.0258 against it 1 ms earlier; overshoot
  // 2.76 % (the closed form's exp(-pi zeta / sqrt(1 - zeta^2)) = 4.60 %)
  EXPECT_LT(before, 1e-9);
  EXPECT_LT(worst, 0.075);
  EXPECT_LT(worst_early, 0.03);
  EXPECT_GT(overshoot, 0.025);
  EXPECT_LT(overshoot, 0.03);
}

}  // namespace
}  // namespace mvdc::sim
