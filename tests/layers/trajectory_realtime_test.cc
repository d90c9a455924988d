// Real-time: a graph whose reference is a looping `trajectory`, with `goal` inputs set between the
// steps, steps without a heap allocation. Its own executable: it links the counting allocator
// (tests/support/counting_allocator.h); suite `Realtime`, which the sanitizer run leaves out.
#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

// 3000 steps of `controller` (reset at `robot`), the goal `values` set at step 1700: no allocation.
template <std::size_t N>
void expect_steps_allocate_nothing(Controller& controller, const RobotState& robot, const char* goal_input,
                                   const double (&values)[N]) {
  const SensorSignals sensors(static_cast<int>(robot.x.size()));
  const InputId goal = controller.input_id(goal_input);
  const test::AllocationCount count;
  for (int k = 0; k < 3000; ++k) {
    if (k == 1700) {
      ASSERT_TRUE(controller.set_input(goal, values));
    }
    ASSERT_TRUE(controller.step(robot, sensors, 0.001).ok());
  }
  EXPECT_EQ(count.news(), 0u);
  EXPECT_EQ(count.mallocs(), 0u);
}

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
  controller.reset(robot);
  const double g[3] = {0.6, -0.42, 0.25};
  expect_steps_allocate_nothing(controller, robot, "target.goal", g);
  EXPECT_EQ(controller.motion(0).x, test::vec({0.6, -0.42}));
}

TEST(Realtime, ATrajectoryThatTurnsTheToolStepsWithoutAllocating) {
  // a looping path through two orientations and a goal mid-turn with an orientation of its own
  auto graph = test::graph_from(R"(
axes: [x, y, z]
control_period: 0.001
nodes:
  path:
    type: trajectory
    loop: true
    waypoints:
      - {position: [0.6, 0.0, 0.3], duration: 0.3, orientation: {rpy: [0, 90, 0]}}
      - {position: [0.5, 0.1, 0.3], duration: 0.2, orientation: {rotation_axis: [1, 1, 0], rotation_angle: 170}}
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
    orientation_damping: 1
)");
  Controller controller(graph, 6);
  const RobotState robot = test::spatial_robot();
  controller.reset(robot);
  const double g[7] = {0.55, 0.05, 0.3, 10.0, -20.0, 30.0, 0.25};
  expect_steps_allocate_nothing(controller, robot, "path.goal", g);
  EXPECT_TRUE(controller.motion(0).has_orientation);
  EXPECT_EQ(controller.motion(0).angular_velocity, Eigen::Vector3d::Zero());  // at rest at the goal
}

}  // namespace
}  // namespace mvdc
