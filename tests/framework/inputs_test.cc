// Run-time inputs (framework/graph_input.h): Controller::input_id and set_input, at once and
// ramped, their checks, reset, holding, and bitwise determinism with an input schedule.
#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>
#include <vector>

#include <gtest/gtest.h>

#include "framework/graph_builder.h"
#include "framework/graph_printer.h"
#include "tests/framework/input_test_types.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::graph_from;
using test::sensors_with_force;
using test::vec;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

std::shared_ptr<const Graph> test_graph() {
  return load_graph_string(test::kInputTestGraph, test::input_test_registry(), "<test>");
}

struct Loop {
  explicit Loop(std::shared_ptr<const Graph> graph)
      : controller(std::move(graph), 2), robot(test::mvdfc_start_robot()), sensors(sensors_with_force(vec({0, 0}))) {
    controller.reset(robot);
  }
  const ControlOutput& step(double dt = 0.001) { return controller.step(robot, sensors, dt); }
  const AxisVector& x(std::string_view node) const { return controller.motion(controller.graph().find(node)).x; }
  std::vector<double> pool() const { return controller.state().pool; }
  Controller controller;
  RobotState robot;
  SensorSignals sensors;
};

TEST(Inputs, TheGraphNamesEveryInputOfItsNodes) {
  const auto graph = test_graph();
  ASSERT_EQ(graph->inputs().size(), 2u);
  const GraphInput& position = graph->inputs()[0];
  EXPECT_EQ(position.name, "target.position");
  EXPECT_EQ(position.node, graph->find("target"));
  EXPECT_EQ(position.force, -1);
  EXPECT_EQ(position.decl.size, 2);
  EXPECT_EQ(position.decl.unit, "m");
  EXPECT_TRUE(position.decl.rampable);
  EXPECT_EQ(graph->inputs()[1].name, "goal.goal");
  EXPECT_EQ(graph->inputs()[1].decl.size, 3);
  EXPECT_FALSE(graph->inputs()[1].decl.rampable);
  EXPECT_EQ(graph->find_input("goal.goal"), 1);
  EXPECT_EQ(graph->find_input("target"), -1);
  // the built-in graph: the target's position is there whatever else declares inputs
  const auto mvdfc = graph_from(test::kMvdfcGraph);
  EXPECT_GE(mvdfc->find_input("target.position"), 0);
}

TEST(Inputs, MvdcGraphListsThem) {
  EXPECT_EQ(input_list(*test_graph()),
            "run-time inputs (Controller::set_input, scenario set: events):\n"
            "  target.position: 2 values, m, rampable; the target position X0, node axes\n"
            "  goal.goal: 3 values, at once only; [position..., duration s]\n");
  const std::string text = graph_to_text(*test_graph());
  EXPECT_NE(text.find("capabilities: none (opaque to the analysis)\nrun-time inputs (Controller::set_input"),
            std::string::npos)
      << text;
}

TEST(Inputs, AnUnknownNameThrowsWithTheClosestNameAndTheList) {
  Loop loop(test_graph());
  EXPECT_EQ(loop.controller.input_id("target.position").index, 0);
  try {
    (void)loop.controller.input_id("targt.position");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "the graph has no input 'targt.position' (did you mean 'target.position'?) "
                 "(its inputs: target.position, goal.goal)");
  }
  try {
    (void)loop.controller.input_id("admittance.stiffness");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the graph has no input 'admittance.stiffness' (its inputs: target.position, goal.goal)");
  }
}

TEST(Inputs, AtOnceTheValueIsThereFromTheNextPeriod) {
  Loop loop(test_graph());
  const InputId id = loop.controller.input_id("target.position");
  const double value[] = {0.6, -0.4};
  ASSERT_TRUE(loop.controller.set_input(id, value));
  EXPECT_EQ(loop.x("target")[0], 0.5);  // handed over, not yet applied
  loop.step();
  EXPECT_EQ(loop.x("target")[0], 0.6);
  EXPECT_EQ(loop.x("target")[1], -0.4);
  loop.step();
  EXPECT_EQ(loop.x("target")[0], 0.6);  // and stays
}

// round(0.01 s / 1 ms) = 10 periods: after k periods the value is start + k/10 (target - start), exactly the target
// after 10; a missed cycle (dt = 2 ms) moves it two periods.
TEST(Inputs, ARampReachesTheValueLinearlyOverItsPeriods) {
  Loop loop(test_graph());
  const InputId id = loop.controller.input_id("target.position");
  const double value[] = {0.6, -0.405};
  ASSERT_TRUE(loop.controller.set_input(id, value, 0.0104));  // rounds to 10 periods
  const double expected_x[] = {0.51, 0.52, 0.53, 0.54, 0.55, 0.56, 0.57, 0.58, 0.59, 0.6};
  for (int k = 1; k <= 10; ++k) {
    loop.step(k == 5 ? 0.002 : 0.001);
    if (k == 5) ++k;  // the missed cycle: periods 5 and 6
    const double s = k / 10.0;
    EXPECT_NEAR(loop.x("target")[0], expected_x[k - 1], 1e-15) << k;
    EXPECT_NEAR(loop.x("target")[1], -0.505 + s * 0.1, 1e-15) << k;
  }
  EXPECT_EQ(loop.x("target")[0], 0.6);
  EXPECT_EQ(loop.x("target")[1], -0.405);
  loop.step();
  EXPECT_EQ(loop.x("target")[0], 0.6);
  // a ramp shorter than half a period is applied at once
  const double back[] = {0.5, -0.505};
  ASSERT_TRUE(loop.controller.set_input(id, back, 0.0004));
  loop.step();
  EXPECT_EQ(loop.x("target")[0], 0.5);
  EXPECT_EQ(loop.x("target")[1], -0.505);
}

