// Real-time: a graph whose reference is a looping `trajectory`, with `goal` inputs set between the
// steps, steps without a heap allocation. Its own executable: it links the counting allocator
// (tests/support/counting_allocator.h); suite `Realtime`, which the sanitizer run leaves out.
#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

TEST(Realtime, TrajectoryStepsAndGoalsAllocateNothing) {
  auto graph = test::graph_from(R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: trajectory
    loop: true
    waypoints:
      - {position: [0.7, -0.4], duration: 0.3}
      - {position: [0.5, -0.45], duration: 0.2}
  vd:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: vd
    stiffness: 5000
)");
  Controller controller(graph, 2);
  const RobotState robot = test::fake_robot(test::vec({0.5, -0.45}));
  const SensorSignals sensors(2);
  controller.reset(robot);
  const InputId goal = controller.input_id("target.goal");
  const double g[3] = {0.6, -0.42, 0.25};
  const test::AllocationCount count;
  for (int k = 0; k < 3000; ++k) {
    if (k == 1700) {
      ASSERT_TRUE(controller.set_input(goal, g));
    }
    ASSERT_TRUE(controller.step(robot, sensors, 0.001).ok());
  }
  EXPECT_EQ(count.news(), 0u);
  EXPECT_EQ(count.mallocs(), 0u);
  EXPECT_EQ(controller.motion(0).x, test::vec({0.6, -0.42}));
}

}  // namespace
}  // namespace mvdc
