// `trajectory` against closed forms, through the real path: a graph from inline YAML, a Controller
// and a fake robot. Min-jerk and linear segments, hold, loop, the `goal` input (a quintic from the
// current motion, checked against a quintic solved from its boundary conditions), and a virtual
// layer that follows a min-jerk path in free space exactly (relative coordinates).
#include <cmath>
#include <span>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/LU>

#include "layers/trajectory.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::vec;

constexpr double kT = 0.001;  // control period, s

std::string graph_with(const std::string& axes, const std::string& trajectory, const std::string& extra = "") {
  return fmt::format(R"(
axes: {}
control_period: 0.001
nodes:
  target:
    type: trajectory
{}{}
  impedance:
    type: impedance
    reference: {}
    stiffness: 1000
)",
                     axes, trajectory, extra, extra.empty() ? "target" : "vd");
}

// Steps `controller` until n periods have passed since the reset (it has done `done` of them).
void step_to(Controller& c, const RobotState& robot, long& done, long n) {
  const SensorSignals sensors(static_cast<int>(robot.x.size()));
  for (; done < n; ++done) ASSERT_TRUE(c.step(robot, sensors, kT).ok());
}

// The min-jerk rest-to-rest profile 10 s^3 - 15 s^4 + 6 s^5 of a move h over d, at t.
struct Closed {
  double x, dx, ddx;
};
Closed min_jerk(double h, double d, double t) {
  const double s = t / d;
  return {h * (10 * std::pow(s, 3) - 15 * std::pow(s, 4) + 6 * std::pow(s, 5)),
          h / d * (30 * s * s - 60 * std::pow(s, 3) + 30 * std::pow(s, 4)),
          h / (d * d) * (60 * s - 180 * s * s + 120 * std::pow(s, 3))};
}

TEST(Trajectory, MinJerkMatchesTheClosedFormThenHolds) {
  auto graph = graph_from(graph_with("[x, z]", R"(    start: [0.5, -0.45]
    interpolation: min_jerk
    waypoints:
      - {position: [0.7, -0.4], time: 1.0}
)"));
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.1, 0.1}));  // a start is given: the tool does not matter
  c.reset(robot);
  const NodeMotion& m = c.motion(test::node_index(*graph, "target"));
  EXPECT_EQ(m.x, vec({0.5, -0.45}));
  EXPECT_EQ(m.dx, vec({0.0, 0.0}));
  long done = 0;
  for (long n : {1L, 250L, 500L, 800L, 999L}) {
    step_to(c, robot, done, n);
    const double t = static_cast<double>(n) * kT;
    const Closed x = min_jerk(0.2, 1.0, t), z = min_jerk(0.05, 1.0, t);
    EXPECT_NEAR(m.x[0], 0.5 + x.x, 1e-12) << t;
    EXPECT_NEAR(m.dx[0], x.dx, 1e-12) << t;
    EXPECT_NEAR(m.ddx[0], x.ddx, 1e-12) << t;
    EXPECT_NEAR(m.x[1], -0.45 + z.x, 1e-12) << t;
    EXPECT_NEAR(m.dx[1], z.dx, 1e-12) << t;
    EXPECT_NEAR(m.ddx[1], z.ddx, 1e-12) << t;
    if (n == 500) {
      EXPECT_NEAR(m.dx[0], 1.875 * 0.2, 1e-12);
    }  // the peak speed 1.875 h / d at mid-path
  }
  // hold: exactly the waypoint, at rest, from t = 1 s on
  for (long n : {1000L, 1001L, 3000L}) {
    step_to(c, robot, done, n);
    EXPECT_EQ(m.x, vec({0.7, -0.4}));
    EXPECT_EQ(m.dx, vec({0.0, 0.0}));
    EXPECT_EQ(m.ddx, vec({0.0, 0.0}));
  }
}

TEST(Trajectory, StartsAtTheToolWhenNoStartIsGiven) {
  auto graph = graph_from(graph_with("[x, z]", R"(    waypoints:
      - {position: [0.7, -0.4], duration: 0.5}
)"));
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.45, -0.5}));
  c.reset(robot);
  const NodeMotion& m = c.motion(test::node_index(*graph, "target"));
  EXPECT_EQ(m.x, vec({0.45, -0.5}));
  long done = 0;
  step_to(c, robot, done, 200);
  const Closed x = min_jerk(0.25, 0.5, 0.2), z = min_jerk(0.1, 0.5, 0.2);
  EXPECT_NEAR(m.x[0], 0.45 + x.x, 1e-12);
  EXPECT_NEAR(m.x[1], -0.5 + z.x, 1e-12);
  EXPECT_NEAR(m.ddx[1], z.ddx, 1e-12);
}