TEST(Inputs, ANewValueMidRampStartsFromWhereTheRampGotTo) {
  Loop loop(test_graph());
  const InputId id = loop.controller.input_id("target.position");
  const double first[] = {0.6, -0.505};
  ASSERT_TRUE(loop.controller.set_input(id, first, 0.01));
  for (int k = 0; k < 4; ++k) loop.step();
  EXPECT_NEAR(loop.x("target")[0], 0.54, 1e-15);
  const double second[] = {0.44, -0.505};  // 0.1 below where it is, over 5 periods
  ASSERT_TRUE(loop.controller.set_input(id, second, 0.005));
  const double expected[] = {0.52, 0.50, 0.48, 0.46, 0.44};
  for (int k = 0; k < 5; ++k) {
    loop.step();
    EXPECT_NEAR(loop.x("target")[0], expected[k], 1e-15) << k;
  }
  EXPECT_EQ(loop.x("target")[0], 0.44);
  // a value set at once in the middle of a ramp ends it
  ASSERT_TRUE(loop.controller.set_input(id, first, 0.01));
  loop.step();
  ASSERT_TRUE(loop.controller.set_input(id, second));
  loop.step();
  loop.step();
  EXPECT_EQ(loop.x("target")[0], 0.44);
}

// Every rejected call returns false and changes nothing: the run goes on bit for bit as without it.
TEST(Inputs, RejectedValuesReturnFalseAndChangeNothing) {
  Loop loop(test_graph()), twin(test_graph());
  const InputId position = loop.controller.input_id("target.position");
  const InputId goal = loop.controller.input_id("goal.goal");
  // a ramp in progress, in both
  const double ramp_to[] = {0.6, -0.4};
  ASSERT_TRUE(loop.controller.set_input(position, ramp_to, 0.01));
  ASSERT_TRUE(twin.controller.set_input(position, ramp_to, 0.01));
  loop.step();
  twin.step();
  const double three[] = {0.1, 0.2, 0.3}, one[] = {0.1}, nan[] = {kNaN, 0.0}, inf[] = {0.0, kInf}, ok[] = {0.7, -0.3};
  const double goal_value[] = {0.1, 0.2, 0.5};
  EXPECT_FALSE(loop.controller.set_input(position, three));           // wrong size
  EXPECT_FALSE(loop.controller.set_input(position, one));             // wrong size
  EXPECT_FALSE(loop.controller.set_input(position, {}));              // wrong size
  EXPECT_FALSE(loop.controller.set_input(position, nan));             // not finite
  EXPECT_FALSE(loop.controller.set_input(position, inf));             // not finite
  EXPECT_FALSE(loop.controller.set_input(position, ok, -0.001));      // negative ramp
  EXPECT_FALSE(loop.controller.set_input(position, ok, kNaN));        // ramp not finite
  EXPECT_FALSE(loop.controller.set_input(position, ok, kInf));        // ramp not finite
  EXPECT_FALSE(loop.controller.set_input(position, ok, 1e300));       // more than 2^53 periods
  EXPECT_FALSE(loop.controller.set_input(goal, goal_value, 0.1));     // a ramp on a non-rampable input
  EXPECT_FALSE(loop.controller.set_input(goal, goal_value, 0.0004));  // however short
  EXPECT_FALSE(loop.controller.set_input(InputId{}, ok));             // no id
  EXPECT_FALSE(loop.controller.set_input(InputId{2}, ok));            // not an input of this graph
  EXPECT_FALSE(loop.controller.set_input(InputId{-5}, ok));
  for (int k = 0; k < 12; ++k) {
    loop.step();
    twin.step();
    ASSERT_TRUE(test::bitwise_equal(loop.x("target"), twin.x("target"))) << k;
    ASSERT_EQ(loop.pool(), twin.pool());
  }
  EXPECT_EQ(loop.x("target")[0], 0.6);
  // at once, the non-rampable input takes its value
  EXPECT_TRUE(loop.controller.set_input(goal, goal_value));
  loop.step();
  EXPECT_EQ(loop.x("goal")[0], 0.1);
  EXPECT_EQ(loop.x("goal")[1], 0.2);
}

