// Real-time: the paper's MVDFC chain ending in a joint_position_command, with its joint position
// and speed limits acting, steps without a heap allocation. Its own executable: it links the
// counting allocator (tests/support/counting_allocator.h); suite `Realtime`, which the sanitizer
// run leaves out.
#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

TEST(Realtime, JointPositionCommandStepsAllocateNothing) {
  auto graph = test::graph_from(R"(
axes: [x, z]
control_period: 0.001
nodes:
  target: {type: target, position: [0.6, -0.505]}
  force_control:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping_ratio: 3
    virtual_forces: [{type: force_error_integral, gain: [0, 20], desired_force: [0, 10]}]
  admittance:
    type: virtual_dynamics
    reference: force_control
    stiffness: 500
    damping_ratio: 3
    virtual_forces: [{type: delayed_external_force, dead_time: 0.01}]
  command:
    type: joint_position_command
    reference: admittance
    joint_lower: [-1, -1, -1]
    joint_upper: [0.05, 1, 1]
    max_joint_speed: 0.05
)");
  Controller controller(graph, 3);
  RobotState robot = test::fake_robot(test::vec({0.5, -0.45}), 3);
  robot.J << 1.0, 0.0, 0.5, 0.0, 1.0, 0.2;
  SensorSignals sensors(2);
  controller.reset(robot);
  std::uint32_t limits = 0;
  const test::AllocationCount count;
  for (int k = 0; k < 3000; ++k) {
    sensors.force[1] = k > 1000 ? 8.0 : 0.0;
    const ControlOutput& out = controller.step(robot, sensors, 0.001);
    ASSERT_TRUE(out.ok());
    limits |= out.limits;
  }
  EXPECT_EQ(count.news(), 0u);
  EXPECT_EQ(count.mallocs(), 0u);
  EXPECT_EQ(limits, kLimitJointPosition | kLimitJointSpeed) << "both limits acted inside the counted steps";
}

}  // namespace
}  // namespace mvdc
