// A trajectory that turns the tool: waypoint orientations interpolated on SO(3) (the closed form
// of a min-jerk turn, the shortest way, continuity through pi), carried down the chain, composed
// with a fixed task frame, and followed by the impedance's orientation hold (q and -q alike); a
// goal with an orientation (its closed form from rest, continuity mid-turn, the short way).
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/graph_builder.h"
#include "layers/trajectory.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::spatial_robot;
using test::vec;

constexpr double kT = 0.001;  // control period, s
constexpr double kDeg = M_PI / 180.0;

// A graph on [x, y, z]: a trajectory (its keys `trajectory`), a virtual object following it, and an
// impedance holding the orientation with K_o = 20 N*m/rad, D_o = 2 N*m*s/rad.
std::string turning_graph(const std::string& trajectory, const std::string& top = "") {
  return fmt::format(R"(
axes: [x, y, z]
control_period: 0.001
{}
nodes:
  path:
    type: trajectory
{}
  vd:
    type: virtual_dynamics
    reference: path
    stiffness: 500
    damping_ratio: 1
  impedance:
    type: impedance
    reference: vd
    stiffness: 1000
    orientation_stiffness: 20
    orientation_damping: 2
)",
                     top, trajectory);
}

void step_to(Controller& c, const RobotState& robot, long& done, long n) {
  const SensorSignals sensors(3);
  for (; done < n; ++done) ASSERT_TRUE(c.step(robot, sensors, kT).ok());
}

// The rest-to-rest min-jerk s(tau) and its time derivatives over a segment of duration d.
struct Profile {
  double s, ds, dds;
};
Profile min_jerk(double t, double d) {
  const double u = t / d;
  return {10 * std::pow(u, 3) - 15 * std::pow(u, 4) + 6 * std::pow(u, 5),
          (30 * u * u - 60 * std::pow(u, 3) + 30 * std::pow(u, 4)) / d,
          (60 * u - 180 * u * u + 120 * std::pow(u, 3)) / (d * d)};
}

double angle_between(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return Eigen::AngleAxisd(a.conjugate() * b).angle();
}

TEST(TrajectoryOrientation, MinJerkTurnMatchesTheClosedFormDownTheChain) {
  // from the tool's orientation (30 deg about x) a 90 deg turn about the world z in 1 s, then hold
  auto graph = graph_from(turning_graph(R"(    waypoints:
      - position: [0.5, 0.0, 0.3]
        time: 1.0
        orientation: {rotation_axis: [0, 0, 1], rotation_angle: 90}
)"));
  const Eigen::Quaterniond start(Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitX()));
  const Eigen::Quaterniond goal(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitZ()));
  // the segment's rotation vector, in the start's frame: log(q0^-1 q1)
  const Eigen::AngleAxisd segment(start.conjugate() * goal);
  const Eigen::Vector3d phi = segment.angle() * segment.axis();
  Controller c(graph, 6);
  const RobotState robot = spatial_robot(start);
  c.reset(robot);
  const NodeMotion& path = c.motion(test::node_index(*graph, "path"));
  const NodeMotion& vd = c.motion(test::node_index(*graph, "vd"));
  ASSERT_TRUE(path.has_orientation);
  EXPECT_LT(angle_between(path.orientation, start), 1e-15);
  long done = 0;
  for (long n : {1L, 250L, 500L, 900L, 999L}) {
    step_to(c, robot, done, n);
    const double t = static_cast<double>(n) * kT;
    const Profile p = min_jerk(t, 1.0);
    const Eigen::Quaterniond expected =
        start * Eigen::Quaterniond(Eigen::AngleAxisd(p.s * phi.norm(), phi.normalized()));
    EXPECT_LT(angle_between(path.orientation, expected), 1e-12) << t;
    EXPECT_LT((path.angular_velocity - start * (phi * p.ds)).norm(), 1e-12) << t;
    EXPECT_LT((path.angular_acceleration - start * (phi * p.dds)).norm(), 1e-11) << t;
    // the virtual object carries its reference's orientation unchanged
    EXPECT_TRUE(vd.has_orientation);
    EXPECT_EQ(vd.orientation.coeffs(), path.orientation.coeffs());
    EXPECT_EQ(vd.angular_velocity, path.angular_velocity);
  }
  step_to(c, robot, done, 1000);
  EXPECT_LT(angle_between(path.orientation, goal), 1e-12);
  EXPECT_EQ(path.angular_velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(path.angular_acceleration, Eigen::Vector3d::Zero());
  // the segment's angle: cos(theta / 2) = w of q0^-1 q1 = cos 15 deg cos 45 deg (orthogonal axes)
  EXPECT_NEAR(segment.angle(), 2.0 * std::acos(std::cos(15 * kDeg) * std::cos(45 * kDeg)), 1e-12);
}

