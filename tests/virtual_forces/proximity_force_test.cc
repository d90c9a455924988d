// `proximity` (virtual_forces/proximity_force.h): F = -c(d) max(v, 0) u, v = x' . u,
// c(d) = c_max (1 - d/range)^p for 0 <= d < range, 0 beyond and for no reading. The force is built
// from YAML like any other and evaluated through VirtualForce::compute with a chosen node velocity.
#include <cmath>
#include <limits>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"
#include "virtual_forces/proximity_force.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::vec;

std::shared_ptr<const Graph> graph_with(const std::string& keys) {
  return graph_from(fmt::format(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0, 0]
  approach:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    virtual_forces:
      - type: proximity
{}
  impedance:
    type: impedance
    reference: approach
    stiffness: 5000
)",
                                keys));
}

struct Evaluator {
  std::shared_ptr<const Graph> graph;
  RobotState robot = fake_robot(vec({0, 0}));

  const VirtualForce& force() const {
    return *graph->nodes()[static_cast<std::size_t>(test::node_index(*graph, "approach"))].forces.at(0).impl;
  }
  // the force for a node moving at `velocity` with the given proximity readings
  AxisVector operator()(const AxisVector& velocity, double distance, int channel = 0) const {
    SensorSignals sensors(2);
    sensors.proximity[static_cast<std::size_t>(channel)] = distance;
    NodeMotion self;
    self.resize(2);
    self.dx = velocity;
    NodeMotion reference;
    reference.resize(2);
    const AxisVector sensed = vec({0, 0});
    ForceContext context{robot, sensors, sensed, self, &reference, 0.001};
    AxisVector out = vec({12345.0, 12345.0});  // compute() must overwrite it
    force().compute(context, {}, out);
    return out;
  }
};

const char* kDown = "        direction: [0, -1]\n        range: 0.05\n        damping: 400\n        exponent: 2";

TEST(Proximity, ValueAtGivenDistanceAndSpeed) {
  const Evaluator f{graph_with(kDown)};
  // moving down at 0.3 m/s, 2 cm away: c = 400 (1 - 0.02/0.05)^2 = 144, F = -144 * 0.3 * (0, -1)
  const AxisVector v = f(vec({0.1, -0.3}), 0.02);
  const double c = 400.0 * std::pow(1.0 - 0.02 / 0.05, 2.0);
  EXPECT_NEAR(c, 144.0, 1e-12);
  EXPECT_EQ(v[0], 0.0);
  EXPECT_NEAR(v[1], c * 0.3, 1e-12);  // braking: upward force
  // at zero distance c = c_max; below zero the distance counts as zero
  EXPECT_NEAR(f(vec({0, -0.5}), 0.0)[1], 400.0 * 0.5, 1e-12);
  EXPECT_NEAR(f(vec({0, -0.5}), -0.01)[1], 400.0 * 0.5, 1e-12);
  // the shape exponent: p = 1 is linear in the distance
  const Evaluator linear{
      graph_with("        direction: [0, -1]\n        range: 0.05\n        damping: 400\n        exponent: 1")};
  EXPECT_NEAR(linear(vec({0, -0.3}), 0.02)[1], 400.0 * 0.6 * 0.3, 1e-12);
  const auto& impl = dynamic_cast<const ProximityForce&>(f.force());
  EXPECT_NEAR(impl.damping_at(0.04), 400.0 * 0.04, 1e-12);  // (1 - 0.8)^2 = 0.04
}

TEST(Proximity, ZeroBeyondRangeAndWithoutAReading) {
  const Evaluator f{graph_with(kDown)};
  const AxisVector approaching = vec({0, -0.3});
  EXPECT_EQ(f(approaching, 0.05).norm(), 0.0) << "at the range: c = 0";
  EXPECT_EQ(f(approaching, 0.2).norm(), 0.0);
  EXPECT_EQ(f(approaching, std::numeric_limits<double>::infinity()).norm(), 0.0);
  EXPECT_EQ(f(approaching, std::numeric_limits<double>::quiet_NaN()).norm(), 0.0);
  EXPECT_GT(f(approaching, 0.0499).norm(), 0.0);
}

