// safety.max_contact_force (framework/contact_force_cap.h): a rising force trips the cap in the
// very step it first exceeds it (norm and per axis), the reaction starts in that step (hold, or a
// retract by the distance at the speed along the trip's force), latched until reset; bad values
// are located errors.
#include <gtest/gtest.h>

#include "layers/builtins.h"
#include "reliability_fixture.h"

namespace mvdc::test {
namespace {

constexpr std::uint32_t kCap = kFaultContactForceCap;

// the step index (1-based) of the first step reporting the cap over a ramp force(k)
template <class Force>
int ramp_until_trip(Loop& loop, Force force, int steps) {
  for (int k = 1; k <= steps; ++k) {
    const auto [fx, fz] = force(k);
    loop.sensors.force << fx, fz;
    ++loop.sensors.force_sample;
    if (loop.controller.step(loop.robot, loop.sensors, 0.001).faults & kCap) return k;
  }
  return -1;
}

TEST(ContactForceCap, NormTripsInTheStepOfCrossingAndHolds) {
  Loop loop(graph_yaml("", "safety: {max_contact_force: {norm: 40, reaction: hold}}"));
  // |F| = 0.5 k N over (fx, fz) = (0.3, 0.4) k: 40 N at k = 80 (not above), 40.5 N at k = 81
  const int trip = ramp_until_trip(
      loop,
      [](int k) {
        return std::pair{0.3 * k, 0.4 * k};
      },
      200);
  EXPECT_EQ(trip, 81);
  // hold: the command follows the tool's position at the trip, at rest; the virtual objects frozen
  const NodeMotion& reference = loop.controller.motion(loop.graph->find("admittance"));
  EXPECT_EQ(reference.x, loop.robot.x);
  EXPECT_EQ(reference.dx.norm(), 0.0);
  EXPECT_EQ(loop.controller.state().output.task_force.norm(), 0.0);  // the tool still at the reference
  const AxisVector frozen = loop.controller.motion(loop.graph->find("force_control")).x;
  for (int k = 0; k < 100; ++k) {
    const ControlOutput& out = loop.step(0.0);  // the force gone: still latched
    EXPECT_EQ(out.faults, kCap);
    EXPECT_EQ(out.task_force.norm(), 0.0);
  }
  EXPECT_EQ(loop.controller.motion(loop.graph->find("force_control")).x, frozen);
  loop.controller.reset(loop.robot);
  EXPECT_EQ(loop.step(10.0).faults, 0u);
}

TEST(ContactForceCap, PerAxisLimitTripsOnTheAxisThatCrosses) {
  Loop loop(graph_yaml("", "safety: {max_contact_force: {limit: [5, 30], reaction: hold}}"));
  // z at 20 N (below its 30), x rising 0.1 N a step: above 5 N first at k = 51
  EXPECT_EQ(ramp_until_trip(
                loop,
                [](int k) {
                  return std::pair{0.1 * k, 20.0};
                },
                200),
            51);
  Loop z(graph_yaml("", "safety: {max_contact_force: {limit: [5, 30], reaction: hold}}"));
  // z rising 0.25 N a step from 0: 30 N at k = 120, above at 121; |x| = 4 N stays below
  EXPECT_EQ(ramp_until_trip(
                z,
                [](int k) {
                  return std::pair{-4.0, 0.25 * k};
                },
                400),
            121);
}

TEST(ContactForceCap, RetractMovesTheReferenceAlongTheForceByTheDistanceAtTheSpeed) {
  Loop loop(graph_yaml("", "safety: {max_contact_force: {norm: 40, reaction: retract, distance: 0.02, speed: 0.05}}"));
  const AxisVector tool = loop.robot.x;
  const int trip = ramp_until_trip(
      loop,
      [](int k) {
        return std::pair{0.3 * k, 0.4 * k};
      },
      200);
  ASSERT_EQ(trip, 81);
  // the trip step already moved the reference one period: 0.05 m/s * 1 ms along (0.6, 0.8)
  const NodeMotion& reference = loop.controller.motion(loop.graph->find("admittance"));
  EXPECT_NEAR(reference.x[0] - tool[0], 0.6 * 5e-5, 1e-15);
  EXPECT_NEAR(reference.x[1] - tool[1], 0.8 * 5e-5, 1e-15);
  // the impedance (5000 N/m) pulls the still tool toward it: 5000 * 5e-5 = 0.25 N along (0.6, 0.8)
  EXPECT_NEAR(loop.controller.state().output.task_force[1], 0.8 * 0.25, 1e-9);
  // 0.02 m at 0.05 m/s: 400 periods, then it holds there
  for (int n = 2; n <= 600; ++n) {
    loop.step(0.0);
    const double expected = std::min(0.02, 0.05 * n * 0.001);
    ASSERT_NEAR((reference.x - tool).norm(), expected, 1e-12) << n;
    ASSERT_EQ(reference.dx.norm(), 0.0);
  }
  EXPECT_NEAR(reference.x[0] - tool[0], 0.6 * 0.02, 1e-15);
  EXPECT_NEAR(reference.x[1] - tool[1], 0.8 * 0.02, 1e-15);
}

TEST(ContactForceCap, AStepThatCannotBeJudgedNeitherTripsNorMovesTheReaction) {
  Loop loop(graph_yaml("", "safety: {max_contact_force: {norm: 40, reaction: retract, distance: 0.02, speed: 0.05}}"));
  EXPECT_EQ(loop.step(50.0, 0.02, 0.0015).faults, kFaultBadPeriod);  // a bad period: not judged
  EXPECT_EQ(loop.step(50.0).faults, kCap);
  const double z = loop.controller.motion(loop.graph->find("admittance")).x[1];
  EXPECT_EQ(loop.step(50.0, 0.02, 0.0015).faults, kCap | kFaultBadPeriod);
  EXPECT_EQ(loop.controller.motion(loop.graph->find("admittance")).x[1], z);
  loop.step(50.0, 0.02, 0.002);  // a missed cycle counts two periods
  EXPECT_NEAR(loop.controller.motion(loop.graph->find("admittance")).x[1] - z, 2 * 5e-5, 1e-15);
}

TEST(ContactForceCap, BadValuesAreLocatedErrors) {
  const auto error = [](const std::string& cap) {
    try {
      load_graph_string(graph_yaml("", "safety: {max_contact_force: " + cap + "}"), builtin_registry(), "g.yaml");
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_EQ(error("{norm: 40}"), "g.yaml:4:29: error: safety.max_contact_force.reaction: missing required key");
  EXPECT_EQ(error("{norm: -1, reaction: hold}"),
            "g.yaml:4:36: error: safety.max_contact_force.norm: must be positive, found -1");
  EXPECT_EQ(error("{reaction: hold}"),
            "g.yaml:4:29: error: safety.max_contact_force: give `norm` (N, over x, y, z) or `limit` (one per axis)");
  EXPECT_EQ(error("{norm: 4, limit: 3, reaction: hold}"),
            "g.yaml:4:46: error: safety.max_contact_force.limit: give `norm` or `limit`, not both");
  EXPECT_EQ(error("{limit: [1, 2, 3], reaction: hold}"),
            "g.yaml:4:37: error: safety.max_contact_force.limit: expected a number or a list of 2 numbers (one per "
            "axis), found a list of 3");
  EXPECT_EQ(error("{norm: 40, reaction: retract, distance: 0.02}"),
            "g.yaml:4:50: error: safety.max_contact_force.reaction: `reaction: retract` needs `speed`");
  EXPECT_EQ(error("{norm: 40, reaction: hold, speed: 0.02}"),
            "g.yaml:4:63: error: safety.max_contact_force.speed: `speed` is only read with `reaction: retract`");
  EXPECT_EQ(error("{norm: 40, reaction: push}"),
            "g.yaml:4:50: error: safety.max_contact_force.reaction: unknown value 'push'; valid values: hold, retract");
}

}  // namespace
}  // namespace mvdc::test
