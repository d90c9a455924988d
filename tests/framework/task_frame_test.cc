// Task frames (framework/task_frame.h): reading `task_frame:`, the rotation restricted to the
// graph's axes, and the equivalence the issue asks for — the whole setup rotated by R, with the
// graph's task frame R, gives the same task-frame motion as the unrotated setup on world axes, to
// 1e-9. The robot is a synthetic point mass (its dynamics are rotation invariant) pressing a spring
// wall through a 10 ms sensor delay, so every stage of the controller is exercised: the rotated
// tool state, the rotated sensed force (integral switching on), the command rotated back.
#include <algorithm>
#include <cmath>
#include <deque>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/graph_printer.h"
#include "framework/task_frame.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

std::string number_text(double v) {
  std::ostringstream out;
  out << v;
  return out.str();
}

constexpr double kDegree = M_PI / 180.0;

// MVDFC on `axes` (the last is the force-controlled normal), with `frame` as the task_frame value
// (empty: no frame). The target is 5 mm inside a wall whose surface is at task z = 0.
std::string mvdfc_graph(const std::string& axes, const std::string& target, const std::string& gain,
                        const std::string& desired, const std::string& frame) {
  std::string yaml = "axes: " + axes + "\ncontrol_period: 0.001\n";
  if (!frame.empty()) yaml += "task_frame: " + frame + "\n";
  yaml += R"(nodes:
  target:
    type: target
    position: )" +
          target + R"(
  force_control:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: force_error_integral
        gain: )" +
          gain + R"(
        desired_force: )" +
          desired + R"(
        enable_above: 1
        disable_below: 0.5
  admittance:
    type: virtual_dynamics
    reference: force_control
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
  return yaml;
}

// A point mass of 1 kg moved by the joint "torque" (q = its world position on the graph's axes,
// J = I), pressing a frictionless spring wall {p : n.p <= 0} of 50 000 N/m, the force reaching the
// controller 10 periods late. `rotation`: the whole setup's rotation on the graph's axes (the wall
// normal, the start); the controller's graph carries the task frame.
struct PointMassRun {
  std::vector<Eigen::VectorXd> position, task_position, task_force_world, torque;
  std::vector<std::vector<Eigen::VectorXd>> nodes;  // per step, each virtual object's x
  double peak_force = 0.0;
  double final_normal_force = 0.0;
};

PointMassRun run_point_mass(const std::shared_ptr<const Graph>& graph, const Eigen::MatrixXd& rotation,
                            const Eigen::VectorXd& start_unrotated, int steps) {
  const int axes = graph->axes();
  const double mass = 1.0, k_wall = 50000.0, dt = 0.001;
  const int delay = 10;
  Eigen::VectorXd normal = Eigen::VectorXd::Zero(axes);
  normal[axes - 1] = 1.0;
  normal = rotation * normal;
  Eigen::VectorXd p = rotation * start_unrotated, v = Eigen::VectorXd::Zero(axes);
  RobotState robot = test::fake_robot(AxisVector::Zero(axes), axes);
  robot.has_task_inertia = true;
  robot.task_inertia = mass * AxisMatrix::Identity(axes, axes);
  auto fill = [&] {
    robot.x = p;
    robot.dx = v;
    robot.q = p;
    robot.dq = v;
  };
  fill();
  Controller controller(graph, axes);
  controller.reset(robot);
  std::deque<Eigen::VectorXd> sensor(delay, Eigen::VectorXd::Zero(axes));
  PointMassRun run;
  const Eigen::MatrixXd task_of = rotation.transpose();
  for (int k = 0; k < steps; ++k) {
    const double depth = std::max(0.0, -normal.dot(p));
    const Eigen::VectorXd f_ext = k_wall * depth * normal;  // on the tool, world
    sensor.push_back(f_ext);
    SensorSignals sensed(axes);
    sensed.force = sensor.front();
    sensor.pop_front();
    const ControlOutput& out = controller.step(robot, sensed, dt);
    EXPECT_EQ(out.faults, kFaultNone) << "step " << k;
    run.position.push_back(p);
    run.task_position.push_back(task_of * p);
    run.task_force_world.push_back(Eigen::VectorXd(out.task_force));
    run.torque.push_back(Eigen::VectorXd(out.torque));
    std::vector<Eigen::VectorXd> motions;
    for (std::size_t i = 0; i < graph->nodes().size(); ++i) {
      if (graph->nodes()[i].role != NodeRole::kCommand) motions.emplace_back(controller.motion(static_cast<int>(i)).x);
    }
    run.nodes.push_back(motions);
    run.peak_force = std::max(run.peak_force, f_ext.norm());
    run.final_normal_force = normal.dot(f_ext);
    // semi-implicit Euler, the torque held over the period
    v += dt * (Eigen::VectorXd(out.torque) + f_ext) / mass;
    p += dt * v;
    fill();
  }
  return run;
}

