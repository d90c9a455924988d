// The joint-space arm model (analysis/arm_model.h) against the task-space one it replaces for
// URDF arms: with a square Jacobian and no posture or orientation term the two are the same
// linear system in coordinates x = J q (closed form), so their poles and margins agree to rounding.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/LU>

#include "analysis/arm_model.h"
#include "analysis/delay_margin.h"
#include "analysis/linearize.h"
#include "analysis/loop_matrices.h"
#include "analysis/loop_model.h"
#include "analysis/robot_at_point.h"
#include "framework/node.h"
#include "scenario/scenario.h"
#include "sim/planar_arm.h"
#include "sim/urdf_chain.h"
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

// The robot state the simulated URDF arm gives the controller at joints q, velocities dq
// (sim/urdf_arm.cc, fill_state; the task axes x, y, z).
RobotState urdf_state(const sim::ScenarioCase& c, const JointVector& q, const JointVector& dq) {
  const sim::UrdfChain& chain = *c.robot.urdf.chain;
  RobotState r;
  r.resize(3, chain.dof());
  r.q = q;
  r.dq = dq;
  const Eigen::Isometry3d pose = chain.tool_link_pose(q);
  const Eigen::Vector3d p = pose * c.robot.urdf.tool_offset;
  const auto J6 = chain.jacobian(q, p);
  r.x = p + c.robot.urdf.base_position;
  r.J = J6.topRows<3>();
  r.dx = r.J * dq;
  r.has_orientation = true;
  r.orientation = Eigen::Quaterniond(pose.linear()).normalized();
  r.J_angular = J6.bottomRows<3>();
  r.angular_velocity = r.J_angular * dq;
  return r;
}

// The Panda's joint-space terms against the impedance node itself: its torque over joint
// positions and velocities about the operating pose, with the reference at the tool (no task
// force there), differentiated numerically, is -J^T K J - K_j and -J^T D J - D_j of the model.
TEST(ArmModel, JointTermsAreTheImpedanceTorqueMapLinearised) {
  sim::ScenarioOptions o;
  o.cases = {"zeta_2"};
  const sim::ScenarioCase c =
      sim::load_scenario(std::string(MVDC_SOURCE_DIR) + "/graphs/paper/panda_damping.yaml", o).front();
  const LinearizedCase lin = linearize(c);
  const GraphNode* impedance = nullptr;
  for (const GraphNode& g : c.graph->nodes())
    if (g.name == "impedance") impedance = &g;
  ASSERT_NE(impedance, nullptr);
  const auto model = impedance->impl->linear_model();
  ASSERT_TRUE(model);
  const JointSpaceGains gains{model->posture_stiffness, model->posture_damping, model->orientation_stiffness,
                              model->orientation_damping};
  ASSERT_TRUE(gains.holds_orientation() && gains.holds_posture());
  const RobotAtPoint robot = robot_at_point(c, lin.op.tool_position, c.graph->axis_names(), gains);
  ASSERT_TRUE(robot.arm);
  const ArmModel& arm = *robot.arm;
  const int n = arm.joints();

  // the node reset at the start pose (its posture and orientation held there)
  const JointVector q_reset = *c.robot.initial_joint_positions, zero = JointVector::Zero(n);
  const RobotState start = urdf_state(c, q_reset, zero);
  std::vector<double> state(impedance->impl->state_size());
  NodeMotion self, ref;
  self.resize(3);
  ref.resize(3);
  ref.x = start.x;
  impedance->impl->reset(ResetContext{start, start.x, &ref}, self, state);
  ref.x = urdf_state(c, robot.q, zero).x;  // the reference at the tool: no task force at the pose
  auto torque = [&](const JointVector& q, const JointVector& dq) {
    const RobotState s = urdf_state(c, q, dq);
    AxisVector F(3);
    JointVector tau(n);
    impedance->impl->command(CommandContext{s, ref, s.x, s.dx, s.J, c.control_period}, state, F, tau);
    return Eigen::VectorXd(tau);
  };
  MatrixXd dtau_dq(n, n), dtau_ddq(n, n);
  constexpr double h = 1e-6;
  for (int j = 0; j < n; ++j) {
    JointVector qp = robot.q, qm = robot.q, vp = zero, vm = zero;
    qp[j] += h;
    qm[j] -= h;
    vp[j] += h;
    vm[j] -= h;
    dtau_dq.col(j) = (torque(qp, zero) - torque(qm, zero)) / (2 * h);
    dtau_ddq.col(j) = (torque(robot.q, vp) - torque(robot.q, vm)) / (2 * h);
  }
  const MatrixXd K = -arm.J.transpose() * model->stiffness * arm.J - arm.Kj;
  const MatrixXd D = -arm.J.transpose() * model->damping * arm.J - arm.Dj;
  EXPECT_LT(relative(dtau_dq, K), 1e-6) << dtau_dq << "\n\n" << K;
  EXPECT_LT(relative(dtau_ddq, D), 1e-6) << dtau_ddq << "\n\n" << D;
  // the joint terms matter: the orientation hold is 60 N*m/rad against a task stiffness of
  // 2000 N/m at lever arms of tenths of a metre
  EXPECT_GT(arm.Kj.norm(), 10.0);
}

}  // namespace
}  // namespace mvdc::analysis
