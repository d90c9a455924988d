// RtLoop (framework/rt_loop.h): cycles on an absolute-deadline grid, the overrun policies, the
// refusals. Periods of 10 ms and callbacks that sleep 15 ms keep the assertions about missed
// deadlines true on a loaded machine (a wake-up would have to be 5 ms late to miss two).
#include "framework/rt_loop.h"

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

namespace mvdc {
namespace {

constexpr std::int64_t kPeriod = 10'000'000;  // ns

void sleep_ns(std::int64_t ns) { std::this_thread::sleep_for(std::chrono::nanoseconds(ns)); }

TEST(RtLoop, RunsTheCyclesOnTheDeadlineGrid) {
  RtLoop loop({.period_ns = 2'000'000, .warmup_cycles = 5});
  std::vector<RtCycle> seen;
  seen.reserve(50);
  const std::int64_t start = RtLoop::now_ns();
  const std::int64_t ran = loop.run(
      [&](const RtCycle& c) {
        seen.push_back(c);
        return true;
      },
      50);
  const std::int64_t elapsed = RtLoop::now_ns() - start;
  EXPECT_EQ(ran, 50);
  EXPECT_EQ(loop.cycles(), 50);
  ASSERT_EQ(seen.size(), 50u);
  EXPECT_GE(elapsed, 50 * 2'000'000);
  for (std::size_t i = 0; i < seen.size(); ++i) {
    EXPECT_EQ(seen[i].index, static_cast<std::int64_t>(i));
    EXPECT_GE(seen[i].wakeup_latency_ns, 0);  // never before the deadline
    EXPECT_DOUBLE_EQ(seen[i].dt, 0.002);      // kSkip: always one period
    if (i > 0) {
      EXPECT_EQ(seen[i].deadline_ns - seen[i - 1].deadline_ns, 2'000'000 * (1 + seen[i].missed)) << i;
    }
  }
  EXPECT_EQ(loop.wakeup_latency().count(), 45u);  // the warm-up is not recorded
  EXPECT_EQ(loop.step_time().count(), 45u);
  EXPECT_LE(loop.wakeup_latency().percentile(0.5), static_cast<double>(loop.wakeup_latency().max()));
}

TEST(RtLoop, TheCallbackEndsTheLoop) {
  RtLoop loop({.period_ns = 1'000'000});
  int calls = 0;
  EXPECT_EQ(loop.run([&](const RtCycle& c) { return ++calls, c.index < 3; }, -1), 4);
  EXPECT_EQ(calls, 4);
}

TEST(RtLoop, SkipDropsTheMissedPeriodsAndRealigns) {
  RtLoop loop({.period_ns = kPeriod, .overrun = OverrunPolicy::kSkip});
  std::vector<RtCycle> seen;
  seen.reserve(8);
  loop.run(
      [&](const RtCycle& c) {
        seen.push_back(c);
        if (c.index == 2) sleep_ns(kPeriod * 3 / 2);  // past the next deadline
        return true;
      },
      6);
  ASSERT_EQ(seen.size(), 6u);
  EXPECT_GE(loop.missed_deadlines(), 1);
  EXPECT_GE(loop.overruns(), 1);
  EXPECT_GE(seen[3].missed, 1);
  EXPECT_DOUBLE_EQ(seen[3].dt, 0.01);  // the missed period is dropped, not passed on
  EXPECT_EQ(seen[3].deadline_ns - seen[2].deadline_ns, kPeriod * (1 + seen[3].missed));  // back on the grid
  EXPECT_FALSE(loop.stopped_by_overrun());
}

TEST(RtLoop, HoldPassesTheMissedPeriodsToTheNextStep) {
  RtLoop loop({.period_ns = kPeriod, .overrun = OverrunPolicy::kHold});
  std::vector<RtCycle> seen;
  seen.reserve(12);
  loop.run(
      [&](const RtCycle& c) {
        seen.push_back(c);
        if (c.index % 3 == 1) sleep_ns(kPeriod * 3 / 2);  // cycles 1, 4, 7 overrun by half a period
        return true;
      },
      9);
  ASSERT_EQ(seen.size(), 9u);
  int doubled = 0;
  for (std::size_t i = 1; i < seen.size(); ++i) {
    EXPECT_DOUBLE_EQ(seen[i].dt, 0.01 * static_cast<double>(1 + seen[i].missed)) << i;
    if (i % 3 == 2) {
      EXPECT_GE(seen[i].missed, 1) << i;
      doubled += seen[i].missed == 1;
    }
  }
  EXPECT_GE(doubled, 1);  // dt = 2 periods after an overrun of half a period
  EXPECT_GE(loop.missed_deadlines(), 3);
}

TEST(RtLoop, StopEndsTheLoopAtTheFirstOverrun) {
  RtLoop loop({.period_ns = kPeriod, .overrun = OverrunPolicy::kStop});
  int calls = 0;
  const std::int64_t ran = loop.run(
      [&](const RtCycle& c) {
        ++calls;
        if (c.index == 3) sleep_ns(kPeriod * 3 / 2);
        return true;
      },
      100);
  // the overrun of cycle 3 stops it after 4 cycles; on a loaded machine an earlier cycle, woken
  // more than a period late, can be the first overrun: then it stops there, and never runs on
  EXPECT_LE(ran, 4);
  EXPECT_EQ(calls, ran);
  EXPECT_TRUE(loop.stopped_by_overrun());
  EXPECT_GE(loop.missed_deadlines(), 1);
  EXPECT_EQ(loop.overruns(), 1);
}

TEST(RtLoop, BadOptionsAreRefusedAtConstruction) {
  EXPECT_THROW(RtLoop({.period_ns = 0}), std::invalid_argument);
  EXPECT_THROW(RtLoop({.priority = 100}), std::invalid_argument);
  EXPECT_THROW(RtLoop({.prefault_stack_kib = -1}), std::invalid_argument);
  EXPECT_THROW(RtLoop({.prefault_stack_kib = 8192}), std::invalid_argument);
}

TEST(RtLoop, ARefusedPinningIsNotedOrThrown) {
  const int cpu = 1000;  // no machine here has it (CPU_SETSIZE is 1024)
  RtLoop lenient({.cpu = cpu});
  lenient.prepare();
  EXPECT_FALSE(lenient.pinned());
  ASSERT_EQ(lenient.notes().size(), 1u);
  EXPECT_EQ(lenient.notes()[0],
            "pinning to CPU 1000 refused (EINVAL): no such CPU in this process's allowed set (nproc, taskset -p); "
            "continuing without it");
  RtLoop strict({.cpu = cpu, .fail_if_refused = true});
  try {
    strict.prepare();
    FAIL() << "no throw";
  } catch (const std::runtime_error& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "RtLoop: pinning to CPU 1000 refused (EINVAL): no such CPU in this process's allowed set (nproc, taskset -p)");
  }
}

TEST(RtLoop, PrefaultAndPinningToCpuZeroAreApplied) {
  RtLoop loop({.cpu = 0, .prefault_stack_kib = 256, .prefault_heap_kib = 1024});
  loop.prepare();
  EXPECT_TRUE(loop.pinned());
  ASSERT_EQ(loop.notes().size(), 3u);
  EXPECT_EQ(loop.notes()[0], "pinned to CPU 0");
  EXPECT_EQ(loop.notes()[1], "heap prefaulted: 1024 KiB");
  EXPECT_EQ(loop.notes()[2], "stack prefaulted: 256 KiB");
}

}  // namespace
}  // namespace mvdc
