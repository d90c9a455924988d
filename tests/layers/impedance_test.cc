// `impedance` (paper eq 2): F = -D (x' - x_ref') - K (x - x_ref), tau = J^T F, plus the null-space
// posture and the orientation hold of layers/impedance.h; and `target`, which holds X0.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Geometry>
#include <Eigen/QR>

#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::vec;

// All values dyadic (exact in binary), so every product and sum below is exact in double and the
// comparison can be bitwise whatever order the implementation evaluates in.
TEST(Impedance, TaskForceAndTorqueAreExactAgainstAFixedTarget) {
  auto graph = graph_from(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.25]
  imp:
    type: impedance
    reference: target
    stiffness: [[4096, 512], [512, 2048]]
    damping: [64, 32]
)");
  Controller controller(graph, 3);
  RobotState robot = fake_robot(vec({0.5, -0.25}), 3);
  robot.J << 1.0, 0.5, 0.25, -0.5, 2.0, 1.0;
  controller.reset(robot);
  robot.x = vec({0.625, -0.3125});
  robot.dx = vec({0.5, -0.25});
  const ControlOutput& out = controller.step(robot, test::sensors_with_force(vec({0, 0})), 0.001);
  ASSERT_TRUE(out.ok());
  Eigen::Matrix2d k, d;
  k << 4096, 512, 512, 2048;
  d << 64, 0, 0, 32;
  const Eigen::Vector2d dx(0.5, -0.25), ex(0.125, -0.0625);
  const Eigen::Vector2d f = -d * dx - k * ex;  // (-32 - 512 + 32, 8 - 64 + 128) = (-512, 72)
  EXPECT_EQ(out.task_force[0], f[0]);
  EXPECT_EQ(out.task_force[1], f[1]);
  EXPECT_EQ(f[0], -512.0);
  EXPECT_EQ(f[1], 72.0);
  Eigen::Matrix<double, 2, 3> j;
  j << 1.0, 0.5, 0.25, -0.5, 2.0, 1.0;
  const Eigen::Vector3d tau = j.transpose() * f;
  ASSERT_EQ(out.torque.size(), 3);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(out.torque[i], tau[i]) << "joint " << i;
}

// Against a moving reference (a virtual object driven by a force): the damping acts on the
// velocity relative to the reference's.
TEST(Impedance, FollowsAMovingReference) {
  auto graph = graph_from(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0, 0]
  vd:
    type: virtual_dynamics
    reference: target
    stiffness: 100
    damping_ratio: 0.3
    virtual_forces:
      - type: delayed_external_force
  imp:
    type: impedance
    reference: vd
    stiffness: [3000, 2000]
    damping: [[50, 10], [10, 40]]
)");
  Controller controller(graph, 2);
  RobotState robot = fake_robot(vec({0.0, 0.0}), 2);
  controller.reset(robot);
  robot.x = vec({0.01, -0.02});
  robot.dx = vec({0.3, 0.1});
  Eigen::Matrix2d k, d;
  k << 3000, 0, 0, 2000;
  d << 50, 10, 10, 40;
  const int vd = test::node_index(*graph, "vd");
  for (int s = 0; s < 50; ++s) {
    const ControlOutput& out = controller.step(robot, test::sensors_with_force(vec({5, -3})), 0.001);
    const NodeMotion& ref = controller.motion(vd);
    ASSERT_GT(ref.dx.norm(), 0.0);
    const Eigen::Vector2d f = -d * (Eigen::Vector2d(robot.dx[0], robot.dx[1]) - Eigen::Vector2d(ref.dx[0], ref.dx[1])) -
                              k * (Eigen::Vector2d(robot.x[0], robot.x[1]) - Eigen::Vector2d(ref.x[0], ref.x[1]));
    EXPECT_NEAR(out.task_force[0], f[0], 1e-12 * f.norm());
    EXPECT_NEAR(out.task_force[1], f[1], 1e-12 * f.norm());
    // J = I: torque = task force
    EXPECT_EQ(out.torque[0], out.task_force[0]);
    EXPECT_EQ(out.torque[1], out.task_force[1]);
  }
}

