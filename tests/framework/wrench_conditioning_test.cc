// Wrist force/torque conditioning (`sensor:`, framework/wrench_conditioner.h) in the Controller,
// against closed forms: the tool's weight alone conditions to zero at any orientation; a contact
// force comes back in the world on the graph's axes (rotated sensor frame, either sign); a tare
// measures a constant bias while the virtual objects hold; the low-pass step response; the
// deadband; moments about the tool point; a robot state without orientation.
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/graph_keys.h"
#include "framework/graph_printer.h"
#include "framework/reference_doc.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::graph_from;
using test::vec;

constexpr double kDegree = std::numbers::pi / 180.0;
const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

// target -> admittance (the sensed force, no delay) -> impedance on `axes`, with `sensor` as the
// value of `sensor:` (a flow mapping or a block starting with a newline).
std::string sensor_graph(const std::string& axes, const std::string& position, const std::string& sensor,
                         const std::string& extra = "") {
  return "axes: " + axes + "\ncontrol_period: 0.001\n" + extra + "sensor: " + sensor + R"(
nodes:
  target:
    type: target
    position: )" + position +
         R"(
  admittance:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
)";
}

const char* kXyz = "[x, y, z]";
const char* kXyzPosition = "[0.4, 0.1, 0.3]";
const char* kSixAxes = "[x, y, z, rx, ry, rz]";
const char* kSixPosition = "[0.4, 0.1, 0.3, 0, 0, 0]";

// A robot at `x` with the tool orientation R_wt = `tool` (J = [I 0], J_angular = 0).
RobotState oriented_robot(const AxisVector& x, const Eigen::Quaterniond& tool, int joints = 7) {
  RobotState r = test::fake_robot(x, joints);
  r.has_orientation = true;
  r.orientation = tool;
  return r;
}

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw * kDegree, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch * kDegree, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll * kDegree, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

// Three tool orientations far from each other and from the identity.
std::vector<Eigen::Quaterniond> orientations() {
  return {Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized())),
          Eigen::Quaterniond(Eigen::AngleAxisd(2.9, Eigen::Vector3d(-1, 0.5, 0.2).normalized())),
          Eigen::Quaterniond(Eigen::AngleAxisd(-1.6, Eigen::Vector3d(0.3, -1, 0.1).normalized()))};
}

// The reading of a sensor (sensor frame, environment-on-tool sign) carrying a tool of mass `m` with
// its centre of mass `c`, at R_ws, touched by `force` (world) at `at` (sensor frame) plus a pure
// contact moment `moment` (world).
Wrench reading(const Eigen::Matrix3d& r_ws, double m, const Eigen::Vector3d& c, const Eigen::Vector3d& force,
               const Eigen::Vector3d& at, const Eigen::Vector3d& moment = Eigen::Vector3d::Zero()) {
  const Eigen::Vector3d weight = m * (r_ws.transpose() * kGravity);
  const Eigen::Vector3d contact = r_ws.transpose() * force;
  Wrench w;
  w.head<3>() = weight + contact;
  w.tail<3>() = c.cross(weight) + at.cross(contact) + r_ws.transpose() * moment;
  return w;
}

double max_abs(const AxisVector& v) { return v.size() ? v.cwiseAbs().maxCoeff() : 0.0; }

