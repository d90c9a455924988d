// Singularity robustness (framework/singularity.h, framework/singularity_guard.h): the damped
// inverse of the task inertia against closed forms, the manipulability of the 2-link arm's Jacobian
// against l1 l2 |sin q2|, and kFaultSingularPose in Controller::step: the trip, the latch, the
// ramp at max_torque_rate, a position command held, reset, and bad values of the key.
#include <cmath>
#include <cstring>
#include <string>

#include <gtest/gtest.h>

#include "framework/singularity.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::graph_from;

TEST(DampedInverse, AboveTheThresholdItIsThePlainInverseBitForBit) {
  Eigen::Matrix2d a;
  a << 0.7, 0.2, 0.2, 0.3;  // eigenvalues 0.78 and 0.22 1/kg
  const Eigen::Matrix2d plain = a.inverse(), damped = damped_spd_inverse(a, kTaskInertiaThreshold);
  EXPECT_EQ(0, std::memcmp(plain.data(), damped.data(), sizeof(double) * 4));
  AxisMatrix b = AxisMatrix::Identity(3, 3) * 0.5;
  b(0, 2) = b(2, 0) = 0.1;
  const AxisMatrix plain3 = b.inverse(), damped3 = damped_spd_inverse(b, kTaskInertiaThreshold);
  for (int k = 0; k < 9; ++k) EXPECT_EQ(plain3.data()[k], damped3.data()[k]);
}

TEST(DampedInverse, ADiagonalNearSingularMatrixMatchesTheClosedForm) {
  // diag(2, s): 1/2 on the first axis; s / threshold^2 on the second below the threshold
  const double eps = 1e-3;
  for (double s : {9e-4, 5e-4, 1e-5, 0.0}) {
    Eigen::Matrix2d a = Eigen::Vector2d(2.0, s).asDiagonal();
    const Eigen::Matrix2d inv = damped_spd_inverse(a, eps);
    EXPECT_NEAR(inv(0, 0), 0.5, 1e-15) << s;
    EXPECT_NEAR(inv(1, 1), s / (eps * eps), 1e-9) << s;  // 900, 500, 10, 0 kg
    EXPECT_NEAR(inv(0, 1), 0.0, 1e-12) << s;
    EXPECT_LE(inv(1, 1), 1.0 / eps);
  }
  // continuous at the threshold: 1/s from above, s/eps^2 = 1/eps at s = eps
  Eigen::Matrix2d at = Eigen::Vector2d(2.0, eps).asDiagonal();
  EXPECT_NEAR(damped_spd_inverse(at, eps)(1, 1), 1000.0, 1e-9);
  at(1, 1) = eps * (1.0 - 1e-9);
  EXPECT_NEAR(damped_spd_inverse(at, eps)(1, 1), 1000.0, 1e-5);
}

TEST(DampedInverse, ARotatedNearSingularMatrixIsDampedAlongItsEigenvector) {
  // A = R diag(0.5, 2e-4) R^T, R a rotation by 30 deg: the inverse is R diag(2, 200) R^T
  const double c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
  Eigen::Matrix2d r;
  r << c, -s, s, c;
  const Eigen::Matrix2d a = r * Eigen::Vector2d(0.5, 2e-4).asDiagonal() * r.transpose();
  const Eigen::Matrix2d expected = r * Eigen::Vector2d(2.0, 200.0).asDiagonal() * r.transpose();
  const Eigen::Matrix2d inv = damped_spd_inverse(a, kTaskInertiaThreshold);
  EXPECT_LT((inv - expected).cwiseAbs().maxCoeff(), 1e-9) << inv;
  // the plain inverse would give 5000 kg along the weak direction
  EXPECT_NEAR((r.transpose() * a.inverse() * r)(1, 1), 5000.0, 1e-6);
}

TEST(Manipulability, TheTwoLinkArmsIsL1L2SinQ2) {
  const double l1 = 0.5, l2 = 0.5;
  for (double q2 : {1.2, 0.3, 0.05, 0.0, -0.4}) {
    const double q1 = -0.7, s1 = std::sin(q1), s12 = std::sin(q1 + q2), c1 = std::cos(q1), c12 = std::cos(q1 + q2);
    TaskJacobian j(2, 2);
    j << -l1 * s1 - l2 * s12, -l2 * s12, l1 * c1 + l2 * c12, l2 * c12;
    EXPECT_NEAR(manipulability(j), l1 * l2 * std::abs(std::sin(q2)), 1e-15) << q2;
  }
  // a redundant 1 x 3 Jacobian: sqrt(J J^T) = |J|
  TaskJacobian row(1, 3);
  row << 3.0, 4.0, 12.0;
  EXPECT_DOUBLE_EQ(manipulability(row), 13.0);
}

// one axis, one joint: w = |J|; the impedance pushes toward the target 1 cm away
std::string scalar_graph(const std::string& safety) {
  return R"(
axes: [x]
)" + safety +
         R"(
nodes:
  target:
    type: target
    position: [0.01]
  impedance:
    type: impedance
    reference: target
    stiffness: 1000
)";
}

