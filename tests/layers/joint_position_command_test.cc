// joint_position_command: the damped-least-squares step in closed form on a known Jacobian, the
// convergence of the integrated command, the joint position and speed limits, the checks at reset,
// and the controller's handling of a position graph (sizes, holds, faults, the torque graph's
// outputs left as they were).
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "layers/joint_position_command.h"
#include "layers/target.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

// target -> command on axes [x, z]; `extra` adds keys to the command node.
std::shared_ptr<const Graph> position_graph(const std::string& extra, const char* target = "[0.6, -0.7]") {
  return test::graph_from(std::string(R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: )") + target +
                          R"(
  command:
    type: joint_position_command
    reference: target
)" + extra);
}

// A 3-joint robot at tool (0.5, -0.5) with J = [[1, 0, 1], [0, 2, 0]], q = (0.1, 0.2, 0.3).
RobotState three_joint_robot() {
  RobotState r = test::fake_robot(test::vec({0.5, -0.5}), 3);
  r.J << 1.0, 0.0, 1.0, 0.0, 2.0, 0.0;
  r.q << 0.1, 0.2, 0.3;
  return r;
}

TEST(JointPositionCommand, OneStepIsTheDampedLeastSquaresStepInClosedForm) {
  // k = 10 1/s, lambda = 0.1 m: v = k (x_ref - x) = (1, -2) m/s; J J^T + lambda^2 I = diag(2.01, 4.01),
  // so dq = J^T (v_x / 2.01, v_z / 4.01) = (1/2.01, -4/4.01, 1/2.01) rad/s and q_cmd = q + 1 ms dq.
  Controller controller(position_graph("    gain: 10\n    dls_damping: 0.1\n"), 3);
  const RobotState robot = three_joint_robot();
  controller.reset(robot);
  EXPECT_TRUE(test::bitwise_equal(controller.state().output.joint_position, robot.q)) << "reset: at the robot";
  const ControlOutput& out = controller.step(robot, SensorSignals(2), 0.001);
  ASSERT_TRUE(out.ok());
  ASSERT_TRUE(out.position_command());
  const double dq[3] = {1.0 / 2.01, -4.0 / 4.01, 1.0 / 2.01};
  for (int j = 0; j < 3; ++j) {
    EXPECT_NEAR(out.joint_velocity[j], dq[j], 1e-15) << j;
    EXPECT_NEAR(out.joint_position[j], robot.q[j] + 0.001 * dq[j], 1e-15) << j;
  }
  EXPECT_EQ(out.torque, JointVector::Zero(3)) << "a position command sends no torque";
  EXPECT_EQ(out.task_force, AxisVector::Zero(2));
  EXPECT_EQ(out.limits, kLimitNone);
}

TEST(JointPositionCommand, TheIntegratedCommandConvergesGeometricallyWhileTheRobotStandsStill) {
  // lambda = 0, J square (2 x 2, invertible): the command's own tool estimate x_c = x + J (q_c - q)
  // obeys e(n+1) = (1 - k dt) e(n) whatever the servo does, so after n steps
  // q_c = q + (1 - (1 - k dt)^n) J^-1 (x_ref - x).
  Controller controller(position_graph("    gain: 50\n    dls_damping: 0\n"), 2);
  RobotState robot = test::fake_robot(test::vec({0.5, -0.5}), 2);
  robot.J << 0.5, -0.2, 0.3, 0.8;
  robot.q << 0.4, -0.9;
  controller.reset(robot);
  const int n = 40;
  for (int k = 0; k < n; ++k) ASSERT_TRUE(controller.step(robot, SensorSignals(2), 0.001).ok());
  const Eigen::Matrix2d J = robot.J.topLeftCorner(2, 2);
  const Eigen::Vector2d e0(0.6 - 0.5, -0.7 + 0.5);
  const Eigen::Vector2d expected = robot.q.head(2) + (1.0 - std::pow(1.0 - 0.05, n)) * J.inverse() * e0;
  const ControlOutput& out = controller.state().output;
  EXPECT_NEAR(out.joint_position[0], expected[0], 1e-13);
  EXPECT_NEAR(out.joint_position[1], expected[1], 1e-13);
  // the last velocity command: the last increment over dt, k (1 - k dt)^(n-1) J^-1 e0
  const Eigen::Vector2d velocity = 50.0 * std::pow(0.95, n - 1) * J.inverse() * e0;
  EXPECT_NEAR(out.joint_velocity[0], velocity[0], 1e-12);
  EXPECT_NEAR(out.joint_velocity[1], velocity[1], 1e-12);
}