TEST(Trajectory, LinearSegmentsByDurationThenHold) {
  auto graph = graph_from(graph_with("[x, z]", R"(    start: [0, 0]
    interpolation: linear
    waypoints:
      - {position: [1, 0], duration: 0.5}
      - {position: [1, 1], duration: 0.25}
)"));
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.0, 0.0}));
  c.reset(robot);
  const NodeMotion& m = c.motion(test::node_index(*graph, "target"));
  EXPECT_EQ(m.dx, vec({2.0, 0.0}));  // the first segment's velocity from t = 0
  long done = 0;
  step_to(c, robot, done, 125);
  EXPECT_NEAR(m.x[0], 0.25, 1e-12);
  EXPECT_NEAR(m.dx[0], 2.0, 1e-12);
  EXPECT_EQ(m.ddx, vec({0.0, 0.0}));
  step_to(c, robot, done, 500);  // at a waypoint: the next segment
  EXPECT_NEAR(m.x[0], 1.0, 1e-12);
  EXPECT_NEAR(m.dx[1], 4.0, 1e-12);
  EXPECT_NEAR(m.dx[0], 0.0, 1e-12);
  step_to(c, robot, done, 625);
  EXPECT_NEAR(m.x[1], 0.5, 1e-12);
  step_to(c, robot, done, 750);  // the end: held, at rest
  EXPECT_EQ(m.x, vec({1.0, 1.0}));
  EXPECT_EQ(m.dx, vec({0.0, 0.0}));
  step_to(c, robot, done, 2000);
  EXPECT_EQ(m.x, vec({1.0, 1.0}));
}

TEST(Trajectory, LoopRunsTheWaypointsAgainFromTheLastOne) {
  // first pass 5 -> 1 over [0, 1] s, 1 -> 0 over [1, 2]; then 0 -> 1 over [2, 3], 1 -> 0 over [3, 4], ...
  auto graph = graph_from(graph_with("[x]", R"(    start: [5]
    loop: true
    waypoints:
      - {position: [1], time: 1}
      - {position: [0], time: 2}
)"));
  Controller c(graph, 1);
  const RobotState robot = fake_robot(vec({0.0}));
  c.reset(robot);
  const NodeMotion& m = c.motion(test::node_index(*graph, "target"));
  long done = 0;
  step_to(c, robot, done, 400);
  EXPECT_NEAR(m.x[0], 5.0 + min_jerk(-4.0, 1.0, 0.4).x, 1e-12);
  step_to(c, robot, done, 2000);
  EXPECT_NEAR(m.x[0], 0.0, 1e-12);
  step_to(c, robot, done, 2500);
  EXPECT_NEAR(m.x[0], 0.5, 1e-12);
  EXPECT_NEAR(m.dx[0], min_jerk(1.0, 1.0, 0.5).dx, 1e-12);
  step_to(c, robot, done, 3250);
  EXPECT_NEAR(m.x[0], 1.0 + min_jerk(-1.0, 1.0, 0.25).x, 1e-12);
  EXPECT_NEAR(m.ddx[0], min_jerk(-1.0, 1.0, 0.25).ddx, 1e-12);
  step_to(c, robot, done, 10700);  // the fifth cycle, as the others: 0 -> 1 over [10, 11] s
  EXPECT_NEAR(m.x[0], min_jerk(1.0, 1.0, 0.7).x, 1e-12);
  step_to(c, robot, done, 11300);
  EXPECT_NEAR(m.x[0], 1.0 + min_jerk(-1.0, 1.0, 0.3).x, 1e-12);
}

// The quintic x(t) = sum c_k t^k with x, x', x'' = (x0, v0, a0) at 0 and (g, 0, 0) at d, solved
// from its six boundary conditions.
Eigen::Matrix<double, 6, 1> quintic(double x0, double v0, double a0, double g, double d) {
  Eigen::Matrix<double, 6, 6> A = Eigen::Matrix<double, 6, 6>::Zero();
  A(0, 0) = 1;
  A(1, 1) = 1;
  A(2, 2) = 2;
  for (int k = 0; k < 6; ++k) {
    A(3, k) = std::pow(d, k);
    A(4, k) = k >= 1 ? k * std::pow(d, k - 1) : 0.0;
    A(5, k) = k >= 2 ? k * (k - 1) * std::pow(d, k - 2) : 0.0;
  }
  Eigen::Matrix<double, 6, 1> b;
  b << x0, v0, a0, g, 0, 0;
  return A.fullPivLu().solve(b);
}
Closed eval(const Eigen::Matrix<double, 6, 1>& c, double t) {
  Closed out{0, 0, 0};
  for (int k = 0; k < 6; ++k) {
    out.x += c[k] * std::pow(t, k);
    if (k >= 1) out.dx += k * c[k] * std::pow(t, k - 1);
    if (k >= 2) out.ddx += k * (k - 1) * c[k] * std::pow(t, k - 2);
  }
  return out;
}

const char* kMidPath = R"(    start: [0.5, -0.45]
    waypoints:
      - {position: [0.7, -0.4], time: 1.0}
)";