RobotState with_jacobian(double j) {
  RobotState r = test::fake_robot(test::vec({0.0}));
  r.J(0, 0) = j;
  return r;
}

TEST(SingularPose, BelowTheLimitTheStepFaultsWithZeroTorqueUntilReset) {
  Controller c(graph_from(scalar_graph("safety: {min_manipulability: 0.1}")), 1);
  const SensorSignals none(1);
  c.reset(with_jacobian(1.0));
  EXPECT_EQ(c.manipulability(), 1.0);
  const ControlOutput& out = c.step(with_jacobian(0.5), none, 0.001);
  EXPECT_EQ(out.faults, kFaultNone);
  EXPECT_DOUBLE_EQ(out.torque[0], 0.5 * 10.0);  // J^T K e = 0.5 * 1000 * 0.01
  EXPECT_EQ(c.manipulability(), 0.5);
  c.step(with_jacobian(-0.099), none, 0.001);  // |J| = 0.099 < 0.1
  EXPECT_EQ(out.faults, static_cast<std::uint32_t>(kFaultSingularPose));
  EXPECT_EQ(out.torque[0], 0.0);
  EXPECT_EQ(out.task_force[0], 0.0);
  c.step(with_jacobian(1.0), none, 0.001);  // latched: a regular pose again changes nothing
  EXPECT_EQ(out.faults, static_cast<std::uint32_t>(kFaultSingularPose));
  EXPECT_EQ(out.torque[0], 0.0);
  c.reset(with_jacobian(1.0));
  c.step(with_jacobian(1.0), none, 0.001);
  EXPECT_EQ(out.faults, kFaultNone);
  EXPECT_DOUBLE_EQ(out.torque[0], 10.0);
}

TEST(SingularPose, WithoutTheLimitASingularPoseIsOnlyObserved) {
  Controller c(graph_from(scalar_graph("")), 1);
  const SensorSignals none(1);
  c.reset(with_jacobian(1.0));
  const ControlOutput& out = c.step(with_jacobian(0.0), none, 0.001);
  EXPECT_EQ(out.faults, kFaultNone);
  EXPECT_EQ(c.manipulability(), 0.0);
}

TEST(SingularPose, TheTorqueGoesToZeroAtTheTorqueRateLimit) {
  // 10 N*m commanded, then the trip: down by max_torque_rate * T = 2 N*m per step, 5 steps to zero
  Controller c(graph_from(scalar_graph("safety: {min_manipulability: 0.1, max_torque_rate: 2000}")), 1);
  const SensorSignals none(1);
  c.reset(with_jacobian(1.0));
  const ControlOutput& out = c.step(with_jacobian(1.0), none, 0.001);
  EXPECT_DOUBLE_EQ(out.torque[0], 2.0);  // the rate limit from 0 at reset
  for (int k = 0; k < 4; ++k) c.step(with_jacobian(1.0), none, 0.001);
  EXPECT_DOUBLE_EQ(out.torque[0], 10.0);
  for (double expected : {8.0, 6.0, 4.0, 2.0, 0.0, 0.0}) {
    c.step(with_jacobian(0.05), none, 0.001);
    EXPECT_EQ(out.faults, static_cast<std::uint32_t>(kFaultSingularPose));
    EXPECT_NEAR(out.torque[0], expected, 1e-12);
  }
}

TEST(SingularPose, APositionCommandHoldsTheJointsWhereItTripped) {
  Controller c(graph_from(R"(
axes: [x]
safety: {min_manipulability: 0.1}
nodes:
  target:
    type: target
    position: [0.01]
  command:
    type: joint_position_command
    reference: target
)"),
               1);
  const SensorSignals none(1);
  RobotState r = with_jacobian(1.0);
  c.reset(r);
  r.q[0] = 0.3;
  r.J(0, 0) = 0.01;
  const ControlOutput& out = c.step(r, none, 0.001);
  EXPECT_EQ(out.faults, static_cast<std::uint32_t>(kFaultSingularPose));
  EXPECT_EQ(out.joint_position[0], 0.3);
  EXPECT_EQ(out.joint_velocity[0], 0.0);
  r.q[0] = 0.4;
  c.step(r, none, 0.001);
  EXPECT_EQ(out.joint_position[0], 0.3);  // held where it tripped
}

TEST(SingularPose, ThePhaseSignalIsTheManipulability) {
  Controller c(graph_from(scalar_graph("") + R"(
phases:
  - name: work
    until: manipulability < 0.2
  - name: near_singular
)"),
               1);
  const SensorSignals none(1);
  c.reset(with_jacobian(1.0));
  c.step(with_jacobian(0.3), none, 0.001);
  EXPECT_EQ(c.phase(), 0);
  c.step(with_jacobian(0.15), none, 0.001);
  EXPECT_EQ(c.phase(), 1);
}

TEST(SingularPose, ANonPositiveLimitIsALocatedError) {
  for (const char* value : {"0", "-0.01", "nan"}) {
    try {
      graph_from(scalar_graph(std::string("safety: {min_manipulability: ") + value + "}"));
      ADD_FAILURE() << value;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find("<test>:3:"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("safety.min_manipulability"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace mvdc