TEST(JointPositionCommand, WithoutAGainAReferenceAtRestCommandsNothing) {
  // k = 0: only x_ref' drives the command (the target is 0.2 m away but at rest)
  Controller controller(position_graph("    gain: 0\n    dls_damping: 0\n"), 2);
  const RobotState robot = test::fake_robot(test::vec({0.5, -0.5}), 2);
  controller.reset(robot);
  const ControlOutput& out = controller.step(robot, SensorSignals(2), 0.001);
  EXPECT_EQ(out.joint_velocity, JointVector::Zero(2));
  EXPECT_EQ(out.joint_position, robot.q);
}

TEST(JointPositionCommand, AJointLimitClampsTheCommandAndZeroesItsVelocity) {
  // J = I, k = 100: the command moves joint 1 toward +0.1 and joint 2 toward -0.2; joint 1's upper
  // limit 0.03 stops it there exactly, joint 2 is free
  Controller controller(
      position_graph("    gain: 100\n    dls_damping: 0\n    joint_lower: [-1, -1]\n    joint_upper: [0.03, 1]\n",
                     "[0.6, -0.7]"),
      2);
  const RobotState robot = test::fake_robot(test::vec({0.5, -0.5}), 2);
  controller.reset(robot);
  bool limited = false;
  int first_limited = -1;
  for (int k = 0; k < 200; ++k) {
    const ControlOutput& out = controller.step(robot, SensorSignals(2), 0.001);
    ASSERT_TRUE(out.ok());
    if ((out.limits & kLimitJointPosition) && first_limited < 0) first_limited = k;
    limited = limited || (out.limits & kLimitJointPosition);
    EXPECT_LE(out.joint_position[0], 0.03);
  }
  const ControlOutput& out = controller.state().output;
  EXPECT_TRUE(limited);
  EXPECT_EQ(out.limits, kLimitJointPosition) << "still pressing on the limit";
  EXPECT_EQ(out.joint_position[0], 0.03);
  EXPECT_EQ(out.joint_velocity[0], 0.0);
  // joint 2 converged freely: -0.2 (1 - 0.9^200)
  EXPECT_NEAR(out.joint_position[1], -0.2 * (1.0 - std::pow(0.9, 200)), 1e-12);
  // joint 1 would pass 0.03 when 0.1 (1 - 0.9^(n+1)) > 0.03: n + 1 = 4 (0.0271 after 3, 0.0344 after 4)
  EXPECT_EQ(first_limited, 3);
}

TEST(JointPositionCommand, TheSpeedLimitScalesTheWholeVelocityKeepingItsDirection) {
  // J = I, k = 100, lambda = 0: the unlimited first step is dq = (10, -20) rad/s; max 5 rad/s scales
  // it by 1/4 to (2.5, -5)
  Controller controller(position_graph("    gain: 100\n    dls_damping: 0\n    max_joint_speed: 5\n"), 2);
  const RobotState robot = test::fake_robot(test::vec({0.5, -0.5}), 2);
  controller.reset(robot);
  const ControlOutput& out = controller.step(robot, SensorSignals(2), 0.001);
  EXPECT_EQ(out.limits, kLimitJointSpeed);
  EXPECT_NEAR(out.joint_velocity[0], 2.5, 1e-12);
  EXPECT_NEAR(out.joint_velocity[1], -5.0, 1e-12);
  EXPECT_NEAR(out.joint_position[1], -0.005, 1e-15);
  // per joint: joint 1 at most 1 rad/s gives the scale 1/10
  Controller per_joint(position_graph("    gain: 100\n    dls_damping: 0\n    max_joint_speed: [1, 100]\n"), 2);
  per_joint.reset(robot);
  const ControlOutput& o2 = per_joint.step(robot, SensorSignals(2), 0.001);
  EXPECT_NEAR(o2.joint_velocity[0], 1.0, 1e-12);
  EXPECT_NEAR(o2.joint_velocity[1], -2.0, 1e-12);
}