TEST(Trajectory, GoalReplansFromTheCurrentMotionContinuously) {
  auto graph = graph_from(graph_with("[x, z]", kMidPath));
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.5, -0.45}));
  c.reset(robot);
  const InputId goal = c.input_id("target.goal");
  ASSERT_EQ(graph->inputs()[static_cast<std::size_t>(goal.index)].decl.size, 3);
  const NodeMotion& m = c.motion(test::node_index(*graph, "target"));
  long done = 0;
  step_to(c, robot, done, 300);  // mid-path: moving and accelerating
  const NodeMotion before = m;
  ASSERT_GT(std::abs(before.dx[0]), 0.1);
  ASSERT_GT(std::abs(before.ddx[0]), 0.1);
  const double g[3] = {0.55, -0.5, 0.4};  // back and down, in 0.4 s
  EXPECT_FALSE(c.set_input(goal, g, 0.1)) << "a goal carries its own duration: it cannot be ramped";
  EXPECT_FALSE(c.set_input(goal, std::span<const double>(g, 2))) << "a goal is [x, z, duration]";
  ASSERT_TRUE(c.set_input(goal, g));
  const Eigen::Matrix<double, 6, 1> qx = quintic(before.x[0], before.dx[0], before.ddx[0], g[0], g[2]);
  const Eigen::Matrix<double, 6, 1> qz = quintic(before.x[1], before.dx[1], before.ddx[1], g[1], g[2]);
  // the new segment starts from x, dx, ddx of the switch: its first periods continue them
  for (long k = 1; k <= 400; ++k) {
    step_to(c, robot, done, 300 + k);
    const double t = static_cast<double>(k) * kT;
    const Closed x = eval(qx, t), z = eval(qz, t);
    EXPECT_NEAR(m.x[0], x.x, 1e-12) << t;
    EXPECT_NEAR(m.dx[0], x.dx, 1e-11) << t;
    EXPECT_NEAR(m.ddx[0], x.ddx, 1e-9) << t;
    EXPECT_NEAR(m.x[1], z.x, 1e-12) << t;
    EXPECT_NEAR(m.dx[1], z.dx, 1e-11) << t;
    EXPECT_NEAR(m.ddx[1], z.ddx, 1e-9) << t;
    if (k == 1) {
      // one period after the switch every quantity moved by O(T) only (no jump): x by about
      // dx T, dx by about ddx T, ddx by about the new segment's initial jerk 6 c3 times T
      EXPECT_LT(std::abs(m.x[0] - before.x[0]), 1.01 * std::abs(before.dx[0]) * kT + 1e-6 * kT);
      EXPECT_LT(std::abs(m.dx[0] - before.dx[0]), 1.1 * std::abs(before.ddx[0]) * kT + 1e-3 * kT);
      EXPECT_LT(std::abs(m.ddx[0] - before.ddx[0]), 1.1 * std::abs(6.0 * qx[3]) * kT);
    }
  }
  // then it holds the goal at rest, exactly
  step_to(c, robot, done, 2000);
  EXPECT_EQ(m.x, vec({0.55, -0.5}));
  EXPECT_EQ(m.dx, vec({0.0, 0.0}));
  EXPECT_EQ(m.ddx, vec({0.0, 0.0}));
  // reset returns to the path of the file
  c.reset(robot);
  done = 0;
  step_to(c, robot, done, 1500);
  EXPECT_EQ(m.x, vec({0.7, -0.4}));
}

