// kFaultCommandNotDelivered (framework/controller.cc, check_delivery): a torque command whose task
// force the robot does not deliver (the tool and its reference at rest, the force unbalanced by
// the sensed one) for kUndeliveredPeriods steps faults and zeroes the command until reset().
#include <limits>

#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::sensors_with_force;
using test::vec;

// An impedance pulling the tool at (0.5, -0.45) m toward a target 0.7 m away on x: K e = 3500 N.
constexpr const char* kFarTarget = R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [1.2, -0.45]
  impedance:
    type: impedance
    reference: target
    stiffness: 5000
    damping: 100
)";

TEST(UndeliveredCommand, AForceTheRobotAtRestDoesNotDeliverFaultsAfterItsPeriodsAndStaysZero) {
  Controller c(graph_from(kFarTarget), 2);
  const RobotState robot = fake_robot(vec({0.5, -0.45}));  // never moves
  const SensorSignals none = sensors_with_force(vec({0.0, 0.0}));
  c.reset(robot);
  for (long k = 1; k < kUndeliveredPeriods; ++k) {
    const ControlOutput& out = c.step(robot, none, 0.001);
    ASSERT_EQ(out.faults, kFaultNone) << k;
    ASSERT_NEAR(out.task_force[0], 3500.0, 1e-9) << k;
  }
  const ControlOutput& out = c.step(robot, none, 0.001);  // step kUndeliveredPeriods
  EXPECT_EQ(out.faults, static_cast<std::uint32_t>(kFaultCommandNotDelivered));
  EXPECT_TRUE(out.task_force.isZero(0.0));
  EXPECT_TRUE(out.torque.isZero(0.0));
  // latched: a moving tool does not lift it
  RobotState moving = robot;
  moving.dx = vec({0.01, 0.0});
  EXPECT_EQ(c.step(moving, none, 0.001).faults, static_cast<std::uint32_t>(kFaultCommandNotDelivered));
  EXPECT_TRUE(c.step(moving, none, 0.001).torque.isZero(0.0));
  c.reset(robot);
  EXPECT_EQ(c.step(robot, none, 0.001).faults, kFaultNone);
  EXPECT_NEAR(c.step(robot, none, 0.001).torque[0], 3500.0, 1e-9);
}

TEST(UndeliveredCommand, AMovingToolOrABalancingForceRestartsTheCount) {
  Controller c(graph_from(kFarTarget), 2);
  const RobotState robot = fake_robot(vec({0.5, -0.45}));
  RobotState moving = robot;
  moving.dx = vec({2e-3, 0.0});  // 2 mm/s: not at rest; the force is 3500 - 100 * 0.002 N
  const SensorSignals none = sensors_with_force(vec({0.0, 0.0}));
  c.reset(robot);
  for (long k = 0; k < 3 * kUndeliveredPeriods; ++k) {
    // one step in every kUndeliveredPeriods - 1 moves
    const bool move = k % (kUndeliveredPeriods - 1) == 0;
    ASSERT_EQ(c.step(move ? moving : robot, none, 0.001).faults, kFaultNone) << k;
  }
  // an environment pushing back with the commanded force (F_ext = -F_cmd, at rest in contact):
  // 3500 N commanded, 2500.5 N balanced: 999.5 N unbalanced, below kUndeliveredForce
  c.reset(robot);
  const SensorSignals pushing = sensors_with_force(vec({-2500.5, 0.0}));
  for (long k = 0; k < 3 * kUndeliveredPeriods; ++k) ASSERT_EQ(c.step(robot, pushing, 0.001).faults, kFaultNone) << k;
  // an infinite force is a bad force signal, not a balance to judge: it never counts
  c.reset(robot);
  const SensorSignals infinite = sensors_with_force(vec({-std::numeric_limits<double>::infinity(), 0.0}));
  for (long k = 0; k < 3 * kUndeliveredPeriods; ++k)
    ASSERT_EQ(c.step(robot, infinite, 0.001).faults, static_cast<std::uint32_t>(kFaultBadForceSignal)) << k;
  // 1000.5 N unbalanced: faults at the count
  c.reset(robot);
  const SensorSignals short_of_it = sensors_with_force(vec({-2499.5, 0.0}));
  for (long k = 1; k < kUndeliveredPeriods; ++k) ASSERT_EQ(c.step(robot, short_of_it, 0.001).faults, kFaultNone) << k;
  EXPECT_EQ(c.step(robot, short_of_it, 0.001).faults, static_cast<std::uint32_t>(kFaultCommandNotDelivered));
}

}  // namespace
}  // namespace mvdc
