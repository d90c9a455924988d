// Hostile sensor data and misbehaving plugins: the torque stays finite, a fault is reported, and
// the controller recovers when the data come back. One case per virtual-force type.
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "reliability_fixture.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc::test {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

const std::string kProximity =
    "    virtual_forces:\n"
    "      - {type: proximity, direction: [0, -1], range: 0.05, damping: 200}\n";

// a graph with a proximity layer above the MVDFC stack, so every built-in force type is in the loop
std::string all_forces_yaml(const std::string& safety = "") {
  std::string y = graph_yaml("", safety);
  const std::string anchor = "  force_control:\n    type: virtual_dynamics\n    reference: target\n";
  y.replace(
      y.find(anchor), anchor.size(),
      "  approach:\n    type: virtual_dynamics\n    reference: target\n    stiffness: 500\n    damping_ratio: 1.5\n" +
          kProximity + "  force_control:\n    type: virtual_dynamics\n    reference: approach\n");
  return y;
}

TEST(Faults, NonFiniteForceHoldsTheVirtualObjectsWithFiniteTorque) {
  for (double bad : {kNaN, kInf, -kInf}) {
    Loop loop(all_forces_yaml());
    for (int k = 0; k < 200; ++k) loop.step(8.0);  // pressing, integral on
    const AxisVector held = loop.controller.motion(loop.graph->find("admittance")).x;
    for (int k = 0; k < 50; ++k) {
      const ControlOutput& out = loop.step(bad);
      EXPECT_TRUE(out.torque.allFinite());
      EXPECT_TRUE(out.faults & kFaultBadForceSignal);
    }
    // held: not one step of motion while the force was bad
    EXPECT_EQ(loop.controller.motion(loop.graph->find("admittance")).x, held);
    // recovers: the next good sample clears the fault
    EXPECT_EQ(loop.step(8.0).faults, kFaultNone);
  }
}

TEST(Faults, AbsurdForceBeyondMaxForceIsRejected) {
  Loop loop(all_forces_yaml("safety: {max_force: 200}"));
  EXPECT_EQ(loop.step(150.0).faults, kFaultNone);
  const ControlOutput& out = loop.step(1e9);
  EXPECT_TRUE(out.faults & kFaultBadForceSignal);
  EXPECT_TRUE(out.torque.allFinite());
  EXPECT_LT(out.torque.cwiseAbs().maxCoeff(), 1e3);
}

TEST(Faults, StaleForceAfterMaxForceAge) {
  Loop loop(all_forces_yaml("safety: {max_force_age: 5}"));
  for (int k = 0; k < 10; ++k) EXPECT_EQ(loop.step(5.0).faults, kFaultNone);
  // the same sample again and again: periods 1..4 are fine, the 5th is stale
  loop.sensors.force << 0.0, 5.0;
  for (int k = 1; k <= 8; ++k) {
    const ControlOutput& out = loop.controller.step(loop.robot, loop.sensors, 0.001);
    EXPECT_EQ(static_cast<bool>(out.faults & kFaultStaleForce), k >= 5) << k;
    EXPECT_TRUE(out.torque.allFinite());
  }
  EXPECT_EQ(loop.step(5.0).faults, kFaultNone);  // a new sample
}

TEST(Faults, BadProximityIsNoReadingAndReported) {
  Loop loop(all_forces_yaml());
  for (double bad : {kNaN, -0.01}) {
    const ControlOutput& out = loop.step(0.0, bad);
    EXPECT_TRUE(out.faults & kFaultBadProximity);
    EXPECT_TRUE(out.torque.allFinite());
  }
  EXPECT_EQ(loop.step(0.0, kInf).faults, kFaultNone);  // +inf is the normal "nothing in range"
}

TEST(Faults, BadRobotStateGivesZeroTorque) {
  Loop loop(all_forces_yaml());
  loop.robot.q[1] = kNaN;
  const ControlOutput& out = loop.step(5.0);
  EXPECT_TRUE(out.faults & kFaultBadRobotState);
  EXPECT_EQ(out.torque.cwiseAbs().maxCoeff(), 0.0);
  loop.robot.q[1] = 0.0;
  EXPECT_EQ(loop.step(5.0).faults, kFaultNone);
}

TEST(Faults, ThrowingPluginIsContained) {
  const std::string plugins = fmt::format("plugins: ['{}']", MVDC_MISBEHAVING_PLUGIN);
  Loop loop(graph_yaml("      - {type: throwing_force}\n", "", plugins));
  EXPECT_EQ(loop.step(5.0).faults, kFaultNone);
  EXPECT_EQ(loop.step(5.0).faults, kFaultNone);
  for (int k = 0; k < 20; ++k) {
    const ControlOutput& out = loop.step(5.0);  // throws inside the step from now on
    EXPECT_TRUE(out.faults & kFaultPluginError);
    EXPECT_TRUE(out.torque.allFinite());
  }
}

// The plugins' forces share one try block per stage: after one throws, the next still computes.
TEST(Faults, APluginThatThrowsDoesNotStopTheNextOne) {
  const std::string plugins = fmt::format("plugins: ['{}']", MVDC_MISBEHAVING_PLUGIN);
  Loop loop(graph_yaml("      - {type: throwing_force}\n      - {type: nan_force}\n", "", plugins));
  EXPECT_EQ(loop.step(5.0).faults, kFaultNone);
  EXPECT_EQ(loop.step(5.0).faults, kFaultNone);
  for (int k = 0; k < 5; ++k) {
    const ControlOutput& out = loop.step(5.0);  // the first throws, the second returns NaN
    EXPECT_EQ(out.faults, kFaultPluginError | kFaultNonFiniteState) << "step " << k;
    EXPECT_TRUE(out.torque.allFinite());
    EXPECT_EQ(test::force_value(loop.controller, "admittance", 1).norm(), 0.0);
    EXPECT_EQ(test::force_value(loop.controller, "admittance", 2).norm(), 0.0);
  }
  EXPECT_NE(test::force_value(loop.controller, "admittance", 0).norm(), 0.0) << "the built-in force still runs";
}

TEST(Faults, NanReturningPluginIsZeroedAndReported) {
  const std::string plugins = fmt::format("plugins: ['{}']", MVDC_MISBEHAVING_PLUGIN);
  Loop loop(graph_yaml("      - {type: nan_force}\n", "", plugins));
  loop.step(5.0);
  loop.step(5.0);
  const ControlOutput& out = loop.step(5.0);
  EXPECT_TRUE(out.faults & kFaultNonFiniteState);
  EXPECT_TRUE(out.torque.allFinite());
  EXPECT_TRUE(loop.controller.motion(loop.graph->find("admittance")).x.allFinite());
}

}  // namespace
}  // namespace mvdc::test
