// Real-time: setting run-time inputs (Controller::set_input, at once and ramped) and draining an
// InputChannel allocate nothing, and neither does step() with inputs pending and ramping. Its own
// executable, because the counting allocator (tests/support/counting_allocator.h) replaces the
// global allocation functions; the suite is Realtime, which the sanitizer run leaves out.
#include <atomic>
#include <cmath>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "framework/input_channel.h"
#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

using test::graph_from;
using test::sensors_with_force;
using test::vec;

TEST(Realtime, SettingAndRampingInputsAllocatesNothing) {
  Controller controller(graph_from(test::kMvdfcGraph), 2);
  RobotState robot = test::mvdfc_start_robot();
  SensorSignals sensors = sensors_with_force(vec({0, 0}));
  controller.reset(robot);
  const InputId id = controller.input_id("target.position");  // not real-time: before the loop
  for (int k = 0; k < 10; ++k) controller.step(robot, sensors, 0.001);
  bool all_accepted = true;
  double torque_sum = 0.0;
  const test::AllocationCount count;
  for (int k = 0; k < 2000; ++k) {
    sensors.force[1] = k > 200 ? 9.5 : 0.0;
    const double v[] = {0.5 + 1e-5 * (k % 7), -0.505 - 1e-5 * (k % 5)};
    if (k % 100 == 0) all_accepted &= controller.set_input(id, v, 0.05);    // ramps, often replaced mid-way
    if (k % 100 == 37) all_accepted &= controller.set_input(id, v);         // at once
    if (k % 100 == 55) all_accepted &= !controller.set_input(id, v, -1.0);  // refused
    torque_sum += controller.step(robot, sensors, k % 250 == 0 ? 0.002 : 0.001).torque.sum();
  }
  const auto news = count.news(), mallocs = count.mallocs();
  EXPECT_TRUE(all_accepted);
  EXPECT_TRUE(std::isfinite(torque_sum));
  EXPECT_EQ(news, 0u);
  EXPECT_EQ(mallocs, 0u);
}

// phases (framework/phases.h): conditions evaluated, transitions taken and entry values ramped
// inside step(), round and round through the four phases
TEST(Realtime, PhasesAndTheirTransitionsAllocateNothing) {
  Controller controller(graph_from(std::string(test::kMvdfcGraph) + R"(
phases:
  - name: approach
    set: {target.position: [0.5, -0.6]}
    until: force.z > 2 or proximity < 0.005
    for: 0.005
  - name: press
    set: {force_control.force_error_integral.desired_force: [0, 15], target.position: [0.5, -0.55]}
    ramp: 0.02
    until: phase_time >= 0.05 and abs(force.z - 10) < 5 and max(admittance.dx.z, -1) < 10
    on_fault: stop
  - name: lift
    set: {target.position: [0.5, -0.4]}
    until: moved > 0.02 or phase_time > 0.03
  - name: stop
    timeout: 0.02
    on_fault: approach
)"),
                        2);
  RobotState robot = test::mvdfc_start_robot();
  SensorSignals sensors = sensors_with_force(vec({0, 0}));
  controller.reset(robot);
  for (int k = 0; k < 10; ++k) controller.step(robot, sensors, 0.001);
  const test::AllocationCount count;
  for (int k = 0; k < 5000; ++k) {
    sensors.force[1] = (k / 40) % 3 == 0 ? 0.0 : 9.0 + 1e-3 * (k % 11);
    robot.x[1] = -0.45 + 1e-4 * (k % 300);
    controller.step(robot, sensors, k % 250 == 0 ? 0.002 : 0.001);
  }
  const auto news = count.news(), mallocs = count.mallocs();
  EXPECT_GE(controller.phase_transitions(), 40u);  // the loop went round many times
  EXPECT_EQ(news, 0u);
  EXPECT_EQ(mallocs, 0u);
}

TEST(Realtime, DrainingAnInputChannelAllocatesNothing) {
  Controller controller(graph_from(test::kMvdfcGraph), 2);
  const RobotState robot = test::mvdfc_start_robot();
  const SensorSignals sensors = sensors_with_force(vec({0, 0}));
  controller.reset(robot);
  const InputId id = controller.input_id("target.position");
  InputChannel channel(64);
  std::atomic<bool> go{false}, done{false};
  std::thread producer([&] {  // started before the count: creating a thread allocates
    while (!go.load(std::memory_order_acquire)) std::this_thread::yield();
    for (int k = 0; k < 2000; ++k) {
      const double v[] = {0.5 + 1e-6 * k, -0.505};
      while (!channel.try_push(id, v, (k % 3) * 0.01)) std::this_thread::yield();
    }
    done.store(true, std::memory_order_release);
  });
  long accepted = 0;
  const test::AllocationCount count;
  go.store(true, std::memory_order_release);
  while (!done.load(std::memory_order_acquire) || accepted < 2000) {
    accepted += channel.drain_into(controller);
    controller.step(robot, sensors, 0.001);
  }
  const auto news = count.news(), mallocs = count.mallocs();
  producer.join();
  EXPECT_EQ(accepted, 2000);
  EXPECT_EQ(news, 0u);
  EXPECT_EQ(mallocs, 0u);
}

}  // namespace
}  // namespace mvdc