// Redundant planar 3-joint arm (task x, z; J is 2x3). The posture term is N^T (-K_q (q - q0) - D_q q')
// with N = I - J^+ J: it must not produce any task force. The task force a joint torque tau_ns
// produces (identity joint inertia) is (J J^T)^-1 J tau_ns; with the damped pseudo-inverse
// (lambda = 1e-6) it is lambda^2 (J J^T + lambda^2)^-1 J p ~ 1e-12 |p|: bound 1e-6.
TEST(Impedance, NullSpacePostureDoesNotChangeTheTaskForce) {
  const char* yaml = R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.4]
  imp:
    type: impedance
    reference: target
    stiffness: 2000
    damping: 80
    posture_stiffness: 10
    posture_damping: 1
)";
  const char* yaml_no_posture = R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.4]
  imp:
    type: impedance
    reference: target
    stiffness: 2000
    damping: 80
)";
  // planar 3R, links 0.4, 0.3, 0.2, angles from the x axis in the x-z plane
  auto jacobian = [](const Eigen::Vector3d& q) {
    const double l[3] = {0.4, 0.3, 0.2};
    Eigen::Matrix<double, 2, 3> j = Eigen::Matrix<double, 2, 3>::Zero();
    for (int c = 0; c < 3; ++c) {
      double angle = 0.0;
      for (int i = 0; i < 3; ++i) {
        angle += q[i];
        if (i >= c) {
          j(0, c) += -l[i] * std::sin(angle);
          j(1, c) += l[i] * std::cos(angle);
        }
      }
    }
    return j;
  };
  const Eigen::Vector3d q0(0.1, 0.2, 0.3), q(0.3, -0.1, 0.5), dq(0.2, 0.1, -0.3);
  RobotState robot = fake_robot(vec({0.5, -0.4}), 3);
  robot.q << q0[0], q0[1], q0[2];
  robot.J = jacobian(q0);
  Controller controller(graph_from(yaml), 3), plain(graph_from(yaml_no_posture), 3);
  controller.reset(robot);
  plain.reset(robot);
  robot.q << q[0], q[1], q[2];
  robot.dq << dq[0], dq[1], dq[2];
  robot.J = jacobian(q);
  robot.x = vec({0.52, -0.41});
  robot.dx = vec({0.1, -0.05});
  const SensorSignals sensors = test::sensors_with_force(vec({0, 0}));
  const ControlOutput out = controller.step(robot, sensors, 0.001);
  const ControlOutput ref = plain.step(robot, sensors, 0.001);
  ASSERT_TRUE(out.ok());
  // the task force is the same, and without posture gains tau = J^T F exactly
  EXPECT_EQ(out.task_force[0], ref.task_force[0]);
  EXPECT_EQ(out.task_force[1], ref.task_force[1]);
  const Eigen::Matrix<double, 2, 3> j = jacobian(q);
  const Eigen::Vector2d f(ref.task_force[0], ref.task_force[1]);
  const Eigen::Vector3d jtf = j.transpose() * f;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(ref.torque[i], jtf[i], 1e-13 * jtf.norm());
  // the null-space part
  const Eigen::Vector3d tau(out.torque[0], out.torque[1], out.torque[2]);
  const Eigen::Vector3d tau_ns = tau - Eigen::Vector3d(ref.torque[0], ref.torque[1], ref.torque[2]);
  const Eigen::Vector3d posture = -10.0 * (q - q0) - 1.0 * dq;
  EXPECT_GT(tau_ns.norm(), 0.1 * posture.norm()) << "the posture term should act";
  const Eigen::Vector2d task_from_ns = (j * j.transpose()).inverse() * (j * tau_ns);
  EXPECT_LT(task_from_ns.norm(), 1e-6);
  // and it is N^T posture with N = I - J^+ J (undamped pseudo-inverse: differs by O(lambda^2))
  const Eigen::Matrix<double, 3, 2> pinv = j.completeOrthogonalDecomposition().pseudoInverse();
  const Eigen::Vector3d expected = (Eigen::Matrix3d::Identity() - pinv * j).transpose() * posture;
  EXPECT_LT((tau_ns - expected).norm(), 1e-9 * posture.norm());
}

