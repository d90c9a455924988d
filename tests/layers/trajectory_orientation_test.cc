// A trajectory that turns the tool: waypoint orientations interpolated on SO(3) (the closed form
// of a min-jerk turn, the shortest way, continuity through pi), carried down the chain, composed
// with a fixed task frame, and followed by the impedance's orientation hold (q and -q alike).
#include <cmath>
#include <random>
#include <string>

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