TEST(JointPositionCommand, ResetChecksTheListsAgainstTheRobot) {
  const RobotState robot = test::fake_robot(test::vec({0.5, -0.5}), 3);
  Controller lists(position_graph("    joint_lower: [-1, -1]\n    joint_upper: [1, 1]\n"), 3);
  try {
    lists.reset(robot);
    FAIL() << "expected a throw";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "<test>:11:18: error: nodes.command.joint_lower: 2 values for a robot with 3 joints (give one per joint)");
  }
  Controller speed(position_graph("    max_joint_speed: [1, 2]\n"), 3);
  try {
    speed.reset(robot);
    FAIL() << "expected a throw";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "<test>:11:22: error: nodes.command.max_joint_speed: 2 values for a robot with 3 joints (give one per "
                 "joint, or one for all)");
  }
  Controller outside(position_graph("    joint_lower: [-1, 0.1, -1]\n    joint_upper: [1, 1, 1]\n"), 3);
  try {
    outside.reset(robot);
    FAIL() << "expected a throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the joint_position_command node starts with joint 2 at 0, outside its limits [0.1, 1]");
  }
}

// refused when the graph is built (mvdc validate), before any Controller
TEST(JointPositionCommand, APositionCommandMustBeTheOnlyCommandNode) {
  try {
    position_graph("  impedance:\n    type: impedance\n    reference: target\n    stiffness: 100\n");
    FAIL() << "expected a throw";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "<test>:9:5: error: nodes.command: commands joint positions: it must be the graph's only command "
                 "node, the graph has 2");
  }
}

TEST(JointPositionCommand, ABadRobotStateHoldsTheLastCommandAtRest) {
  Controller controller(position_graph("    gain: 100\n"), 2);
  const RobotState robot = test::fake_robot(test::vec({0.5, -0.5}), 2);
  controller.reset(robot);
  for (int k = 0; k < 5; ++k) controller.step(robot, SensorSignals(2), 0.001);
  const JointVector last = controller.state().output.joint_position;
  ASSERT_NE(controller.state().output.joint_velocity, JointVector::Zero(2));
  RobotState bad = robot;
  bad.q[0] = std::numeric_limits<double>::quiet_NaN();
  const ControlOutput& out = controller.step(bad, SensorSignals(2), 0.001);
  EXPECT_EQ(out.faults, kFaultBadRobotState);
  EXPECT_TRUE(test::bitwise_equal(out.joint_position, last));
  EXPECT_EQ(out.joint_velocity, JointVector::Zero(2));
}

TEST(JointPositionCommand, ABadForceHoldsTheVirtualObjectsAndTheCommandFollowsTheReferenceAtRest) {
  // a virtual object between: with a NaN force it holds; the command still converges onto it
  auto graph = test::graph_from(R"(
axes: [x, z]
control_period: 0.001
nodes:
  target: {type: target, position: [0.6, -0.5]}
  vd:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping_ratio: 1
    virtual_forces: [{type: delayed_external_force}]
  command: {type: joint_position_command, reference: vd, gain: 100, dls_damping: 0}
)");
  Controller controller(graph, 2);
  const RobotState robot = test::fake_robot(test::vec({0.5, -0.5}), 2);
  controller.reset(robot);
  for (int k = 0; k < 10; ++k) controller.step(robot, SensorSignals(2), 0.001);
  const NodeMotion held = controller.motion(1);
  ASSERT_GT(held.dx[0], 0.0);
  SensorSignals nan(2);
  nan.force[0] = std::numeric_limits<double>::quiet_NaN();
  const JointVector before = controller.state().output.joint_position;
  const ControlOutput& out = controller.step(robot, nan, 0.001);
  EXPECT_EQ(out.faults, kFaultBadForceSignal);
  // v = 0 + k (x_vd - x_c) with x_c = x + (q_c - q) (J = I, q = 0): no reference velocity
  const double expected = 100.0 * (held.x[0] - (0.5 + before[0]));
  EXPECT_NEAR(out.joint_velocity[0], expected, 1e-12);
}

