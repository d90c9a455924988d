// The Panda simulation's step allocates nothing: the URDF arm's state (forward kinematics, the
// Jacobians, the mass matrix and the task inertia), its gravity compensation, friction and torque
// limits, Bullet's multibody step, the force sensor and the controller, over whole control periods
// of graphs/tasks/panda_wiping.yaml (pressing and sliding along the circle) and of
// graphs/tasks/panda_position_interface.yaml (the joint position servo). Its own executable: it
// links the counting allocator.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sim/runner/closed_loop.h"
#include "sim/runner/scenario.h"
#include "tests/support/counting_allocator.h"

namespace mvdc::sim {
namespace {

// Steps [warm_up, warm_up + counted) of every case of a scenario: no allocation, no fault, and the
// tool pressing on the workpiece's top face (z = 0.42 m).
void expect_steps_allocate_nothing(const std::string& scenario, int warm_up, int counted) {
  const std::vector<ScenarioCase> cases =
      load_scenario(std::string(MVDC_SOURCE_DIR) + "/" + scenario, ScenarioOptions{});
  ASSERT_FALSE(cases.empty());
  for (const ScenarioCase& c : cases) {
    ClosedLoop loop(c);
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
    EXPECT_TRUE(loop.in_contact()) << c.name;
    EXPECT_NEAR(z / counted, 0.42, 0.005) << c.name;  // m: the tool point at the face (pressed in)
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

}  // namespace
}  // namespace mvdc::sim