TEST(TrajectoryOrientation, TurnsTheShortWayAndKeepsAWaypointWithoutOrientation) {
  // 270 deg about z is -90 deg the short way; the second waypoint keeps it
  auto graph = graph_from(turning_graph(R"(    interpolation: linear
    waypoints:
      - {position: [0.5, 0.0, 0.3], time: 1.0, orientation: {rpy: [0, 0, 270]}}
      - {position: [0.6, 0.0, 0.3], time: 2.0}
)"));
  Controller c(graph, 6);
  const RobotState robot = spatial_robot();
  c.reset(robot);
  const NodeMotion& path = c.motion(test::node_index(*graph, "path"));
  long done = 0;
  step_to(c, robot, done, 500);
  // linear: constant angular velocity -pi/2 rad/s about z, no acceleration
  EXPECT_LT((path.angular_velocity - Eigen::Vector3d(0, 0, -M_PI / 2)).norm(), 1e-12);
  EXPECT_EQ(path.angular_acceleration, Eigen::Vector3d::Zero());
  EXPECT_LT(
      angle_between(path.orientation, Eigen::Quaterniond(Eigen::AngleAxisd(-45 * kDeg, Eigen::Vector3d::UnitZ()))),
      1e-12);
  step_to(c, robot, done, 1500);
  EXPECT_LT(
      angle_between(path.orientation, Eigen::Quaterniond(Eigen::AngleAxisd(-90 * kDeg, Eigen::Vector3d::UnitZ()))),
      1e-12);
  EXPECT_LT(path.angular_velocity.norm(), 1e-12);
}

TEST(TrajectoryOrientation, APathThroughPiIsContinuous) {
  // two 100 deg min-jerk segments about x: 200 deg in all, through the hemisphere crossing at 180
  auto graph = graph_from(turning_graph(R"(    waypoints:
      - {position: [0.5, 0.0, 0.3], duration: 1.0, orientation: {rotation_axis: [1, 0, 0], rotation_angle: 100}}
      - {position: [0.5, 0.0, 0.3], duration: 1.0, orientation: {rotation_axis: [1, 0, 0], rotation_angle: 200}}
)"));
  Controller c(graph, 6);
  const RobotState robot = spatial_robot();
  c.reset(robot);
  const NodeMotion& path = c.motion(test::node_index(*graph, "path"));
  // each period turns at most |omega| T (the peak 1.875 * 100 deg/s), the path's angle grows to 200 deg
  const double max_turn = 1.875 * 100 * kDeg * kT;
  Eigen::Quaterniond previous = path.orientation;
  Eigen::Vector3d previous_omega = path.angular_velocity;
  double largest_turn = 0.0, largest_omega_step = 0.0, angle_x = 0.0;
  long done = 0;
  for (long n = 1; n <= 2000; ++n) {
    step_to(c, robot, done, n);
    largest_turn = std::max(largest_turn, angle_between(previous, path.orientation));
    largest_omega_step = std::max(largest_omega_step, (path.angular_velocity - previous_omega).norm());
    angle_x += (previous.conjugate() * path.orientation).vec().x() > 0 ? angle_between(previous, path.orientation)
                                                                       : -angle_between(previous, path.orientation);
    previous = path.orientation;
    previous_omega = path.angular_velocity;
  }
  EXPECT_LE(largest_turn, max_turn * (1 + 1e-9));
  // alpha's peak is 5.77 * 100 deg / s^2: the angular velocity never steps by more than it allows
  EXPECT_LE(largest_omega_step, 5.78 * 100 * kDeg * kT);
  EXPECT_NEAR(angle_x, 200 * kDeg, 1e-9);
  EXPECT_LT(
      angle_between(path.orientation, Eigen::Quaterniond(Eigen::AngleAxisd(200 * kDeg, Eigen::Vector3d::UnitX()))),
      1e-12);
}

TEST(TrajectoryOrientation, WaypointOrientationsAreInTheTaskFrame) {
  // a task frame turned 90 deg about z: the identity in the task frame is Rz(90) in the world
  auto graph = graph_from(turning_graph(R"(    waypoints:
      - {position: [0.0, -0.5, 0.3], time: 0.01, orientation: {rpy: [0, 0, 0]}}
)",
                                        "task_frame: {rotation_axis: [0, 0, 1], rotation_angle: 90}"));
  Controller c(graph, 6);
  const RobotState robot = spatial_robot();
  c.reset(robot);
  long done = 0;
  step_to(c, robot, done, 20);
  const NodeMotion& path = c.motion(test::node_index(*graph, "path"));
  EXPECT_LT(angle_between(path.orientation, Eigen::Quaterniond(Eigen::AngleAxisd(90 * kDeg, Eigen::Vector3d::UnitZ()))),
            1e-12);
}

TEST(TrajectoryOrientation, ImpedanceFollowsTheReferenceAndTreatsQAndMinusQAlike) {
  // the reference holds a random orientation; the tool at random orientations q and -q, turning
  std::mt19937 random(7);
  std::uniform_real_distribution<double> uniform(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::Vector3d axis(uniform(random), uniform(random), uniform(random));
    const double angle = 180.0 * uniform(random);
    auto graph = graph_from(turning_graph(fmt::format(R"(    waypoints:
      - {{position: [0.5, 0.0, 0.3], time: 0.002, orientation: {{rotation_axis: [{}, {}, {}], rotation_angle: {}}}}}
)",
                                                      axis.x(), axis.y(), axis.z(), angle)));
    const Eigen::Quaterniond reference(Eigen::AngleAxisd(angle * kDeg, axis.normalized()));
    const Eigen::Quaterniond tool = Eigen::Quaterniond::UnitRandom();
    Eigen::Quaterniond minus_tool = tool;
    minus_tool.coeffs() = -tool.coeffs();
    RobotState robot = spatial_robot();
    Controller plus(graph, 6), minus(graph, 6);
    plus.reset(robot);
    minus.reset(robot);
    long done_plus = 0, done_minus = 0;
    step_to(plus, robot, done_plus, 5);
    step_to(minus, robot, done_minus, 5);
    robot.orientation = tool;
    robot.angular_velocity = Eigen::Vector3d(0.1, -0.2, 0.3);
    const SensorSignals sensors(3);
    const ControlOutput& out_plus = plus.step(robot, sensors, kT);
    ASSERT_TRUE(out_plus.ok());
    robot.orientation = minus_tool;
    const ControlOutput& out_minus = minus.step(robot, sensors, kT);
    ASSERT_TRUE(out_minus.ok());
    const JointVector& tau = out_plus.torque;
    EXPECT_EQ(tau, out_minus.torque) << trial;
    // the hold's moment (joints 4..6, J_w = [0 I]): -K_o 2 vec(q q_ref^-1) - D_o w, w = +vec
    Eigen::Quaterniond error = tool * reference.conjugate();
    if (error.w() < 0) error.coeffs() = -error.coeffs();
    const Eigen::Vector3d moment = -20.0 * 2.0 * error.vec() - 2.0 * Eigen::Vector3d(0.1, -0.2, 0.3);
    EXPECT_LT((tau.tail(3) - moment).norm(), 1e-9) << trial;
  }
}