TEST(Inputs, ResetReturnsEveryInputToItsYamlValue) {
  Loop loop(test_graph());
  const InputId id = loop.controller.input_id("target.position");
  const double value[] = {0.6, -0.4};
  ASSERT_TRUE(loop.controller.set_input(id, value));
  loop.step();
  ASSERT_EQ(loop.x("target")[0], 0.6);
  const double further[] = {0.7, -0.3};
  ASSERT_TRUE(loop.controller.set_input(id, further, 0.01));  // pending at the reset: dropped
  loop.controller.reset(loop.robot);
  EXPECT_EQ(loop.x("target")[0], 0.5);
  EXPECT_EQ(loop.x("target")[1], -0.505);
  double read[2];
  const GraphNode& target =
      loop.controller.graph().nodes()[static_cast<std::size_t>(loop.controller.graph().find("target"))];
  target.impl->read_input(
      0, std::span<const double>(loop.controller.state().pool.data() + target.state_offset, target.state_size), read);
  EXPECT_EQ(read[0], 0.5);
  EXPECT_EQ(read[1], -0.505);
  for (int k = 0; k < 20; ++k) loop.step();
  EXPECT_EQ(loop.x("target")[0], 0.5);
  EXPECT_EQ(loop.x("target")[1], -0.505);
}

TEST(Inputs, InputsWaitWhileTheVirtualObjectsHold) {
  Loop loop(test_graph());
  const InputId id = loop.controller.input_id("target.position");
  const double value[] = {0.6, -0.505};
  ASSERT_TRUE(loop.controller.set_input(id, value, 0.002));
  loop.sensors.force[1] = kNaN;  // a bad force: the virtual objects hold
  loop.step();
  EXPECT_EQ(loop.x("target")[0], 0.5);
  EXPECT_EQ(loop.controller.step(loop.robot, loop.sensors, 0.0015).faults & kFaultBadPeriod, kFaultBadPeriod);
  EXPECT_EQ(loop.x("target")[0], 0.5);
  loop.sensors.force[1] = 0.0;
  loop.step();
  EXPECT_NEAR(loop.x("target")[0], 0.55, 1e-15);
  loop.step();
  EXPECT_EQ(loop.x("target")[0], 0.6);
}

// An owner whose write_input throws (here: a negative duration) loses the value; the step reports it.
TEST(Inputs, AThrowingOwnerIsAPluginErrorAndLosesTheValue) {
  Loop loop(test_graph());
  const InputId goal = loop.controller.input_id("goal.goal");
  const double bad[] = {0.1, 0.2, -1.0};
  ASSERT_TRUE(loop.controller.set_input(goal, bad));
  EXPECT_EQ(loop.step().faults, kFaultPluginError);
  EXPECT_EQ(loop.step().faults, kFaultNone);  // dropped, not retried
  EXPECT_EQ(loop.x("goal")[0], 0.5);          // the tool position it started at
}

// In the paper's MVDFC a ramped target moves every layer with it (relative coordinates), and two
// controllers given the same input schedule produce the same bits.
TEST(Inputs, TheSameInputScheduleGivesTheSameBits) {
  auto run = [](std::vector<double>& out) {
    Loop loop(graph_from(test::kMvdfcGraph));
    const InputId id = loop.controller.input_id("target.position");
    for (int k = 0; k < 600; ++k) {
      loop.sensors.force[1] = k > 100 ? 8.0 + 0.01 * k : 0.0;
      loop.sensors.force_sample = static_cast<std::uint64_t>(k);
      if (k == 50) {
        const double v[] = {0.52, -0.51};
        ASSERT_TRUE(loop.controller.set_input(id, v, 0.2));
      }
      if (k == 150) {  // mid-ramp
        const double v[] = {0.48, -0.5};
        ASSERT_TRUE(loop.controller.set_input(id, v, 0.05));
      }
      if (k == 400) {
        const double v[] = {0.5, -0.505};
        ASSERT_TRUE(loop.controller.set_input(id, v));
      }
      const ControlOutput& o = loop.step(k == 300 ? 0.002 : 0.001);
      out.insert(out.end(), o.torque.data(), o.torque.data() + o.torque.size());
      for (const NodeMotion& m : loop.controller.state().motion)
        out.insert(out.end(), m.x.data(), m.x.data() + m.x.size());
      out.insert(out.end(), loop.controller.state().pool.begin(), loop.controller.state().pool.end());
    }
    EXPECT_EQ(loop.x("target")[0], 0.5);
  };
  std::vector<double> a, b;
  run(a);
  run(b);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

// The target's step moves the layers below it by the same amount at once (x = x_ref + e), so the
// impedance's command does not see the target step before the layers' own dynamics react.
TEST(Inputs, ATargetStepCarriesTheLayersBelowIt) {
  Loop loop(graph_from(test::kMvdfcGraph));
  for (int k = 0; k < 10; ++k) loop.step();
  const AxisVector before = loop.x("admittance");
  const double v[] = {0.51, -0.505};
  ASSERT_TRUE(loop.controller.set_input(loop.controller.input_id("target.position"), v));
  loop.step();
  EXPECT_NEAR(loop.x("force_control")[0] - before[0], 0.01, 1e-9);
  EXPECT_NEAR(loop.x("admittance")[0] - before[0], 0.01, 1e-9);
}

}  // namespace
}  // namespace mvdc