TEST(Proximity, ZeroAtRestAndWhenReceding) {
  const Evaluator f{graph_with(kDown)};
  EXPECT_EQ(f(vec({0, 0}), 0.01).norm(), 0.0);
  EXPECT_EQ(f(vec({0, 0.3}), 0.01).norm(), 0.0) << "moving away (up)";
  EXPECT_EQ(f(vec({0.5, 0}), 0.01).norm(), 0.0) << "moving across the sensing direction";
}

// The direction is normalized at build: [3, 4] -> u = (0.6, 0.8); v = x' . u; F = -c v u.
TEST(Proximity, DirectionIsNormalized) {
  const Evaluator f{graph_with("        direction: [3, 4]\n        range: 0.1\n        damping: 100")};
  const AxisVector velocity = vec({0.2, 0.1});  // v = 0.12 + 0.08 = 0.2
  const double c = 100.0 * std::pow(1.0 - 0.05 / 0.1, 2.0);
  const AxisVector force = f(velocity, 0.05);
  EXPECT_NEAR(force[0], -c * 0.2 * 0.6, 1e-12);
  EXPECT_NEAR(force[1], -c * 0.2 * 0.8, 1e-12);
  // a scaled direction gives the same force
  const Evaluator scaled{graph_with("        direction: [30, 40]\n        range: 0.1\n        damping: 100")};
  EXPECT_NEAR((scaled(velocity, 0.05) - force).norm(), 0.0, 1e-12);
}

TEST(Proximity, ReadsItsOwnChannel) {
  const Evaluator f{graph_with(std::string(kDown) + "\n        channel: 3")};
  const AxisVector approaching = vec({0, -0.3});
  EXPECT_EQ(f(approaching, 0.01, 0).norm(), 0.0) << "channel 0 is not this force's";
  EXPECT_GT(f(approaching, 0.01, 3).norm(), 0.0);
  try {
    graph_with(std::string(kDown) + "\n        channel: 8");
    FAIL() << "channel 8 is out of range";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("nodes.approach.virtual_forces[0].channel: must be below 8, found 8"),
              std::string::npos)
        << e.what();
  }
}

TEST(Proximity, ZeroDirectionIsRejected) {
  try {
    graph_with("        direction: [0, 0]\n        range: 0.1\n        damping: 100");
    FAIL();
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(), "<test>:13:20: error: nodes.approach.virtual_forces[0].direction: must not be zero");
  }
}

// Through the Controller: a node approaching under an external push is braked once in range.
TEST(Proximity, BrakesTheApproachInTheController) {
  auto g = graph_from(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0, 0]
  approach:
    type: virtual_dynamics
    reference: target
    stiffness: 0
    damping: 1
    virtual_forces:
      - type: delayed_external_force
      - type: proximity
        direction: [0, -1]
        range: 0.05
        damping: 400
  impedance:
    type: impedance
    reference: approach
    stiffness: 5000
)");
  Controller controller(g, 2);
  const RobotState robot = fake_robot(vec({0, 0}));
  controller.reset(robot);
  SensorSignals sensors = test::sensors_with_force(vec({0, -2}));
  for (int k = 0; k < 100; ++k) controller.step(robot, sensors, 0.001);
  const double v_free = controller.motion(test::node_index(*g, "approach")).dx[1];
  ASSERT_LT(v_free, 0.0);
  EXPECT_EQ(test::force_value(controller, "approach", 1).norm(), 0.0) << "nothing in range yet";
  sensors.proximity[0] = 0.01;
  controller.step(robot, sensors, 0.001);
  // computed from the velocity at the start of the period
  const double c = 400.0 * std::pow(1.0 - 0.01 / 0.05, 2.0);
  EXPECT_NEAR(test::force_value(controller, "approach", 1)[1], -c * v_free, 1e-12);
}

}  // namespace
}  // namespace mvdc
