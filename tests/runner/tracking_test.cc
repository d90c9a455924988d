// Moving references in the closed loop (docs/tasks.md, "Moving references"): the simulated arms'
// task-space inertia, the tracking-error metrics, and the track_in_air scenario's tracking.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/Cholesky>
#include <Eigen/LU>

#include "runner/closed_loop.h"
#include "runner/metric_recorder.h"
#include "runner/runner.h"
#include "sim/planar_arm.h"
#include "sim/simulation.h"
#include "sim/urdf_chain.h"
#include "test_paths.h"
#include "tests/support/metrics.h"

namespace mvdc::sim {
namespace {

using test::metric;

TEST(TaskInertia, PlanarArmMatchesTheClosedFormAtOnePose) {
  // the paper's arm (l = 0.5 m, m = 1 kg, COM mid-link, I = m l^2 / 12) at q = (0.3, -1.2)
  World world(Eigen::Vector3d::Zero());
  PlanarArm arm(world);
  const double q1 = 0.3, q2 = -1.2;
  JointVector q(2), dq = JointVector::Zero(2);
  q << q1, q2;
  arm.set_joint_state(q, dq);
  RobotState state;
  arm.fill_state(state);
  ASSERT_TRUE(state.has_task_inertia);
  // M = [[5/12 + cos q2 / 4, 1/12 + cos q2 / 8], [1/12 + cos q2 / 8, 1/12]] kg m^2
  Eigen::Matrix2d M;
  M << 5.0 / 12.0 + std::cos(q2) / 4.0, 1.0 / 12.0 + std::cos(q2) / 8.0, 1.0 / 12.0 + std::cos(q2) / 8.0, 1.0 / 12.0;
  Eigen::Matrix2d J;  // d(x, z)/dq, x = l1 c1 + l2 c12, z = -(l1 s1 + l2 s12)
  J << -0.5 * std::sin(q1) - 0.5 * std::sin(q1 + q2), -0.5 * std::sin(q1 + q2),
      -0.5 * std::cos(q1) - 0.5 * std::cos(q1 + q2), -0.5 * std::cos(q1 + q2);
  const Eigen::Matrix2d lambda = J.inverse().transpose() * M * J.inverse();  // (J M^-1 J^T)^-1
  for (int r = 0; r < 2; ++r)
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(state.task_inertia(r, k), lambda(r, k), 1e-12) << r << k;
}

TEST(TaskInertia, PlanarArmAcceleratesAsItsTaskInertiaSays) {
  // at rest, without gravity: a task force F through tau = J^T F gives ddx = Lambda^-1 F (Bullet)
  SimulationConfig config;
  config.gravity = Eigen::Vector3d::Zero();
  config.substeps = 10;
  PlanarArmParams params;
  params.gravity_compensation = false;
  Simulation sim(config, params);
  JointVector q(2);
  q << 0.3, -1.2;
  sim.set_joint_state(q, JointVector::Zero(2));
  RobotState s0;
  sim.fill_state(s0);
  const Eigen::Vector2d F(2.0, -1.0);  // N
  const Eigen::Vector2d tau = s0.J.transpose() * F;
  sim.advance(JointVector(tau));
  RobotState s1;
  sim.fill_state(s1);
  const Eigen::Vector2d predicted = s0.task_inertia.inverse() * F;  // m/s^2
  const Eigen::Vector2d measured = s1.dx / config.control_dt;
  EXPECT_NEAR(measured[0], predicted[0], 0.01 * predicted.norm());
  EXPECT_NEAR(measured[1], predicted[1], 0.01 * predicted.norm());
}

TEST(TaskInertia, UrdfArmFillsItFromTheChainsMassMatrix) {
  const ScenarioCase c = load_scenario(test::source_path("graphs/paper/panda_damping.yaml"), {}).front();
  ClosedLoop loop(c);  // the robot's state at the start
  const RobotState& r = loop.robot();
  ASSERT_TRUE(r.has_task_inertia);
  const Eigen::MatrixXd M = c.robot.urdf.chain->mass_matrix(r.q);
  const Eigen::MatrixXd J = r.J;
  const Eigen::MatrixXd lambda = (J * M.inverse() * J.transpose()).inverse();
  ASSERT_EQ(r.task_inertia.rows(), J.rows());
  EXPECT_LT((Eigen::MatrixXd(r.task_inertia) - lambda).norm(), 1e-9 * lambda.norm());
  EXPECT_LT((r.task_inertia - r.task_inertia.transpose()).norm(), 1e-9 * lambda.norm());
  EXPECT_GT(Eigen::MatrixXd(r.task_inertia).llt().info() == Eigen::Success ? 1 : 0, 0);  // positive definite
}

TEST(TrackingMetrics, LargestAndRootMeanSquareDistance) {
  MetricSeries s;
  for (double e : {0.001, 0.003, 0.002}) {
    s.t.push_back(static_cast<double>(s.t.size()) * 0.001);
    s.force.push_back(0.0);
    s.sensed_force.push_back(0.0);
    s.position.push_back(0.0);
    s.tracking_error.push_back(e);
  }
  const Metrics m = compute_metrics(s, MetricsInput{});
  EXPECT_DOUBLE_EQ(metric(m, "tracking_error_max"), 0.003);
  EXPECT_DOUBLE_EQ(metric(m, "tracking_error_rms"), std::sqrt(14e-6 / 3.0));
  s.tracking_error.clear();
  EXPECT_TRUE(std::isnan(metric(compute_metrics(s, MetricsInput{}), "tracking_error_max")));
}

TEST(TrackInAir, TheToolFollowsTheMinJerkPathWithinTwoMillimetres) {
  const ScenarioCase c = load_scenario(test::source_path("graphs/tasks/track_in_air.yaml"), {}).front();
  ClosedLoop loop(c);
  MetricRecorder metrics(loop);
  loop.add_observer(metrics);
  ASSERT_TRUE(loop.run());
  ASSERT_EQ(loop.tracked_node(), c.graph->find("target"));
  const auto& e = metrics.series().tracking_error;
  ASSERT_EQ(e.size(), 2000u);
  EXPECT_LT(e[0], 1e-12);  // the path starts at the tool
  const Metrics m = metrics.metrics();
  const double max = metric(m, "tracking_error_max");
  EXPECT_LT(max, 0.002);
  EXPECT_GT(max, 1e-4);  // the impedance tracks with a small lag, not exactly
  // the largest error falls while the path moves, and the tool settles on the held end
  std::size_t worst = 0;
  for (std::size_t i = 0; i < e.size(); ++i)
    if (e[i] > e[worst]) worst = i;
  EXPECT_LT(metrics.series().t[worst], 1.0);
  EXPECT_LT(e.back(), 1e-5);
  EXPECT_NEAR(loop.robot().x[0], 0.7, 1e-5);
  EXPECT_NEAR(loop.robot().x[1], -0.4, 1e-5);
  EXPECT_EQ(metric(m, "contact_losses"), 0.0);
}

}  // namespace
}  // namespace mvdc::sim