struct Difference {
  double position = 0.0, nodes = 0.0, force = 0.0, torque = 0.0;
};

// The rotated run against the world run, in the task frame: positions and virtual objects
// (task coordinates), the command (rotated back to the task frame: R^T F), the torque (J = I, so
// tau = F in the world: R tau_world).
Difference compare(const PointMassRun& world, const PointMassRun& rotated, const Eigen::MatrixXd& rotation) {
  Difference d;
  for (std::size_t k = 0; k < world.position.size(); ++k) {
    d.position = std::max(d.position, (rotated.task_position[k] - world.position[k]).cwiseAbs().maxCoeff());
    for (std::size_t i = 0; i < world.nodes[k].size(); ++i)
      d.nodes = std::max(d.nodes, (rotated.nodes[k][i] - world.nodes[k][i]).cwiseAbs().maxCoeff());
    d.force = std::max(
        d.force,
        (rotation.transpose() * rotated.task_force_world[k] - world.task_force_world[k]).cwiseAbs().maxCoeff());
    d.torque = std::max(d.torque, (rotated.torque[k] - rotation * world.torque[k]).cwiseAbs().maxCoeff());
  }
  return d;
}

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {
  return (Eigen::AngleAxisd(yaw * kDegree, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch * kDegree, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll * kDegree, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

TEST(TaskFrame, RotatedSetupGivesTheSameTaskFrameMotionIn3D) {
  const std::string target = "[0.1, 0.2, -0.005]", gain = "[0, 0, 20]", desired = "[0, 0, 10]";
  auto world_graph = test::graph_from(mvdfc_graph("[x, y, z]", target, gain, desired, ""));
  auto frame_graph = test::graph_from(mvdfc_graph("[x, y, z]", target, gain, desired, "{rpy: [10, 20, 30]}"));
  const Eigen::MatrixXd r = rpy(10, 20, 30);
  ASSERT_TRUE(frame_graph->task_frame().rotated);
  EXPECT_LT((Eigen::MatrixXd(frame_graph->task_frame().on_axes) - r).cwiseAbs().maxCoeff(), 1e-15);
  // start 5 cm off the wall and off the target along x and y: the tool moves on every axis
  const Eigen::VectorXd start = Eigen::Vector3d(0.12, 0.18, 0.05);
  const PointMassRun world = run_point_mass(world_graph, Eigen::MatrixXd::Identity(3, 3), start, 3000);
  const PointMassRun rotated = run_point_mass(frame_graph, r, start, 3000);
  EXPECT_GT(world.peak_force, 10.0);                 // it pressed
  EXPECT_NEAR(world.final_normal_force, 10.0, 0.1);  // and holds 10 N (9.98 N at 3 s)
  EXPECT_NEAR(rotated.final_normal_force, 10.0, 0.1);
  const Difference d = compare(world, rotated, r);
  RecordProperty("max_position_difference_m", number_text(d.position));
  RecordProperty("max_node_difference_m", number_text(d.nodes));
  RecordProperty("max_force_difference_N", number_text(d.force));
  RecordProperty("max_torque_difference_Nm", number_text(d.torque));
  EXPECT_LT(d.position, 1e-9);
  EXPECT_LT(d.nodes, 1e-9);
  EXPECT_LT(d.force, 1e-6);   // N: 5000 N/m times the position's 1e-10
  EXPECT_LT(d.torque, 1e-6);  // N*m
}

TEST(TaskFrame, RotatedSetupGivesTheSameTaskFrameMotionInThePlane) {
  const std::string target = "[0.1, -0.005]", gain = "[0, 20]", desired = "[0, 10]";
  auto world_graph = test::graph_from(mvdfc_graph("[x, z]", target, gain, desired, ""));
  auto frame_graph =
      test::graph_from(mvdfc_graph("[x, z]", target, gain, desired, "{rotation_axis: [0, 1, 0], rotation_angle: 20}"));
  // about y by 20 deg: task x = (cos, -sin), task z = (sin, cos) in world (x, z)
  const double c = std::cos(20 * kDegree), s = std::sin(20 * kDegree);
  Eigen::MatrixXd r(2, 2);
  r << c, s, -s, c;
  EXPECT_LT((Eigen::MatrixXd(frame_graph->task_frame().on_axes) - r).cwiseAbs().maxCoeff(), 1e-15);
  const Eigen::VectorXd start = Eigen::Vector2d(0.12, 0.05);
  const PointMassRun world = run_point_mass(world_graph, Eigen::MatrixXd::Identity(2, 2), start, 3000);
  const PointMassRun rotated = run_point_mass(frame_graph, r, start, 3000);
  EXPECT_NEAR(rotated.final_normal_force, 10.0, 0.1);
  const Difference d = compare(world, rotated, r);
  EXPECT_LT(d.position, 1e-9);
  EXPECT_LT(d.nodes, 1e-9);
  EXPECT_LT(d.force, 1e-6);
  EXPECT_LT(d.torque, 1e-6);
}

TEST(TaskFrame, WithoutTheFrameTheRotatedSetupIsNotTheSame) {
  // the check above can fail: the rotated setup run on world axes presses along the wrong normal
  const std::string target = "[0.1, -0.005]", gain = "[0, 20]", desired = "[0, 10]";
  auto world_graph = test::graph_from(mvdfc_graph("[x, z]", target, gain, desired, ""));
  const double c = std::cos(20 * kDegree), s = std::sin(20 * kDegree);
  Eigen::MatrixXd r(2, 2);
  r << c, s, -s, c;
  const Eigen::VectorXd start = Eigen::Vector2d(0.12, 0.05);
  const PointMassRun world = run_point_mass(world_graph, Eigen::MatrixXd::Identity(2, 2), start, 1000);
  const PointMassRun rotated = run_point_mass(world_graph, r, start, 1000);
  EXPECT_GT(compare(world, rotated, r).position, 1e-3);
}

TEST(TaskFrame, IdentityFrameIsNoFrameBitwise) {
  const std::string target = "[0.1, -0.005]", gain = "[0, 20]", desired = "[0, 10]";
  auto plain = test::graph_from(mvdfc_graph("[x, z]", target, gain, desired, ""));
  auto identity =
      test::graph_from(mvdfc_graph("[x, z]", target, gain, desired, "{rotation_axis: [0, 1, 0], rotation_angle: 0}"));
  EXPECT_FALSE(identity->task_frame().rotated);
  const Eigen::VectorXd start = Eigen::Vector2d(0.12, 0.05);
  const Eigen::MatrixXd id = Eigen::MatrixXd::Identity(2, 2);
  const PointMassRun a = run_point_mass(plain, id, start, 1500), b = run_point_mass(identity, id, start, 1500);
  for (std::size_t k = 0; k < a.position.size(); ++k) {
    ASSERT_TRUE(test::bitwise_equal(a.position[k], b.position[k])) << k;
    ASSERT_TRUE(test::bitwise_equal(a.torque[k], b.torque[k])) << k;
  }
}

TEST(TaskFrame, RobotStateAndSensedForceAreRotatedInAndTheCommandOut) {
  auto graph = test::graph_from(mvdfc_graph("[x, y, z]", "[0, 0, 0]", "[0, 0, 20]", "[0, 0, 10]",
                                            "{rotation_axis: [1, 2, 3], rotation_angle: 40}"));
  const Eigen::Matrix3d r = Eigen::AngleAxisd(40 * kDegree, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  RobotState robot = test::fake_robot(test::vec({0.3, -0.1, 0.2}), 4);
  robot.dx = test::vec({0.01, 0.02, -0.03});
  robot.J << 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12;
  robot.has_task_inertia = true;
  robot.task_inertia = test::vec({1, 2, 3}).asDiagonal();
  robot.task_inertia(0, 1) = robot.task_inertia(1, 0) = 0.5;
  Controller controller(graph, 4);
  controller.reset(robot);
  // the virtual objects start at the tool, in task coordinates
  EXPECT_LT((Eigen::Vector3d(controller.motion(graph->find("admittance")).x) - r.transpose() * Eigen::Vector3d(robot.x))
                .norm(),
            1e-15);
  const ControlOutput& out = controller.step(robot, test::sensors_with_force(test::vec({1, 2, 3})), 0.001);
  ASSERT_EQ(out.faults, kFaultNone);
  const RobotState& task = controller.state().task_robot;
  const Eigen::Matrix3d lambda = robot.task_inertia;
  EXPECT_LT((Eigen::Vector3d(task.x) - r.transpose() * Eigen::Vector3d(robot.x)).norm(), 1e-15);
  EXPECT_LT((Eigen::Vector3d(task.dx) - r.transpose() * Eigen::Vector3d(robot.dx)).norm(), 1e-15);
  EXPECT_LT((Eigen::MatrixXd(task.J) - r.transpose() * Eigen::MatrixXd(robot.J)).cwiseAbs().maxCoeff(), 1e-13);
  EXPECT_LT((Eigen::Matrix3d(task.task_inertia) - r.transpose() * lambda * r).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_LT((Eigen::Vector3d(controller.state().sensors.force) - r.transpose() * Eigen::Vector3d(1, 2, 3)).norm(),
            1e-15);
  // the torque is J^T F in either frame: J_world^T F_world = J_task^T F_task
  const Eigen::VectorXd tau = Eigen::MatrixXd(robot.J).transpose() * Eigen::Vector3d(out.task_force);
  EXPECT_LT((tau - Eigen::VectorXd(out.torque)).cwiseAbs().maxCoeff(), 1e-12);
}

TEST(TaskFrame, GraphListingShowsTheFrame) {
  auto graph = test::graph_from(
      mvdfc_graph("[x, z]", "[0.1, -0.005]", "[0, 20]", "[0, 10]", "{rotation_axis: [0, 1, 0], rotation_angle: 20}"));
  const std::string text = graph_to_text(*graph);
  EXPECT_NE(text.find("task_frame: 20 deg about [0, 1, 0]; task axes in world coordinates (columns): "
                      "[[0.939693, 0.34202], [-0.34202, 0.939693]]\n"),
            std::string::npos)
      << text;
  auto plain = test::graph_from(mvdfc_graph("[x, z]", "[0.1, -0.005]", "[0, 20]", "[0, 10]", ""));
  EXPECT_EQ(graph_to_text(*plain).find("task_frame"), std::string::npos);
}

TEST(TaskFrame, RotationsWithinTheAxesAreAccepted) {
  // [x, y] about z, [x, y, z, rx, ry, rz] about anything (rotations rotate with the same R)
  const char* xy = R"(
axes: [x, y]
task_frame: {rotation_axis: [0, 0, -2], rotation_angle: 30}
nodes:
  target: {type: target, position: [0, 0]}
  impedance: {type: impedance, reference: target, stiffness: 100}
)";
  auto graph = test::graph_from(xy);
  const double c = std::cos(30 * kDegree), s = std::sin(30 * kDegree);
  EXPECT_NEAR(graph->task_frame().on_axes(0, 1), s, 1e-15);  // about -z: R = [[c, s], [-s, c]]
  EXPECT_NEAR(graph->task_frame().on_axes(1, 0), -s, 1e-15);
  EXPECT_NEAR(graph->task_frame().on_axes(0, 0), c, 1e-15);
  const char* six = R"(
axes: [x, y, z, rx, ry, rz]
task_frame: {rpy: [5, 10, 15]}
nodes:
  target: {type: target, position: 0}
  impedance: {type: impedance, reference: target, stiffness: 100}
)";
  auto graph6 = test::graph_from(six);
  const AxisMatrix& s6 = graph6->task_frame().on_axes;
  const Eigen::Matrix3d r = rpy(5, 10, 15);
  EXPECT_LT((Eigen::Matrix3d(s6.topLeftCorner(3, 3)) - r).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_LT((Eigen::Matrix3d(s6.bottomRightCorner(3, 3)) - r).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(s6.topRightCorner(3, 3).cwiseAbs().maxCoeff(), 0.0);
}

TEST(TaskFrame, RpyMatrixAndItsInverseRoundTrip) {
  // rpy_matrix is Rz(yaw) Ry(pitch) Rx(roll); matrix_rpy gives the angles back, pitch in [-90, 90]
  std::mt19937 random(3);
  std::uniform_real_distribution<double> angle(-179.0, 179.0), pitch(-89.0, 89.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double r = angle(random), p = pitch(random), y = angle(random);
    const Eigen::Matrix3d m = rpy_matrix(r, p, y);
    EXPECT_LT((m - rpy(r, p, y)).cwiseAbs().maxCoeff(), 1e-15);
    const Eigen::Vector3d back = matrix_rpy(m);
    EXPECT_NEAR(back[0], r, 1e-9);
    EXPECT_NEAR(back[1], p, 1e-9);
    EXPECT_NEAR(back[2], y, 1e-9);
  }
  // at pitch 90 only yaw - roll is defined: roll 0 and the same matrix
  const Eigen::Vector3d gimbal = matrix_rpy(rpy(20, 90, 50));
  EXPECT_EQ(gimbal[0], 0.0);
  EXPECT_NEAR(gimbal[1], 90.0, 1e-12);
  EXPECT_LT((rpy(gimbal[0], gimbal[1], gimbal[2]) - rpy(20, 90, 50)).cwiseAbs().maxCoeff(), 1e-12);
  const Eigen::Vector3d down = matrix_rpy(rpy(20, -90, 50));
  EXPECT_LT((rpy(down[0], down[1], down[2]) - rpy(20, -90, 50)).cwiseAbs().maxCoeff(), 1e-12);
}

}  // namespace
}  // namespace mvdc
