// Real-time with a task frame: the rotation in (robot state, task inertia, sensed force) and out
// (the task force) allocates nothing. Its own executable: it links the counting allocator.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

const char* kFramed = R"(
axes: [x, y, z]
task_frame:
  rpy: [10, 20, 30]
nodes:
  target:
    type: target
    position: [0.3, 0.3, 0.25]
  force_control:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: force_error_integral
        gain: [0, 0, 20]
        desired_force: [0, 0, 10]
  admittance:
    type: virtual_dynamics
    reference: force_control
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
        dead_time: 0.01
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    orientation_stiffness: 50
    posture_stiffness: 1
)";

TEST(TaskFrameRealtime, StepWithARotatedFrameAllocatesNothing) {
  auto graph = test::graph_from(kFramed);
  ASSERT_TRUE(graph->task_frame().rotated);
  const int joints = 7;
  std::vector<RobotState> robots;
  std::vector<SensorSignals> sensors;
  for (int k = 0; k < 5000; ++k) {
    RobotState r = test::fake_robot(test::vec({0.3, 0.3, 0.3}), joints);
    for (int a = 0; a < 3; ++a) {
      r.x[a] = 0.3 + 0.01 * std::sin(0.003 * k + a);
      r.dx[a] = 0.03 * std::cos(0.003 * k + a);
    }
    for (int j = 0; j < joints; ++j) r.J(j % 3, j) += 0.1 * std::sin(j + 0.001 * k);
    r.has_orientation = true;
    for (int j = 0; j < joints; ++j) r.J_angular(j % 3, j) = 1.0;
    r.has_task_inertia = true;
    r.task_inertia = AxisMatrix::Identity(3, 3) * (2.0 + std::sin(0.001 * k));
    robots.push_back(r);
    SensorSignals s(3);
    s.force[2] = (k / 500) % 2 ? 0.02 * (k % 500) : 0.0;
    s.force[0] = 0.5 * std::sin(0.01 * k);
    sensors.push_back(s);
  }
  Controller controller(graph, joints);
  controller.reset(robots.front());
  std::uint32_t faults = 0;
  const test::AllocationCount count;
  for (std::size_t k = 0; k < robots.size(); ++k) faults |= controller.step(robots[k], sensors[k], 0.001).faults;
  EXPECT_EQ(count.news(), 0u);
  EXPECT_EQ(count.mallocs(), 0u);
  EXPECT_EQ(faults, kFaultNone);
}

}  // namespace
}  // namespace mvdc