// The goal input of node "path", as the node holds it now (read_input).
std::vector<double> goal_input(const Controller& c) {
  const GraphNode& node = c.graph().nodes()[static_cast<std::size_t>(test::node_index(c.graph(), "path"))];
  std::vector<double> out(static_cast<std::size_t>(node.impl->inputs()[0].size));
  node.impl->read_input(0, test::node_state(c, "path"), out);
  return out;
}

// A path of one waypoint at (0.5, 0, 0.3) m reached at `time` s, turned to yaw `yaw` deg.
std::string one_turn(double time, double yaw) {
  return fmt::format(R"(    waypoints:
      - {{position: [0.5, 0.0, 0.3], time: {}, orientation: {{rpy: [0, 0, {}]}}}}
)",
                     time, yaw);
}

Eigen::Quaterniond about_z(double degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(degrees * kDeg, Eigen::Vector3d::UnitZ()));
}

TEST(TrajectoryOrientation, AGoalFromRestTurnsToItsOrientationAlongTheMinJerkClosedForm) {
  auto graph = graph_from(turning_graph(one_turn(0.5, 90)));
  Controller c(graph, 6);
  const RobotState robot = spatial_robot();
  c.reset(robot);
  const InputId goal = c.input_id("path.goal");
  // on a path that turns the tool the goal is [x, y, z, roll, pitch, yaw, duration]; before any it
  // reads back the last waypoint, its rpy and duration 0
  ASSERT_EQ(graph->inputs()[static_cast<std::size_t>(goal.index)].decl.size, 7);
  const std::vector<double> initial = goal_input(c);
  ASSERT_EQ(initial.size(), 7u);
  EXPECT_EQ(initial[0], 0.5);
  EXPECT_NEAR(initial[3], 0.0, 1e-12);
  EXPECT_NEAR(initial[4], 0.0, 1e-12);
  EXPECT_NEAR(initial[5], 90.0, 1e-12);
  EXPECT_EQ(initial[6], 0.0);
  long done = 0;
  step_to(c, robot, done, 1000);  // at rest at the waypoint
  const double values[7] = {0.55, 0.0, 0.3, 30.0, 0.0, 120.0, 1.0};
  const double* bad = values;
  EXPECT_FALSE(c.set_input(goal, std::span<const double>(bad, 4))) << "the old size is refused";
  ASSERT_TRUE(c.set_input(goal, values));
  const Eigen::Quaterniond q0 = about_z(90);
  const Eigen::Quaterniond target(Eigen::Matrix3d(Eigen::AngleAxisd(120 * kDeg, Eigen::Vector3d::UnitZ()) *
                                                  Eigen::AngleAxisd(30 * kDeg, Eigen::Vector3d::UnitX())));
  const Eigen::AngleAxisd turn(q0.conjugate() * target);
  const Eigen::Vector3d phi = turn.angle() * turn.axis();
  const NodeMotion& path = c.motion(test::node_index(*graph, "path"));
  // from rest theta(t) = phi s(t / d): q = q0 exp(s phi), omega = R0 phi s', alpha = R0 phi s''
  for (long n : {1001L, 1250L, 1500L, 1999L}) {
    step_to(c, robot, done, n);
    const Profile p = min_jerk(static_cast<double>(n - 1000) * kT, 1.0);
    EXPECT_LT(
        angle_between(path.orientation, q0 * Eigen::Quaterniond(Eigen::AngleAxisd(p.s * phi.norm(), turn.axis()))),
        1e-12)
        << n;
    EXPECT_LT((path.angular_velocity - q0 * (phi * p.ds)).norm(), 1e-12) << n;
    EXPECT_LT((path.angular_acceleration - q0 * (phi * p.dds)).norm(), 1e-11) << n;
  }
  step_to(c, robot, done, 2000);
  EXPECT_LT(angle_between(path.orientation, target), 1e-12);
  EXPECT_EQ(path.angular_velocity, Eigen::Vector3d::Zero());
  EXPECT_EQ(path.angular_acceleration, Eigen::Vector3d::Zero());
  const GraphNode& node = graph->nodes()[static_cast<std::size_t>(test::node_index(*graph, "path"))];
  EXPECT_TRUE(node.impl->reached_end(test::node_state(c, "path")));
  const std::vector<double> read = goal_input(c);
  EXPECT_EQ(read, std::vector<double>(values, values + 7));
}

