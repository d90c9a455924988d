// Real-time: RtLoop::run allocates nothing, with a Controller stepped in its callback and under
// every overrun policy. Its own executable (the counting allocator), suite Realtime.
#include <gtest/gtest.h>

#include "framework/rt_loop.h"
#include "layers/builtins.h"
#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

TEST(Realtime, RtLoopWithAControllerStepAllocatesNothing) {
  const auto graph = test::graph_from(test::kMvdfcGraph);
  Controller controller(graph, 2);
  RobotState robot = test::mvdfc_start_robot();
  SensorSignals sensors(2);
  controller.reset(robot);
  for (OverrunPolicy policy : {OverrunPolicy::kSkip, OverrunPolicy::kHold, OverrunPolicy::kStop}) {
    RtLoop loop({.period_ns = 1'000'000, .prefault_stack_kib = 64, .overrun = policy, .warmup_cycles = 10});
    loop.prepare();
    std::uint32_t faults = 0;
    test::AllocationCount count;
    loop.run(
        [&](const RtCycle& c) {
          faults |= controller.step(robot, sensors, c.dt).faults;
          return true;
        },
        200);
    EXPECT_EQ(count.news(), 0u);
    EXPECT_EQ(count.mallocs(), 0u);
    EXPECT_EQ(faults, 0u);
    EXPECT_GE(loop.cycles(), 1);
  }
}

}  // namespace
}  // namespace mvdc