TEST(Trajectory, GoalWithoutPositiveDurationIsIgnored) {
  auto graph = graph_from(graph_with("[x, z]", kMidPath));
  Controller a(graph, 2), b(graph, 2);
  const RobotState robot = fake_robot(vec({0.5, -0.45}));
  a.reset(robot);
  b.reset(robot);
  long done_a = 0, done_b = 0;
  step_to(a, robot, done_a, 300);
  step_to(b, robot, done_b, 300);
  const double zero[3] = {0.55, -0.5, 0.0}, negative[3] = {0.55, -0.5, -1.0};
  EXPECT_TRUE(b.set_input(b.input_id("target.goal"), zero));
  step_to(b, robot, done_b, 301);
  EXPECT_TRUE(b.set_input(b.input_id("target.goal"), negative));
  step_to(a, robot, done_a, 1200);
  step_to(b, robot, done_b, 1200);
  const int t = test::node_index(*graph, "target");
  EXPECT_TRUE(test::bitwise_equal(a.motion(t).x, b.motion(t).x));
}

// Free space (no virtual force acts): a layer that starts on its reference keeps e = 0 and so
// follows the min-jerk path exactly; one that starts 1 cm off obeys M e'' + D e' + K e = 0 about
// the moving path, whatever the path does (relative coordinates).
std::string layered(const char* initial, const char* integrator) {
  return graph_with("[x, z]", kMidPath,
                    fmt::format(R"(  vd:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 3
    integrator: {}
    initial: {}
    virtual_forces:
      - type: delayed_external_force
)",
                                integrator, initial));
}

TEST(Trajectory, VirtualLayerFollowsAMinJerkPathExactlyInFreeSpace) {
  auto graph = graph_from(layered("reference", "semi_implicit_euler"));
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.5, -0.45}));
  c.reset(robot);
  const int vd = test::node_index(*graph, "vd"), target = test::node_index(*graph, "target");
  long done = 0;
  double worst = 0.0;
  for (long n = 1; n <= 1500; ++n) {
    step_to(c, robot, done, n);
    const double t = static_cast<double>(n) * kT;
    const Closed x = min_jerk(0.2, 1.0, std::min(t, 1.0)), z = min_jerk(0.05, 1.0, std::min(t, 1.0));
    worst = std::max({worst, std::abs(c.motion(vd).x[0] - 0.5 - x.x), std::abs(c.motion(vd).x[1] + 0.45 - z.x),
                      std::abs(c.motion(vd).dx[0] - x.dx), std::abs(c.motion(vd).ddx[1] - z.ddx)});
    const auto e = test::node_state(c, "vd");
    EXPECT_EQ(e[0], 0.0);
    EXPECT_EQ(e[1], 0.0);
    EXPECT_EQ(c.motion(vd).x, c.motion(target).x);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Trajectory, VirtualLayerOffThePathConvergesAsTheFreeResponse) {
  // overdamped free response of e'' + 2 zeta wn e' + wn^2 e = 0 from e(0) = e0, e'(0) = 0
  auto graph = graph_from(layered("tool", "exact"));
  Controller c(graph, 2);
  const double e0 = 0.01;
  const RobotState robot = fake_robot(vec({0.5 + e0, -0.45}));
  c.reset(robot);
  const int vd = test::node_index(*graph, "vd"), target = test::node_index(*graph, "target");
  const double wn = std::sqrt(500.0), zeta = 3.0, root = std::sqrt(zeta * zeta - 1.0);
  const double r1 = -wn * (zeta - root), r2 = -wn * (zeta + root);
  const double a = -r2 * e0 / (r1 - r2), b = e0 - a;
  long done = 0;
  double worst = 0.0;
  for (long n = 1; n <= 1500; ++n) {
    step_to(c, robot, done, n);
    const double t = static_cast<double>(n) * kT;
    const double e = a * std::exp(r1 * t) + b * std::exp(r2 * t);
    worst = std::max({worst, std::abs(c.motion(vd).x[0] - c.motion(target).x[0] - e),
                      std::abs(c.motion(vd).x[1] - c.motion(target).x[1])});
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(Trajectory, GraphPrinterAndAnalysisSeeTheLastWaypoint) {
  auto graph = graph_from(graph_with("[x, z]", kMidPath));
  const Node& node = *graph->nodes()[static_cast<std::size_t>(test::node_index(*graph, "target"))].impl;
  const auto model = node.linear_model();
  ASSERT_TRUE(model.has_value());
  EXPECT_EQ(model->kind, NodeLinearModel::Kind::kFixedPoint);
  EXPECT_EQ(model->position, vec({0.7, -0.4}));
  const auto derived = node.derived_values();
  ASSERT_EQ(derived.size(), 2u);
  EXPECT_EQ(derived[0].second, "[0.5, -0.45]");
  EXPECT_EQ(derived[1].second, "[0.7, -0.4] at 1 s");
}

}  // namespace
}  // namespace mvdc