// Orientation hold on a spatial task (x, y, z) with 4 joints: torque = J^T F + J_w^T (-K_o e_o - D_o w),
// e_o = 2 vec(q q0^-1); for a rotation by theta about n, e_o = 2 sin(theta/2) n (~ theta n).
TEST(Impedance, OrientationHoldTorqueForASmallRotation) {
  auto graph = graph_from(R"(
axes: [x, y, z]
nodes:
  target:
    type: target
    position: [0.4, 0.1, 0.3]
  imp:
    type: impedance
    reference: target
    stiffness: 1000
    damping: 40
    orientation_stiffness: 50
    orientation_damping: 2
)");
  RobotState robot = fake_robot(vec({0.4, 0.1, 0.3}), 4);
  robot.J << 0.1, 0.2, -0.3, 0.4, 0.5, -0.1, 0.2, 0.3, -0.2, 0.6, 0.1, 0.05;
  robot.J_angular << 0.0, 1.0, 0.2, -0.3, 1.0, 0.0, 0.5, 0.1, 0.3, -0.2, 1.0, 0.4;
  robot.has_orientation = true;
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
  robot.orientation = q0;
  Controller controller(graph, 4);
  controller.reset(robot);

  const double theta = 0.01;
  const Eigen::Vector3d n = Eigen::Vector3d(-1, 0.5, 2).normalized();
  robot.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(theta, n)) * q0;
  robot.angular_velocity = Eigen::Vector3d(0.1, -0.2, 0.3);
  robot.x = vec({0.41, 0.1, 0.29});
  const ControlOutput& out = controller.step(robot, test::sensors_with_force(vec({0, 0, 0})), 0.001);
  ASSERT_TRUE(out.ok());
  const Eigen::Vector3d f = -1000.0 * Eigen::Vector3d(0.01, 0.0, -0.01);
  const Eigen::Vector3d e_o = 2.0 * std::sin(theta / 2.0) * n;
  EXPECT_LT((e_o - theta * n).norm(), theta * theta * theta / 24.0 + 1e-15);
  const Eigen::Vector3d moment = -50.0 * e_o - 2.0 * robot.angular_velocity;
  const Eigen::Matrix<double, 3, 4> j = robot.J, jw = robot.J_angular;
  const Eigen::Vector4d expected = j.transpose() * f + jw.transpose() * moment;
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(out.torque[i], expected[i], 1e-12 * expected.norm()) << "joint " << i;
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(out.task_force[i], f[i], 1e-12);
}

TEST(Impedance, ResetThrowsWhenOrientationIsHeldButTheRobotHasNone) {
  auto graph = graph_from(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0, 0]
  imp:
    type: impedance
    reference: target
    stiffness: 1000
    orientation_stiffness: 10
)");
  Controller controller(graph, 2);
  RobotState robot = fake_robot(vec({0, 0}));
  try {
    controller.reset(robot);
    FAIL() << "reset should throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the impedance node holds the orientation, but the robot state has no orientation");
  }
  robot.has_orientation = true;
  EXPECT_NO_THROW(controller.reset(robot));
}

// `target` holds X0 whatever the robot and the forces do.
TEST(Target, HoldsX0) {
  auto graph = graph_from(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  vd:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    virtual_forces:
      - type: delayed_external_force
  imp:
    type: impedance
    reference: vd
    stiffness: 5000
)");
  Controller controller(graph, 2);
  RobotState robot = fake_robot(vec({0.1, 0.2}));
  controller.reset(robot);
  const int target = test::node_index(*graph, "target");
  for (int s = 0; s < 200; ++s) {
    robot.x = vec({0.1 + 0.001 * s, 0.2 - 0.002 * s});
    robot.dx = vec({1.0, -2.0});
    controller.step(robot, test::sensors_with_force(vec({10.0 * std::sin(s), 5.0})), 0.001);
    const NodeMotion& m = controller.motion(target);
    EXPECT_EQ(m.x[0], 0.5);
    EXPECT_EQ(m.x[1], -0.505);
    EXPECT_EQ(m.dx.norm(), 0.0);
    EXPECT_EQ(m.ddx.norm(), 0.0);
  }
  EXPECT_GT((controller.motion(test::node_index(*graph, "vd")).x - vec({0.5, -0.505})).norm(), 1e-3);
}

}  // namespace
}  // namespace mvdc
