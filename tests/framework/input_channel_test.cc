// InputChannel (framework/input_channel.h): a command thread's values reach the controller in
// order, none lost below capacity, a full channel is reported, refused values are counted.
#include "framework/input_channel.h"

#include <cmath>
#include <limits>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "framework/graph_builder.h"
#include "tests/framework/input_test_types.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::sensors_with_force;
using test::vec;

std::shared_ptr<const Graph> test_graph() {
  return load_graph_string(test::kInputTestGraph, test::input_test_registry(), "<test>");
}

TEST(InputChannel, FullIsReportedAndDrainingMakesRoom) {
  Controller controller(test_graph(), 2);
  const RobotState robot = fake_robot(vec({0.5, -0.45}));
  controller.reset(robot);
  const InputId id = controller.input_id("target.position");
  InputChannel channel(3);
  EXPECT_EQ(channel.capacity(), 3u);
  const double a[] = {0.1, 0.2}, b[] = {0.3, 0.4}, c[] = {0.5, 0.6};
  EXPECT_TRUE(channel.try_push(id, a));
  EXPECT_TRUE(channel.try_push(id, b, 0.01));
  EXPECT_TRUE(channel.try_push(id, c));
  EXPECT_FALSE(channel.try_push(id, a));  // full
  EXPECT_EQ(channel.drain_into(controller), 3);
  EXPECT_EQ(channel.drain_into(controller), 0);  // nothing new
  EXPECT_TRUE(channel.try_push(id, a));          // room again
  EXPECT_EQ(channel.rejected(), 0u);
  // the last one drained wins (set_input replaces a pending value): c at once, then a
  const SensorSignals sensors = sensors_with_force(vec({0, 0}));
  controller.step(robot, sensors, 0.001);
  EXPECT_EQ(controller.motion(0).x[0], 0.5);  // c was pending; a is still in the channel
  EXPECT_EQ(channel.drain_into(controller), 1);
  controller.step(robot, sensors, 0.001);
  EXPECT_EQ(controller.motion(0).x[0], 0.1);
}

TEST(InputChannel, RefusedValuesAreCountedAndTooLongOnesNotQueued) {
  Controller controller(test_graph(), 2);
  controller.reset(fake_robot(vec({0.5, -0.45})));
  const InputId position = controller.input_id("target.position"), goal = controller.input_id("goal.goal");
  InputChannel channel(8);
  const double nan[] = {std::numeric_limits<double>::quiet_NaN(), 0.0}, ok[] = {0.5, -0.5}, three[] = {1, 2, 3};
  const std::vector<double> too_long(InputChannel::kMaxValues + 1, 0.0);
  EXPECT_FALSE(channel.try_push(position, too_long));
  EXPECT_TRUE(channel.try_push(position, nan));
  EXPECT_TRUE(channel.try_push(position, three));
  EXPECT_TRUE(channel.try_push(goal, three, 0.1));  // not rampable
  EXPECT_TRUE(channel.try_push(InputId{}, ok));
  EXPECT_TRUE(channel.try_push(position, ok, -1.0));
  EXPECT_TRUE(channel.try_push(position, ok));
  EXPECT_TRUE(channel.try_push(goal, three));
  EXPECT_EQ(channel.drain_into(controller), 2);
  EXPECT_EQ(channel.rejected(), 5u);
  EXPECT_THROW(InputChannel(0), std::invalid_argument);
}

// A real producer thread pushes 1..2000 as the target's x while the control thread drains and steps:
// every value is accepted (none lost), and the target's x never goes back (they arrive in order).
TEST(InputChannel, AProducerThreadsValuesArriveInOrderNoneLost) {
  Controller controller(test_graph(), 2);
  const RobotState robot = fake_robot(vec({0.5, -0.45}));
  const SensorSignals sensors = sensors_with_force(vec({0, 0}));
  controller.reset(robot);
  const InputId id = controller.input_id("target.position");
  constexpr int kValues = 2000;
  InputChannel channel(64);  // a round trip per 64 values: quick on a loaded machine
  long full = 0;
  std::thread producer([&] {
    for (int k = 1; k <= kValues; ++k) {
      const double v[] = {static_cast<double>(k), -0.5};
      while (!channel.try_push(id, v)) {
        ++full;
        std::this_thread::yield();
      }
    }
  });
  long accepted = 0, steps = 0, went_back = 0, not_a_pushed_value = 0;
  double last = 0.0;
  while (accepted < kValues && steps < 100000000) {
    accepted += channel.drain_into(controller);
    controller.step(robot, sensors, 0.001);
    ++steps;
    const double x = controller.motion(0).x[0];
    if (x == 0.5) continue;  // nothing yet
    went_back += x < last;
    not_a_pushed_value += x != std::floor(x) || x < 1 || x > kValues;
    last = x;
  }
  producer.join();
  EXPECT_EQ(accepted, kValues);
  EXPECT_EQ(channel.rejected(), 0u);
  EXPECT_EQ(went_back, 0);
  EXPECT_EQ(not_a_pushed_value, 0);
  EXPECT_EQ(last, static_cast<double>(kValues));  // the last value pushed is the one in force
  EXPECT_EQ(channel.drain_into(controller), 0);
  RecordProperty("full", static_cast<int>(full));
}

}  // namespace
}  // namespace mvdc