// A command node that returns NaN from its third call on (a broken plugin), or throws.
class BrokenCommand final : public Node {
 public:
  explicit BrokenCommand(bool throws) : throws_(throws) {}
  std::size_t state_size() const override { return 1; }
  void reset(const ResetContext&, NodeMotion& self, std::span<double> state) const override {
    state[0] = 0.0;
    self.x.setZero();
  }
  bool commands_joint_positions() const override { return true; }
  unsigned joint_command(const CommandContext&, std::span<double> state, JointVector& position,
                         JointVector& velocity) const override {
    state[0] += 1.0;
    if (state[0] >= 3.0) {
      if (throws_) throw std::runtime_error("broken");
      position.setConstant(std::numeric_limits<double>::quiet_NaN());
      return kNodeLimitNone;
    }
    position.setConstant(state[0]);
    velocity.setConstant(1.0);
    return kNodeLimitNone;
  }

 private:
  bool throws_;
};

std::shared_ptr<const Graph> broken_graph(bool throws) {
  Registry registry;
  registry.add_node_type(target_type());
  NodeType t;
  t.name = "broken";
  t.summary = "test";
  t.role = NodeRole::kCommand;
  t.make = [throws](const BuildContext&) -> std::unique_ptr<Node> { return std::make_unique<BrokenCommand>(throws); };
  registry.add_node_type(t);
  return load_graph_string(R"(
axes: [x]
nodes:
  target: {type: target, position: [0]}
  command: {type: broken, reference: target}
)",
                           registry, "<test>");
}

TEST(JointPositionCommand, ANonFiniteOrThrowingCommandHoldsTheLastJointPositionAtRest) {
  for (bool throws : {false, true}) {
    Controller controller(broken_graph(throws), 2);
    controller.reset(test::fake_robot(test::vec({0.0}), 2));
    const RobotState robot = test::fake_robot(test::vec({0.0}), 2);
    controller.step(robot, SensorSignals(1), 0.001);
    const ControlOutput& second = controller.step(robot, SensorSignals(1), 0.001);
    ASSERT_TRUE(second.ok());
    EXPECT_EQ(second.joint_position, JointVector::Constant(2, 2.0));
    const ControlOutput& out = controller.step(robot, SensorSignals(1), 0.001);
    EXPECT_EQ(out.faults, throws ? kFaultPluginError : kFaultNonFiniteCommand) << throws;
    EXPECT_EQ(out.joint_position, JointVector::Constant(2, 2.0)) << throws;
    EXPECT_EQ(out.joint_velocity, JointVector::Zero(2)) << throws;
  }
}

TEST(JointPositionCommand, ATorqueGraphKeepsTheJointCommandsEmptyAndItsTorqueInClosedForm) {
  // the impedance's output is what it was: tau = J^T F with F = -K (x - x_ref), no position command
  Controller controller(test::graph_from(test::kMvdfcGraph), 2);
  const RobotState robot = test::mvdfc_start_robot();
  controller.reset(robot);
  EXPECT_FALSE(controller.state().output.position_command());
  const ControlOutput& out = controller.step(robot, SensorSignals(2), 0.001);
  EXPECT_EQ(out.joint_position.size(), 0);
  EXPECT_EQ(out.joint_velocity.size(), 0);
  const NodeMotion& admittance = controller.motion(2);
  const double fz = -5000.0 * (robot.x[1] - admittance.x[1]) - 2.0 * std::sqrt(5000.0) * (0.0 - admittance.dx[1]);
  EXPECT_DOUBLE_EQ(out.task_force[1], fz);
  EXPECT_DOUBLE_EQ(out.torque[1], fz);
}

}  // namespace
}  // namespace mvdc
