// The Panda simulation's step allocates nothing: the URDF arm's state (forward kinematics, the
// Jacobians, the mass matrix and the task inertia), its gravity compensation, friction and torque
// limits, Bullet's multibody step, the force sensor, the controller and the metrics' recorder (an
// observer of the loop), over whole control periods of graphs/tasks/panda_wiping.yaml (pressing
// and sliding along the circle), of graphs/tasks/panda_position_interface.yaml (the joint
// position servo), of graphs/tasks/panda_pad.yaml (a disc tool's penalty points) and of
// graphs/tasks/panda_orientation_track.yaml (a trajectory that turns the tool). Its own executable: it
// links the counting allocator. And UrdfArm::fill_state alone: allocation-free, with the task
// inertia bit for bit the damped inverse of J M^-1 J^T evaluated as one MatrixXd expression, both
// away from a singular pose and within the damping (a stretched-out 2-link URDF arm).
#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "framework/singularity.h"
#include "runner/closed_loop.h"
#include "runner/metric_recorder.h"
#include "scenario/scenario.h"
#include "sim/urdf_arm.h"
#include "sim/world.h"
#include "tests/support/counting_allocator.h"

namespace mvdc::sim {
namespace {

// Steps [warm_up, warm_up + counted) of every case of a scenario: no allocation, no fault, and the
// tool pressing on the workpiece's top face (z = 0.42 m), or with `in_air` touching nothing.
void expect_steps_allocate_nothing(const std::string& scenario, int warm_up, int counted, bool in_air = false) {
  const std::vector<ScenarioCase> cases =
      load_scenario(std::string(MVDC_SOURCE_DIR) + "/" + scenario, ScenarioOptions{});
  ASSERT_FALSE(cases.empty());
  for (const ScenarioCase& c : cases) {
    ClosedLoop loop(c);
    MetricRecorder metrics(loop);  // its series reserved here, for the whole run
    loop.add_observer(metrics);
    // warm-up: the contact pools, the broadphase and the trajectory fill in the first steps
    for (int i = 0; i < warm_up; ++i) loop.step();
    ASSERT_GE(loop.steps() - loop.steps_done(), counted) << c.name;
    double z = 0.0;
    test::AllocationCount count;
    for (int i = 0; i < counted; ++i) {
      loop.step();
      z += loop.robot().x[2];
    }
    EXPECT_EQ(count.news(), 0u) << scenario << " " << c.name;
    EXPECT_EQ(count.mallocs(), 0u) << scenario << " " << c.name;
    EXPECT_EQ(loop.fault_steps(), 0) << c.name;
    EXPECT_EQ(metrics.series().t.size(), static_cast<std::size_t>(warm_up + counted)) << c.name;
    EXPECT_EQ(metrics.series().position.back(), loop.tool_position()[metrics.axis()]) << c.name;
    EXPECT_EQ(loop.in_contact(), !in_air) << c.name;
    if (!in_air) {
      EXPECT_NEAR(z / counted, 0.42, 0.005) << c.name;  // m: the tool point at the face (pressed in)
    }
  }
}

// the torque interface: pressing 10 N, then sliding around the circle (2.5 s to 4.5 s)
TEST(PandaRealtime, WipingStepsAllocateNothingAfterWarmUp) {
  expect_steps_allocate_nothing("graphs/tasks/panda_wiping.yaml", 2500, 2000);
}

// the position interface: the joint position servo's mass matrix each step (1.5 s to 3 s)
TEST(PandaRealtime, PositionInterfaceStepsAllocateNothingAfterWarmUp) {
  expect_steps_allocate_nothing("graphs/tasks/panda_position_interface.yaml", 1500, 1500);
}

// a pad instead of a tool point: its 17 penalty points turn with the tool frame (1.5 s to 2.5 s)
TEST(PandaRealtime, PadStepsAllocateNothingAfterWarmUp) {
  expect_steps_allocate_nothing("graphs/tasks/panda_pad.yaml", 1500, 1000);
}

// a trajectory's orientations followed by the impedance, through the hemisphere crossing (2 s to 4.5 s)
TEST(PandaRealtime, OrientationTrackStepsAllocateNothingAfterWarmUp) {
  expect_steps_allocate_nothing("graphs/tasks/panda_orientation_track.yaml", 2000, 2500, /*in_air=*/true);
}

// fill_state at (q, 0) twice (the first sizes the state): the second call allocates nothing, and its
// task inertia has the bits of damped_spd_inverse(MatrixXd(J M^-1 J^T)), the expression the arm
// evaluated before its workspace. Returns A's smallest eigenvalue, 1/kg.
double expect_fill_state_allocates_nothing(const UrdfArmParams& params, const JointVector& q) {
  World world;
  UrdfArm arm(world, params);
  arm.set_joint_state(q, JointVector::Zero(q.size()));
  RobotState s;
  arm.fill_state(s);
  const test::AllocationCount count;
  arm.fill_state(s);
  const std::uint64_t news = count.news(), mallocs = count.mallocs();
  EXPECT_EQ(news, 0u);
  EXPECT_EQ(mallocs, 0u);
  const Eigen::MatrixXd M = arm.chain().mass_matrix(s.q);
  const Eigen::MatrixXd Jt = s.J;
  const Eigen::MatrixXd A = Jt * M.llt().solve(Jt.transpose());
  const Eigen::MatrixXd expected = damped_spd_inverse(A, kTaskInertiaThreshold);
  EXPECT_EQ(s.task_inertia.rows(), A.rows());
  EXPECT_EQ(s.task_inertia.cols(), A.cols());
  EXPECT_EQ(0, std::memcmp(s.task_inertia.data(), expected.data(), sizeof(double) * A.size())) << s.task_inertia << "\n"
                                                                                               << expected;
  EXPECT_TRUE(s.has_task_inertia);
  return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(A).eigenvalues()[0];
}

TEST(PandaRealtime, FillStateAllocatesNothingAndKeepsTheTaskInertiasBits) {
  UrdfArmParams panda;
  panda.chain = UrdfChain::load(std::string(MVDC_SOURCE_DIR) + "/models/panda/panda.urdf", "panda_hand");
  panda.tool_offset = Eigen::Vector3d(0, 0, 0.1034);
  JointVector ready(7);
  ready << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  EXPECT_GT(expect_fill_state_allocates_nothing(panda, ready), kTaskInertiaThreshold);  // undamped

  // two 1 kg links of 0.5 m in the x-z plane (joints about y), nearly and fully stretched out: the
  // tool's speed along the arm goes with sin q2, A's eigenvalue along it below the threshold (damped)
  const std::filesystem::path urdf =
      std::filesystem::temp_directory_path() / ("mvdc_panda_realtime_" + std::to_string(::getpid()) + ".urdf");
  std::ofstream(urdf) << R"(<?xml version="1.0"?>
<robot name="two_link">
  <link name="base"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="l1"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/></joint>
  <link name="l1"><inertial><origin xyz="0 0 0.25"/><mass value="1"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.001"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="l1"/><child link="l2"/><origin xyz="0 0 0.5"/><axis xyz="0 1 0"/>
    <limit lower="-3" upper="3" effort="100" velocity="5"/></joint>
  <link name="l2"><inertial><origin xyz="0 0 0.25"/><mass value="1"/><inertia ixx="0.02" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.001"/></inertial></link>
  <joint name="tip" type="fixed"><parent link="l2"/><child link="tool"/><origin xyz="0 0 0.5"/></joint>
  <link name="tool"/>
</robot>)";
  UrdfArmParams two_link;
  two_link.chain = UrdfChain::load(urdf.string(), "tool");
  std::filesystem::remove(urdf);
  two_link.task_axes = {"x", "z"};
  JointVector q(2);
  q << 0.3, 0.02;  // 1.1 deg short of stretched: s = 6.1e-4 1/kg, within the damping's ramp
  const double s = expect_fill_state_allocates_nothing(two_link, q);
  EXPECT_GT(s, 0.5 * kTaskInertiaThreshold);
  EXPECT_LT(s, kTaskInertiaThreshold);
  q[1] = 0.0;  // stretched: s = 0 (to rounding), the inverse's 0 along z
  EXPECT_LT(std::abs(expect_fill_state_allocates_nothing(two_link, q)), 1e-12);
}

}  // namespace
}  // namespace mvdc::sim
