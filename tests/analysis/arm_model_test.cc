// The joint-space arm model (sim/analysis/arm_model.h) against the task-space one it replaces for
// URDF arms: with a square Jacobian and no posture or orientation term the two are the same
// linear system in coordinates x = J q (closed form), so their poles and margins agree to rounding.
#include <cmath>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "sim/analysis/arm_model.h"
#include "sim/analysis/delay_margin.h"
#include "sim/analysis/linearize.h"
#include "sim/analysis/loop_matrices.h"
#include "sim/analysis/loop_model.h"
#include "sim/analysis/robot_at_point.h"
#include "sim/planar_arm.h"
#include "sim/runner/scenario.h"
#include "sim/world.h"

namespace mvdc::analysis {
namespace {

using Eigen::MatrixXd;

double relative(const MatrixXd& a, const MatrixXd& b) { return (a - b).norm() / std::max(1.0, b.norm()); }

// The paper's planar arm at its operating point, with friction B on its joints: the task-space
// model (Linv = J M^-1 J^T, task damping Jbar^T B Jbar with Jbar = J^-1 for a square J) and the
// joint-space one (M, J, B).
TEST(ArmModel, SquareJacobianWithoutJointTermsIsTheTaskSpaceModel) {
  sim::ScenarioOptions o;
  o.cases = {"zeta_2"};
  const sim::ScenarioCase c =
      sim::load_scenario(std::string(MVDC_SOURCE_DIR) + "/graphs/paper/damping_sweep.yaml", o).front();
  const LinearizedCase lin = linearize(c);
  const auto axes = c.graph->axis_names();
  const RobotAtPoint robot = robot_at_point(c, lin.op.tool_position, axes);
  sim::World world(c.gravity);
  const sim::PlanarArm planar(world, c.robot.arm);
  const Eigen::Matrix2d J = planar.jacobian(Eigen::Vector2d(robot.q));
  const Eigen::Matrix2d M = planar_mass_matrix(c.robot.arm, robot.q[1]);
  const Eigen::Vector2d B(0.8, 0.3);  // N*m*s/rad

  LoopModel task = read_loop_model(*c.graph, c.control_period);
  task.substeps = 3;  // the physics substeps too
  task.sensor_tau = 0.005;
  task.sensor_alpha = -std::expm1(-c.control_period / task.sensor_tau);
  const Eigen::Vector2d n = lin.op.normal;
  task.Kenv = 5000.0 * n * n.transpose();
  task.Denv = 20.0 * n * n.transpose();
  task.Linv = J * M.inverse() * J.transpose();
  task.Drobot = J.inverse().transpose() * B.asDiagonal() * J.inverse();
  LoopModel joint = task;
  joint.arm = ArmModel{M, J, MatrixXd::Zero(2, 2), MatrixXd::Zero(2, 2), B, {"shoulder", "elbow"}};

  const LinearLoop lt = loop_matrices(task, *c.graph, axes), lj = loop_matrices(joint, *c.graph, axes);
  ASSERT_EQ(lt.A.rows(), lj.A.rows());
  // x = J q, v = J dq, every other state the same: T = diag(J, J, I)
  const auto N = lt.A.rows();
  MatrixXd T = MatrixXd::Identity(N, N);
  T.block(0, 0, 2, 2) = J;
  T.block(2, 2, 2, 2) = J;
  const MatrixXd Ti = T.inverse();
  EXPECT_LT(relative(T * lj.A * Ti, lt.A), 1e-12);
  EXPECT_LT(relative(T * lj.B, lt.B), 1e-12);
  EXPECT_LT(relative(lj.C * Ti, lt.C), 1e-12);
  EXPECT_LT(relative(T * lj.Phi * Ti, lt.Phi), 1e-12);
  EXPECT_LT(relative(T * lj.Gamma, lt.Gamma), 1e-12);
  EXPECT_LT(relative(lj.Cd * Ti, lt.Cd), 1e-12);

  const DelayMargin ct = continuous_delay_margin(lt.A, lt.B, lt.C), cj = continuous_delay_margin(lj.A, lj.B, lj.C);
  const DelayMargin dt = discrete_delay_margin(lt.Phi, lt.Gamma, lt.Cd, c.control_period);
  const DelayMargin dj = discrete_delay_margin(lj.Phi, lj.Gamma, lj.Cd, c.control_period);
  ASSERT_EQ(dt.kind, DelayMargin::Kind::kFinite);
  ASSERT_EQ(dj.kind, DelayMargin::Kind::kFinite);
  EXPECT_NEAR(cj.margin, ct.margin, 1e-9 * ct.margin);
  EXPECT_NEAR(dj.margin, dt.margin, 1e-9 * dt.margin);
  // the friction is in both: without it the margin moves
  LoopModel frictionless = joint;
  frictionless.arm->friction.setZero();
  const LinearLoop lf = loop_matrices(frictionless, *c.graph, axes);
  EXPECT_GT(std::abs(discrete_delay_margin(lf.Phi, lf.Gamma, lf.Cd, c.control_period).margin - dt.margin), 1e-5);

  // the joint states are named by joint and on no one axis; the tool's coordinates map them
  EXPECT_EQ(lj.state_names[0], "q.shoulder");
  EXPECT_EQ(lj.state_names[3], "dq.elbow");
  EXPECT_EQ(lj.state_axis[0], -1);
  EXPECT_EQ(lj.state_names[4], lt.state_names[4]);
  ASSERT_EQ(lj.task_rows.rows(), 4);
  EXPECT_LT(relative(lj.task_rows * Ti, MatrixXd::Identity(4, N)), 1e-12);
  EXPECT_LT(relative(lj.task_rows * lj.task_cols, MatrixXd::Identity(4, 4)), 1e-12);
  EXPECT_EQ(lj.task_row_axis, (std::vector<int>{0, 1, 0, 1}));
  EXPECT_TRUE(lt.task_rows.size() == 0);
}

}  // namespace
}  // namespace mvdc::analysis