TEST(WrenchConditioning, TheToolsWeightAloneConditionsToZeroAtEveryOrientation) {
  auto graph = graph_from(sensor_graph(kSixAxes, kSixPosition, R"(
  frame: {rpy: [180, 0, 30]}
  tool: {mass: 0.5, center_of_mass: [0.01, -0.02, 0.05]})"));
  ASSERT_TRUE(graph->has_sensor());
  const Eigen::Matrix3d r_ts = rpy(180, 0, 30);
  const Eigen::Vector3d com(0.01, -0.02, 0.05);
  Controller c(graph, 7);
  for (const Eigen::Quaterniond& q : orientations()) {
    const RobotState robot = oriented_robot(test::vec({0.4, 0.1, 0.3, 0, 0, 0}), q);
    c.reset(robot);
    SensorSignals s(6);
    s.wrench = reading(q.toRotationMatrix() * r_ts, 0.5, com, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero());
    // the weight alone is several N and 0.1 N*m: uncompensated it would not be near zero
    ASSERT_GT(s.wrench.head<3>().norm(), 4.9);
    const ControlOutput& out = c.step(robot, s, 0.001);
    EXPECT_EQ(out.faults, kFaultNone);
    ASSERT_EQ(c.force().size(), 6);
    EXPECT_LE(max_abs(c.force().head(3)), 1e-12) << c.force().transpose();  // N
    EXPECT_LE(max_abs(c.force().tail(3)), 1e-12) << c.force().transpose();  // N*m
  }
}

// A contact force F_world on the tool point, at three orientations, comes back as F_world on the
// graph's axes: [x, y, z] and [x, z]; the sensor frame rotated in the tool (both forms); the sensor
// reporting the force of the tool on the environment (its reading negated).
TEST(WrenchConditioning, AContactForceComesBackInTheWorldOnTheGraphsAxes) {
  const Eigen::Vector3d f_world(3.0, -2.0, 10.0);
  const Eigen::Vector3d com(0.0, 0.01, 0.04), at(0.0, 0.0, 0.12);
  struct Setup {
    std::string frame;  // sensor.frame value
    Eigen::Matrix3d r_ts;
    std::string sign;
  };
  const std::vector<Setup> setups{
      {"{rpy: [180, 0, 0]}", rpy(180, 0, 0), "environment_on_tool"},
      {"{rotation_axis: [1, 1, 0], rotation_angle: 30}",
       Eigen::AngleAxisd(30 * kDegree, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix(),
       "tool_on_environment"},
  };
  for (const Setup& setup : setups) {
    const std::string sensor = "\n  sign: " + setup.sign + "\n  frame: " + setup.frame +
                               "\n  tool: {mass: 0.8, center_of_mass: [0, 0.01, 0.04]}";
    const double sign = setup.sign == "tool_on_environment" ? -1.0 : 1.0;
    auto xyz = graph_from(sensor_graph(kXyz, kXyzPosition, sensor));
    auto xz = graph_from(sensor_graph("[x, z]", "[0.4, 0.3]", sensor));
    Controller c3(xyz, 7), c2(xz, 7);
    for (const Eigen::Quaterniond& q : orientations()) {
      const Eigen::Matrix3d r_ws = q.toRotationMatrix() * setup.r_ts;
      SensorSignals s3(3), s2(2);
      s3.wrench = sign * reading(r_ws, 0.8, com, f_world, at);
      s2.wrench = s3.wrench;
      const RobotState r3 = oriented_robot(vec({0.4, 0.1, 0.3}), q), r2 = oriented_robot(vec({0.4, 0.3}), q);
      c3.reset(r3);
      c2.reset(r2);
      EXPECT_EQ(c3.step(r3, s3, 0.001).faults, kFaultNone);
      EXPECT_EQ(c2.step(r2, s2, 0.001).faults, kFaultNone);
      EXPECT_LE(max_abs(c3.force() - vec({3.0, -2.0, 10.0})), 1e-12) << setup.frame << ": " << c3.force().transpose();
      EXPECT_LE(max_abs(c2.force() - vec({3.0, 10.0})), 1e-12) << setup.frame << ": " << c2.force().transpose();
      // what the virtual force saw: the same force on the admittance's axes
      EXPECT_LE(max_abs(test::force_value(c3, "admittance") - vec({3.0, -2.0, 10.0})), 1e-12);
    }
  }
}

// Moments about tool_point r: M_tp = M_s - r x F (sensor frame), then rotated to the world.
TEST(WrenchConditioning, MomentsAreTakenAboutTheToolPoint) {
  auto graph = graph_from(sensor_graph(kSixAxes, kSixPosition, R"(
  frame: {rpy: [0, 90, 0]}
  tool_point: [0.02, -0.01, 0.15])"));
  const Eigen::Matrix3d r_ts = rpy(0, 90, 0);
  const Eigen::Vector3d r(0.02, -0.01, 0.15);
  Controller c(graph, 7);
  for (const Eigen::Quaterniond& q : orientations()) {
    const Eigen::Matrix3d r_ws = q.toRotationMatrix() * r_ts;
    const RobotState robot = oriented_robot(vec({0.4, 0.1, 0.3, 0, 0, 0}), q);
    c.reset(robot);
    SensorSignals s(6);
    // a force of (1, 4, -6) N (world) at the tool point and a contact moment (0.3, -0.2, 0.5) N*m
    const Eigen::Vector3d f(1.0, 4.0, -6.0), m(0.3, -0.2, 0.5);
    s.wrench = reading(r_ws, 0.0, Eigen::Vector3d::Zero(), f, r, m);
    EXPECT_EQ(c.step(robot, s, 0.001).faults, kFaultNone);
    EXPECT_LE(max_abs(c.force() - vec({1.0, 4.0, -6.0, 0.3, -0.2, 0.5})), 1e-12) << c.force().transpose();
    // the formula itself, on an arbitrary reading
    Wrench any;
    any << 0.5, -1.5, 2.0, 0.07, 0.11, -0.03;
    s.wrench = any;
    c.step(robot, s, 0.001);
    const Eigen::Vector3d m_tp = any.tail<3>() - r.cross(Eigen::Vector3d(any.head<3>()));
    EXPECT_LE((c.force().tail(3) - r_ws * m_tp).cwiseAbs().maxCoeff(), 1e-12);
    EXPECT_LE((c.force().head(3) - r_ws * any.head<3>()).cwiseAbs().maxCoeff(), 1e-12);
  }
  // a graph on [x, rz] takes the force's x and the moment's z
  auto x_rz = graph_from(sensor_graph("[x, rz]", "[0.4, 0]", "{tool_point: [0.02, -0.01, 0.15]}"));
  Controller c2(x_rz, 7);
  const RobotState robot = oriented_robot(vec({0.4, 0.0}), Eigen::Quaterniond::Identity());
  c2.reset(robot);
  SensorSignals s(2);
  s.wrench << 2.0, 3.0, 0.0, 0.0, 0.0, 0.1;
  c2.step(robot, s, 0.001);
  // M_z = 0.1 - (r x F)_z = 0.1 - (0.02 * 3 - (-0.01) * 2) = 0.02
  EXPECT_NEAR(c2.force()[0], 2.0, 1e-15);
  EXPECT_NEAR(c2.force()[1], 0.02, 1e-15);
}

// A constant bias b on top of the tool's weight (orientation changing during the tare): after N
// samples the bias is b, the force 0; during them taring() is true, no fault, the virtual objects
// hold. Controller::tare() re-tares mid-run, reset() re-tares.
TEST(WrenchConditioning, ATareMeasuresTheBiasWhileTheVirtualObjectsHold) {
  constexpr int kSamples = 25;
  auto graph = graph_from(sensor_graph(kXyz, kXyzPosition, R"(
  bias: [9, 9, 9, 9, 9, 9]
  tare: {samples: 25}
  frame: {rpy: [180, 0, 0]}
  tool: {mass: 0.5, center_of_mass: [0, 0, 0.05]})"));
  const Eigen::Matrix3d r_ts = rpy(180, 0, 0);
  const Eigen::Vector3d com(0.0, 0.0, 0.05);
  Wrench b;
  b << 2.0, -1.0, 3.0, 0.1, -0.2, 0.05;
  Controller c(graph, 7);
  const int admittance = test::node_index(*graph, "admittance");
  // the tool 5 cm away from the target: a sensed force or the spring would move the admittance
  const AxisVector x = vec({0.4, 0.1, 0.25});
  auto robot_at = [&](int k) {
    return oriented_robot(x, Eigen::Quaterniond(Eigen::AngleAxisd(0.3 + 0.01 * k, Eigen::Vector3d(1, -1, 2).normalized())));
  };
  auto sensors_at = [&](int k, const Wrench& bias, const Eigen::Vector3d& contact) {
    SensorSignals s(3);
    s.wrench = bias + reading(robot_at(k).orientation.toRotationMatrix() * r_ts, 0.5, com, contact, Eigen::Vector3d::Zero());
    return s;
  };
  const Eigen::Vector3d none = Eigen::Vector3d::Zero();
  c.reset(robot_at(0));
  EXPECT_TRUE(c.taring());
  EXPECT_EQ(c.bias(), (Wrench() << 9, 9, 9, 9, 9, 9).finished());  // the section's bias until the tare completes
  const NodeMotion at_reset = c.motion(admittance);
  for (int k = 1; k <= kSamples; ++k) {
    ASSERT_TRUE(c.taring()) << k;
    const ControlOutput& out = c.step(robot_at(k), sensors_at(k, b, none), 0.001);
    EXPECT_EQ(out.faults, kFaultNone) << k;
    EXPECT_TRUE(test::bitwise_equal(c.motion(admittance).x, at_reset.x)) << k;
    EXPECT_TRUE(test::bitwise_equal(c.motion(admittance).dx, at_reset.dx)) << k;
    EXPECT_EQ(max_abs(c.force()), 0.0);
  }
  EXPECT_FALSE(c.taring());
  EXPECT_LE((c.bias() - b).cwiseAbs().maxCoeff(), 1e-12) << c.bias().transpose();
  // in contact afterwards: exactly the contact force; the virtual objects move again
  c.step(robot_at(kSamples + 1), sensors_at(kSamples + 1, b, none), 0.001);
  EXPECT_LE(max_abs(c.force()), 1e-12);
  EXPECT_FALSE(test::bitwise_equal(c.motion(admittance).x, at_reset.x));
  c.step(robot_at(kSamples + 2), sensors_at(kSamples + 2, b, Eigen::Vector3d(0, 0, 10)), 0.001);
  EXPECT_LE(max_abs(c.force() - vec({0, 0, 10})), 1e-12);

  // tare() mid-run: a new bias (drift) is measured over the next N steps; the old one is used until then
  Wrench b2 = b;
  b2 << -0.5, 4.0, 1.5, -0.02, 0.3, 0.0;
  c.tare();
  EXPECT_TRUE(c.taring());
  const NodeMotion before = c.motion(admittance);
  for (int k = 0; k < kSamples; ++k) {
    EXPECT_EQ(c.step(robot_at(k), sensors_at(k, b2, none), 0.001).faults, kFaultNone);
    EXPECT_TRUE(test::bitwise_equal(c.motion(admittance).x, before.x)) << k;
    if (k < kSamples - 1) {
      EXPECT_LE((c.bias() - b).cwiseAbs().maxCoeff(), 1e-12) << k;
    }
  }
  EXPECT_FALSE(c.taring());
  EXPECT_LE((c.bias() - b2).cwiseAbs().maxCoeff(), 1e-12) << c.bias().transpose();

  // reset() re-tares
  Wrench b3;
  b3 << 1.0, 1.0, -2.0, 0.0, 0.04, -0.1;
  c.reset(robot_at(0));
  EXPECT_TRUE(c.taring());
  for (int k = 1; k <= kSamples; ++k) c.step(robot_at(k), sensors_at(k, b3, none), 0.001);
  EXPECT_FALSE(c.taring());
  EXPECT_LE((c.bias() - b3).cwiseAbs().maxCoeff(), 1e-12) << c.bias().transpose();
}

TEST(WrenchConditioning, WithoutATareSectionTheGivenBiasIsUsedAndTareDoesNothing) {
  auto graph = graph_from(sensor_graph(kXyz, kXyzPosition, "{bias: [1, 2, 3, 0, 0, 0]}"));
  Controller c(graph, 7);
  const RobotState robot = oriented_robot(vec({0.4, 0.1, 0.3}), Eigen::Quaterniond::Identity());
  c.reset(robot);
  c.tare();
  EXPECT_FALSE(c.taring());
  SensorSignals s(3);
  s.wrench << 1.5, 2.0, 13.0, 0.0, 0.0, 0.0;
  EXPECT_EQ(c.step(robot, s, 0.001).faults, kFaultNone);
  EXPECT_EQ(c.force(), vec({0.5, 0.0, 10.0}));
}

// A step of 1 N on fz through the low-pass at f_c = 10 Hz, 1 kHz: after k steps 1 - exp(-k dt / tau),
// tau = 1 / (2 pi f_c); a step of 2 periods advances it twice.
TEST(WrenchConditioning, TheLowPassStepResponseIsTheExactFirstOrderOne) {
  auto graph = graph_from(sensor_graph(kXyz, kXyzPosition, "{low_pass: {cutoff_frequency: 10}}"));
  const double dt = 0.001, tau = 1.0 / (2.0 * std::numbers::pi * 10.0);
  Controller c(graph, 7);
  const RobotState robot = oriented_robot(vec({0.4, 0.1, 0.3}), Eigen::Quaterniond::Identity());
  c.reset(robot);
  SensorSignals s(3);
  s.wrench << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0;
  double worst = 0.0;
  int k = 0;
  for (; k < 300; ++k) {
    c.step(robot, s, dt);
    worst = std::max(worst, std::abs(c.force()[2] - (1.0 - std::exp(-(k + 1) * dt / tau))));
    EXPECT_EQ(c.force()[0], 0.0);
  }
  EXPECT_LE(worst, 1e-12);
  c.step(robot, s, 2 * dt);  // a missed cycle: two periods
  EXPECT_NEAR(c.force()[2], 1.0 - std::exp(-(k + 2) * dt / tau), 1e-12);
  // reset starts the filter at 0 again
  c.reset(robot);
  c.step(robot, s, dt);
  EXPECT_NEAR(c.force()[2], 1.0 - std::exp(-dt / tau), 1e-15);
}

TEST(WrenchConditioning, TheDeadbandZeroesSmallComponentsAndShrinksLargeOnes) {
  auto graph = graph_from(sensor_graph(kSixAxes, kSixPosition, "{deadband: {force: 0.25, moment: 0.125}}"));
  Controller c(graph, 7);
  const RobotState robot = oriented_robot(vec({0.4, 0.1, 0.3, 0, 0, 0}), Eigen::Quaterniond::Identity());
  c.reset(robot);
  SensorSignals s(6);
  s.wrench << 0.25, -0.125, 1.5, 0.125, -0.5, 0.0625;
  c.step(robot, s, 0.001);
  EXPECT_EQ(c.force(), vec({0.0, 0.0, 1.25, 0.0, -0.375, 0.0}));
  s.wrench << -2.0, 0.5, -0.25, -1.0, 0.25, -0.125;
  c.step(robot, s, 0.001);
  EXPECT_EQ(c.force(), vec({-1.75, 0.25, 0.0, -0.875, 0.125, 0.0}));
}

TEST(WrenchConditioning, TheForceReachesTheTaskFrameRotatedLikeAnyOther) {
  // the conditioned world force, then the task frame's rotation (20 deg about y) on [x, z]
  auto graph = graph_from(
      sensor_graph("[x, z]", "[0.4, 0.3]", "{tool: {mass: 0.5, center_of_mass: [0, 0, 0.05]}}",
                   "task_frame: {rotation_axis: [0, 1, 0], rotation_angle: 20}\n"));
  Controller c(graph, 7);
  const Eigen::Quaterniond q = orientations()[0];
  const RobotState robot = oriented_robot(vec({0.4, 0.3}), q);
  c.reset(robot);
  SensorSignals s(2);
  s.wrench = reading(q.toRotationMatrix(), 0.5, Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(2, 0, 10),
                     Eigen::Vector3d::Zero());
  c.step(robot, s, 0.001);
  EXPECT_LE(max_abs(c.force() - vec({2.0, 10.0})), 1e-12);  // world
  const double a = 20 * kDegree;
  // task = S^T world, S = R_y(20 deg) on (x, z)
  const AxisVector task = vec({std::cos(a) * 2.0 - std::sin(a) * 10.0, std::sin(a) * 2.0 + std::cos(a) * 10.0});
  EXPECT_LE(max_abs(test::force_value(c, "admittance") - task), 1e-12);
}

TEST(WrenchConditioning, ARobotStateWithoutOrientationIsRefused) {
  auto graph = graph_from(sensor_graph(kXyz, kXyzPosition, "{tare: {samples: 10}}"));
  Controller c(graph, 7);
  RobotState robot = oriented_robot(vec({0.4, 0.1, 0.3}), Eigen::Quaterniond::Identity());
  robot.has_orientation = false;
  try {
    c.reset(robot);
    FAIL() << "reset accepted a robot state without orientation";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "the graph's `sensor:` section needs the tool orientation, and the robot state has none (set "
                 "RobotState::has_orientation and RobotState::orientation)");
  }
  robot.has_orientation = true;
  c.reset(robot);
  robot.has_orientation = false;
  SensorSignals s(3);
  const ControlOutput& out = c.step(robot, s, 0.001);
  EXPECT_EQ(out.faults, kFaultBadRobotState);
  EXPECT_EQ(out.torque, JointVector::Zero(7));
  EXPECT_TRUE(c.taring());  // the refused step took no tare sample: all 10 remain
  robot.has_orientation = true;
  for (int k = 0; k < 9; ++k) c.step(robot, s, 0.001);
  EXPECT_TRUE(c.taring());
  c.step(robot, s, 0.001);
  EXPECT_FALSE(c.taring());
}

TEST(WrenchConditioning, ANonFiniteReadingIsABadForceAndLeavesTheFilterUntouched) {
  auto graph = graph_from(sensor_graph(kXyz, kXyzPosition, "{low_pass: {cutoff_frequency: 10}}"));
  Controller c(graph, 7);
  const RobotState robot = oriented_robot(vec({0.4, 0.1, 0.3}), Eigen::Quaterniond::Identity());
  c.reset(robot);
  SensorSignals s(3);
  s.wrench << 0.0, 0.0, 1.0, 0.0, 0.0, 0.0;
  c.step(robot, s, 0.001);
  const double first = c.force()[2];
  s.wrench[4] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(c.step(robot, s, 0.001).faults, kFaultBadForceSignal);
  EXPECT_TRUE(std::isnan(c.force()[0]));
  s.wrench[4] = 0.0;
  EXPECT_EQ(c.step(robot, s, 0.001).faults, kFaultNone);
  // the filter went on from where it was: two periods of the step in all
  const double alpha = -std::expm1(-0.001 * 2.0 * std::numbers::pi * 10.0);
  EXPECT_NEAR(first, alpha, 1e-16);
  EXPECT_NEAR(c.force()[2], alpha + alpha * (1.0 - alpha), 1e-15);
}

TEST(WrenchConditioning, MvdcGraphPrintsTheSensorSection) {
  auto graph = graph_from(sensor_graph(kXyz, kXyzPosition, R"(
  sign: tool_on_environment
  frame: {rpy: [180, 0, 0]}
  tare: {samples: 200}
  tool: {mass: 0.5, center_of_mass: [0, 0, 0.05]}
  tool_point: [0, 0, 0.1]
  low_pass: {cutoff_frequency: 50}
  deadband: {force: 0.2, moment: 0.02})"));
  const std::string text = graph_to_text(*graph);
  EXPECT_NE(text.find("sensor (wrist force/torque conditioning, in this order):\n"
                      "  sign: tool_on_environment\n"
                      "  frame: rpy [180, 0, 0] deg (sensor in tool)\n"
                      "  bias: [0, 0, 0, 0, 0, 0] N, N*m (until the first tare)\n"
                      "  tare: 200 samples, at reset and on Controller::tare()\n"
                      "  tool: mass 0.5 kg, center_of_mass [0, 0, 0.05] m; gravity [0, 0, -9.81] m/s^2\n"
                      "  tool_point: [0, 0, 0.1] m\n"
                      "  low_pass: cutoff_frequency 50 Hz (alpha 0.269597 per period)\n"
                      "  deadband: force 0.2 N, moment 0.02 N*m\n"),
            std::string::npos)
      << text;
  EXPECT_EQ(graph_to_text(*graph_from(test::kMvdfcGraph)).find("sensor"), std::string::npos);
  EXPECT_FALSE(graph_from(test::kMvdfcGraph)->has_sensor());
}

// Every `sensor:` section and key is in the generated reference, and the defaults it shows are the
// ones a graph uses.
TEST(WrenchConditioning, TheReferenceDocumentsEverySensorKey) {
  const std::string doc = yaml_reference_markdown(builtin_registry());
  for (const KeySection* s : {&sensor_keys(), &sensor_frame_keys(), &sensor_tare_keys(), &sensor_tool_keys(),
                              &sensor_low_pass_keys(), &sensor_deadband_keys()}) {
    const std::size_t at = doc.find("### `" + s->path + "`\n\n" + s->description);
    ASSERT_NE(at, std::string::npos) << s->path;
    for (const ParamDecl& k : s->keys)
      EXPECT_NE(doc.find("| `" + k.name + "` |", at), std::string::npos) << s->path << "." << k.name;
  }
  EXPECT_NE(doc.find("| `sensor` | mapping |"), std::string::npos);
  const SensorConditioning plain;
  EXPECT_EQ(std::get<std::string>(sensor_keys().key("gravity").default_value),
            fmt::format("[{:g}, {:g}, {:g}]", plain.gravity[0], plain.gravity[1], plain.gravity[2]));
  EXPECT_EQ(std::get<std::string>(sensor_keys().key("sign").default_value), plain.sign_name);
  // a section with only defaults: sign +1, no frame, bias 0, no tare, tool, filter or deadband
  auto graph = graph_from(sensor_graph(kXyz, kXyzPosition, "{}"));
  const SensorConditioning& s = graph->sensor();
  EXPECT_TRUE(s.enabled);
  EXPECT_EQ(s.sign, 1.0);
  EXPECT_EQ(s.gravity, plain.gravity);
  EXPECT_EQ(s.bias, Wrench::Zero());
  EXPECT_EQ(s.tool_point, Eigen::Vector3d::Zero());
  EXPECT_FALSE(s.frame_given || s.has_tool || s.has_low_pass || s.has_deadband || s.tare_samples != 0);
}

}  // namespace
}  // namespace mvdc
