// Real-time: Recorder::record allocates nothing (with room, full, or refusing a wrong size), nor
// does a whole logged control step (Controller::step, LoopRow::fill, record), nor a drain after its
// first one. Its own executable, because the counting allocator (tests/support/counting_allocator.h)
// replaces the global allocation functions; the suite is Realtime, which the sanitizer run leaves out.
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "framework/loop_row.h"
#include "framework/recorder.h"
#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

using test::graph_from;
using test::sensors_with_force;
using test::vec;

TEST(Realtime, RecordAllocatesNothingWithRoomFullOrAWrongSize) {
  Recorder recorder({"seq", "a", "b"}, 256);
  std::vector<double> row(3), short_row(2);
  std::uint64_t kept = 0;
  const test::AllocationCount count;
  for (int k = 0; k < 1000; ++k) {  // 256 kept, then the ring is full
    row[0] = k;
    kept += recorder.record(row) ? 1 : 0;
    if (k % 10 == 0) kept += recorder.record(short_row) ? 1 : 0;
  }
  const auto news = count.news(), mallocs = count.mallocs();
  EXPECT_EQ(news, 0u);
  EXPECT_EQ(mallocs, 0u);
  EXPECT_EQ(kept, 256u);
  EXPECT_EQ(recorder.dropped(), 744u);
  EXPECT_EQ(recorder.wrong_size(), 100u);
}

TEST(Realtime, ALoggedControlStepAndTheDrainAfterItsFirstAllocateNothing) {
  Controller controller(graph_from(test::kMvdfcGraph), 2);
  RobotState robot = test::mvdfc_start_robot();
  SensorSignals sensors = sensors_with_force(vec({0, 0}));
  controller.reset(robot);
  LoopRow layout({"x", "z"}, 2, {.wrench = true});
  Recorder recorder(layout.columns(), 128);
  std::FILE* sink = std::tmpfile();
  ASSERT_NE(sink, nullptr);
  recorder.drain(sink);  // the first drain writes the header (a string) and makes the FILE's buffer
  std::uint64_t written = 0;
  double torque_sum = 0.0;
  const test::AllocationCount count;
  for (int k = 0; k < 2000; ++k) {
    sensors.force[1] = k > 200 ? 9.5 : 0.0;
    ++sensors.force_sample;
    const ControlOutput& out = controller.step(robot, sensors, 0.001);
    torque_sum += out.torque.sum();
    recorder.record(layout.fill(0.001 * k, robot, sensors, out));
    if (k % 50 == 49) written += recorder.drain(sink);
  }
  const auto news = count.news(), mallocs = count.mallocs();
  std::fclose(sink);
  EXPECT_EQ(news, 0u);
  EXPECT_EQ(mallocs, 0u);
  EXPECT_EQ(written, 2000u);
  EXPECT_EQ(recorder.dropped(), 0u);
  EXPECT_NE(torque_sum, 0.0);  // the loop did run the controller
}

}  // namespace
}  // namespace mvdc