TEST(TrajectoryOrientation, AGoalMidTurnKeepsTheAngularVelocityAndAccelerationContinuous) {
  // a 90 deg min-jerk turn about z; at 0.3 s, mid-turn, a goal about y over 0.8 s: the rates of the
  // orientation (finite differences of q and of omega) match omega and alpha across the switch
  auto graph = graph_from(turning_graph(one_turn(1.0, 90)));
  Controller c(graph, 6);
  const RobotState robot = spatial_robot();
  c.reset(robot);
  const NodeMotion& path = c.motion(test::node_index(*graph, "path"));
  long done = 0;
  step_to(c, robot, done, 300);
  const Eigen::Vector3d omega_before = path.angular_velocity, alpha_before = path.angular_acceleration;
  ASSERT_GT(omega_before.norm(), 1.0);  // turning at 1.0 rad/s or more
  const double values[7] = {0.5, 0.0, 0.3, 0.0, 60.0, 0.0, 0.8};
  ASSERT_TRUE(c.set_input(c.input_id("path.goal"), values));
  Eigen::Quaterniond previous = path.orientation;
  Eigen::Vector3d previous_omega = path.angular_velocity, previous_alpha = path.angular_acceleration;
  double worst_omega = 0.0, worst_alpha = 0.0;
  for (long n = 301; n <= 1100; ++n) {
    step_to(c, robot, done, n);
    // the world rotation over one period, log(q_k q_{k-1}^-1) / T, against the mean omega
    const Eigen::AngleAxisd step(path.orientation * previous.conjugate());
    const Eigen::Vector3d rate = step.angle() * step.axis() / kT;
    worst_omega = std::max(worst_omega, (rate - 0.5 * (path.angular_velocity + previous_omega)).norm());
    const Eigen::Vector3d acceleration = (path.angular_velocity - previous_omega) / kT;
    worst_alpha = std::max(worst_alpha, (acceleration - 0.5 * (path.angular_acceleration + previous_alpha)).norm());
    if (n == 301) {  // the first goal period: the rates went on from where the path left them
      EXPECT_LT((path.angular_velocity - omega_before).norm(), 1.01 * alpha_before.norm() * kT + 1e-4);
    }
    previous = path.orientation;
    previous_omega = path.angular_velocity;
    previous_alpha = path.angular_acceleration;
  }
  // the midpoint rule's error is O(T^2): measured 2.2e-5 rad/s and 1.4e-4 rad/s^2, where a step in
  // omega or alpha, or a wrong Jacobian term (a sign of a, a dropped b term of dJ_l/dt), gives
  // 1.5 rad/s and 0.4-0.7 rad/s^2
  EXPECT_LT(worst_omega, 5e-5);
  EXPECT_LT(worst_alpha, 5e-4);
  const Eigen::Quaterniond target(Eigen::AngleAxisd(60 * kDeg, Eigen::Vector3d::UnitY()));
  EXPECT_LT(angle_between(path.orientation, target), 1e-12);
  EXPECT_EQ(path.angular_velocity, Eigen::Vector3d::Zero());
}

