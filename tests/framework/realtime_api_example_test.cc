// docs/realtime-api.md, "A worked example": the command thread and the 1 kHz loop of the doc,
// compiled and run. Differences (the doc says so): the graph's source is a fixed `target`, so the
// goal and the ramped force of the doc are a target position at once and a ramped one here; the
// robot is a fake one stepped 2000 times.
#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "framework/controller.h"
#include "framework/input_channel.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

const char* kMvdfc = R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  force_control:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
        desired_force: [0, 10]
  admittance:
    type: virtual_dynamics
    reference: force_control
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
)";

TEST(RealtimeApiExample, ACommandThreadSetsInputsWhileTheLoopSteps) {
  Controller controller(test::graph_from(kMvdfc), 2);
  RobotState robot = test::fake_robot(test::vec({0.5, -0.45}));
  SensorSignals sensors = test::sensors_with_force(test::vec({0, 0}));
  controller.reset(robot);
  long steps = 0, both_at = 0;
  double x_after_first = 0.0;
  auto read_robot = [&](RobotState&, SensorSignals& s) { ++s.force_sample; };
  auto write_torque = [&](const JointVector& tau) { EXPECT_TRUE(tau.allFinite()); };

  // --- as in the doc ---
  const mvdc::InputId goal = controller.input_id("target.position");   // doc: "path.goal"
  const mvdc::InputId force = controller.input_id("target.position");  // doc: "...desired_force"
  mvdc::InputChannel commands(64);
  std::atomic<bool> running{true};

  std::thread planner([&] {
    const double segment[] = {0.6, -0.505};  // doc: {0.6, -0.505, 2.0}
    const double press[] = {0.55, -0.51};    // doc: {0.0, 15.0}
    while (running && !commands.try_push(goal, segment)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    while (running && !commands.try_push(force, press, 0.5)) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  });

  int accepted = 0;
  while (running) {
    read_robot(robot, sensors);
    accepted += commands.drain_into(controller);  // doc: the return value is not kept
    const mvdc::ControlOutput& out = controller.step(robot, sensors, 0.001);
    write_torque(out.torque);
    // --- the test's own bookkeeping: it stops once both have arrived and the ramp is over ---
    if (accepted == 1 && x_after_first == 0.0) x_after_first = controller.motion(0).x[0];
    if (accepted < 2) both_at = ++steps;
    else if (++steps >= std::max(2000L, both_at + 500)) running = false;
  }
  planner.join();

  EXPECT_EQ(accepted, 2);
  EXPECT_EQ(commands.rejected(), 0u);
  EXPECT_TRUE(x_after_first == 0.6 || x_after_first == 0.0);  // 0: both drained in the same step
  // the ramp (500 periods) is over: the last command is in force, exactly
  EXPECT_EQ(controller.motion(0).x[0], 0.55);
  EXPECT_EQ(controller.motion(0).x[1], -0.51);
}

}  // namespace
}  // namespace mvdc
