// Real-time: the force profiles of `force_error_integral` (schedule, ramp from switch-on) and its
// inputs set at once and ramped through Controller::set_input allocate nothing inside the loop.
// Its own executable: it links the counting allocator (tests/support/counting_allocator.h).
#include <array>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::vec;

std::string graph_with(const std::string& profile) {
  return R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0, 0]
  force_control:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
)" + profile +
         R"(
  impedance:
    type: impedance
    reference: force_control
    stiffness: 5000
)";
}

struct Seen {
  std::uint64_t news, mallocs;
  double desired_min, desired_max;
  int switch_ons;
};

// 6000 steps: contact on and off (phases of 700 steps), with the desired force set at once at
// step 1500, ramped at 3000, the gain ramped at 4000.
Seen run_counting(const std::string& profile) {
  Controller c(graph_from(graph_with(profile)), 2);
  const RobotState robot = fake_robot(vec({0, 0}));
  c.reset(robot);
  const InputId desired = c.input_id("force_control.force_error_integral.desired_force");
  const InputId gain = c.input_id("force_control.force_error_integral.gain");
  const std::size_t obs = test::observable_index(c.graph(), "force_control.force_error_integral.desired.z");
  const std::size_t active = test::observable_index(c.graph(), "force_control.force_error_integral.active.z");
  const std::array<double, 2> f7 = {0.0, 7.0}, f12 = {0.0, 12.0}, g40 = {0.0, 40.0};
  std::array<SensorSignals, 2> sensors = {test::sensors_with_force(vec({0, 0.1})),
                                          test::sensors_with_force(vec({0, 9.0}))};
  Seen s{0, 0, 1e9, -1e9, 0};
  double was_active = 0.0;
  const test::AllocationCount count;
  for (int k = 0; k < 6000; ++k) {
    if (k == 1500) c.set_input(desired, f7);
    if (k == 3000) c.set_input(desired, f12, 0.3);
    if (k == 4000) c.set_input(gain, g40, 0.1);
    c.step(robot, sensors[static_cast<std::size_t>((k / 700) % 2 == 0 ? 1 : 0)], 0.001);
    const double d = c.state().observables[obs];
    s.desired_min = std::min(s.desired_min, d);
    s.desired_max = std::max(s.desired_max, d);
    const double a = c.state().observables[active];
    if (a != 0.0 && was_active == 0.0) ++s.switch_ons;
    was_active = a;
  }
  s.news = count.news();
  s.mallocs = count.mallocs();
  return s;
}

TEST(ForceProfileRealtime, ScheduleAndInputsAllocateNothing) {
  const Seen s = run_counting(
      "        desired_force: [0, 20]\n"
      "        desired_force_schedule: [[0, 0, 10], [0.5, 0, 10], [1.0, 0, 20], [1.2, 0, 15], [1.4, 0, 20]]");
  EXPECT_EQ(s.news, 0u);
  EXPECT_EQ(s.mallocs, 0u);
  EXPECT_EQ(s.desired_min, 7.0);
  EXPECT_EQ(s.desired_max, 20.0);
  EXPECT_GE(s.switch_ons, 4);
}

TEST(ForceProfileRealtime, RampFromSwitchOnAllocatesNothing) {
  const Seen s = run_counting("        desired_force: [0, 20]\n        desired_force_ramp: 0.5");
  EXPECT_EQ(s.news, 0u);
  EXPECT_EQ(s.mallocs, 0u);
  EXPECT_EQ(s.desired_min, 7.0);
  EXPECT_EQ(s.desired_max, 20.0);
  EXPECT_GE(s.switch_ons, 4);
}

}  // namespace
}  // namespace mvdc