TEST(TrajectoryOrientation, AGoalTurnsTheShortWayInTheTaskFrame) {
  // a task frame turned 90 deg about z; the path holds the tool's orientation (the identity); the
  // goal's yaw 180 in the task frame is 270 deg about the world z: -90 deg the short way
  auto graph = graph_from(turning_graph(R"(    waypoints:
      - {position: [0.0, -0.5, 0.3], time: 0.1, orientation: {rpy: [0, 0, -90]}}
)",
                                        "task_frame: {rotation_axis: [0, 0, 1], rotation_angle: 90}"));
  Controller c(graph, 6);
  const RobotState robot = spatial_robot();
  c.reset(robot);
  EXPECT_NEAR(goal_input(c)[5], -90.0, 1e-12);  // read back in the task frame
  const NodeMotion& path = c.motion(test::node_index(*graph, "path"));
  long done = 0;
  step_to(c, robot, done, 200);
  EXPECT_LT(angle_between(path.orientation, Eigen::Quaterniond::Identity()), 1e-12);
  const double values[7] = {0.0, -0.5, 0.3, 0.0, 0.0, 180.0, 1.0};
  ASSERT_TRUE(c.set_input(c.input_id("path.goal"), values));
  step_to(c, robot, done, 700);  // half way: s = 1/2
  EXPECT_LT(angle_between(path.orientation, about_z(-45)), 1e-12);
  EXPECT_LT(path.angular_velocity.z(), 0.0);
  step_to(c, robot, done, 1200);
  EXPECT_LT(angle_between(path.orientation, about_z(-90)), 1e-12);
}

TEST(TrajectoryOrientation, ARobotWithoutOrientationIsRefusedAtReset) {
  auto graph = graph_from(R"(
axes: [x, y, z]
control_period: 0.001
nodes:
  path:
    type: trajectory
    waypoints:
      - {position: [0.5, 0.0, 0.3], time: 1.0, orientation: {rpy: [0, 0, 90]}}
  impedance:
    type: impedance
    reference: path
    stiffness: 1000
    orientation_stiffness: 20
)");
  Controller c(graph, 3);
  try {
    c.reset(fake_robot(vec({0.5, 0.0, 0.3})));
    FAIL() << "no error";
  } catch (const std::invalid_argument& e) {
    // the trajectory resets first (evaluation order), before the impedance's own check
    EXPECT_STREQ(e.what(), "the trajectory's waypoints give orientations, but the robot state has no orientation");
  }
}

}  // namespace
}  // namespace mvdc
