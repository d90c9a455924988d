// Phases (`phases:`, framework/phases.h): conditions compiled from the expression language, entry
// values with ramps, `for:` debounce, timeouts and `on_fault:`, and the refusals of the section.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "framework/expression.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::graph_from;
using test::sensors_with_force;
using test::vec;

// kMvdfcGraph (tool 5 cm above the surface) with a guarded approach, a press and a lift
const std::string kPhasedGraph = std::string(test::kMvdfcGraph) + R"(
phases:
  - name: approach
    set: {target.position: [0.5, -0.6]}
    until: force.z > 2 or proximity < 0.005
    for: 0.01
  - name: press
    set: {force_control.force_error_integral.desired_force: [0, 15], target.position: [0.5, -0.55]}
    ramp: 0.02
    until: phase_time >= 0.1
    on_fault: stop
  - name: lift
    set: {target.position: [0.5, -0.4], force_control.force_error_integral.desired_force: 0}
    until: moved > 0.02
  - name: stop
    timeout: 0.05
    on_fault: approach
)";

std::string error_of(const std::string& yaml) {
  try {
    graph_from(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(Phases, ACompiledConditionGivesTheValueOfTheTree) {
  const std::string names[] = {"a", "b.x", "c"};
  const double values[] = {1.5, -2.0, 0.0};
  struct Values : ExpressionContext {
    std::optional<double> value(std::string_view name) const override {
      if (name == "a") return 1.5;
      if (name == "b.x") return -2.0;
      return 0.0;
    }
  } context;
  for (const char* text :
       {"a + b.x * 2 - c / 4", "-a < b.x or not (c > 0)", "abs(b.x) >= a and a != 1.5",
        "max(a, b.x, c) - min(a, b.x) + mean(a, c) * rms(a, b.x)", "a == 1.5 and (c < 1 or b.x > 0)", "1 / c"}) {
    const Expression e = Expression::parse(text, {});
    EXPECT_EQ(e.compile(names).evaluate(values), e.evaluate(context)) << text;
  }
  EXPECT_EQ(Expression::parse("a > 1", {}).compile(names).evaluate(values), 1.0);
}

TEST(Phases, ACompiledConditionRefusesWindowsAndUnknownNames) {
  const std::string names[] = {"a"};
  EXPECT_THROW(Expression::parse("max(a, t=0..1) > 1", {}).compile(names), ExpressionError);
  EXPECT_THROW(Expression::parse("b > 1", {}).compile(names), ExpressionError);
}

TEST(Phases, TheGraphNamesItsSignals) {
  const auto graph = graph_from(kPhasedGraph);
  const auto& names = graph->phases().signal_names;
  const std::vector<std::string> first(names.begin(), names.begin() + 11);
  EXPECT_EQ(first, (std::vector<std::string>{"phase_time", "moved", "force_norm", "proximity", "manipulability",
                                             "force.x", "x.x", "dx.x", "force.z", "x.z", "dx.z"}));
  EXPECT_EQ(names.back(), "admittance.dx.z");
  ASSERT_EQ(graph->phases().phases.size(), 4u);
  EXPECT_EQ(graph->phases().phases[0].for_periods, 10);
  EXPECT_EQ(graph->phases().phases[0].next, 1);
  EXPECT_EQ(graph->phases().phases[3].timeout_periods, 50);
}

TEST(Phases, AGuardedMoveEndsWhenTheForceHasHeldForItsDebounce) {
  Controller controller(graph_from(kPhasedGraph), 2);
  RobotState robot = test::mvdfc_start_robot();
  SensorSignals sensors = sensors_with_force(vec({0, 0}));
  controller.reset(robot);
  EXPECT_EQ(controller.phase(), 0);
  EXPECT_EQ(controller.phase_transitions(), 0u);
  const int target = test::node_index(controller.graph(), "target");
  controller.step(robot, sensors, 0.001);
  EXPECT_EQ(controller.motion(target).x[1], -0.6);  // the entry value, from the first period
  // the force crosses 2 N at step 100; a dip at 103 restarts the debounce, so the 10 periods in a
  // row end at step 113
  for (int k = 2; k <= 200; ++k) {
    sensors.force[1] = k >= 100 && k != 103 ? 3.0 : 0.0;
    controller.step(robot, sensors, 0.001);
    if (controller.phase() != 0) {
      EXPECT_EQ(k, 113);
      break;
    }
  }
  EXPECT_EQ(controller.phase(), 1);
  EXPECT_EQ(controller.phase_transitions(), 1u);
}

TEST(Phases, EntryValuesRampAndTheNextPhaseFollowsItsCondition) {
  Controller controller(graph_from(kPhasedGraph), 2);
  RobotState robot = test::mvdfc_start_robot();
  SensorSignals sensors = sensors_with_force(vec({0, 0}));
  sensors.proximity[0] = 0.001;  // the approach ends on proximity after 10 periods
  controller.reset(robot);
  for (int k = 1; k <= 10; ++k) controller.step(robot, sensors, 0.001);
  ASSERT_EQ(controller.phase(), 1);
  // press: the target ramps from -0.6 to -0.55 over round(0.02 s / 1 ms) = 20 periods
  const int target = test::node_index(controller.graph(), "target");
  controller.step(robot, sensors, 0.001);
  EXPECT_DOUBLE_EQ(controller.motion(target).x[1], -0.6 + 0.05 / 20);
  for (int k = 2; k <= 20; ++k) controller.step(robot, sensors, 0.001);
  EXPECT_EQ(controller.motion(target).x[1], -0.55);
  // ... and ends when phase_time >= 0.1 s, after 100 periods
  for (int k = 21; k <= 99; ++k) controller.step(robot, sensors, 0.001);
  EXPECT_EQ(controller.phase(), 1);
  controller.step(robot, sensors, 0.001);
  ASSERT_EQ(controller.phase(), 2);
  // lift: the tool must move 2 cm from where it entered
  robot.x[1] += 0.019;
  controller.step(robot, sensors, 0.001);
  EXPECT_EQ(controller.phase(), 2);
  robot.x[1] += 0.0011;
  controller.step(robot, sensors, 0.001);
  EXPECT_EQ(controller.phase(), 3);
  EXPECT_EQ(controller.phase_transitions(), 3u);
}

TEST(Phases, ATimeoutIsAFaultThatEntersOnFault) {
  Controller controller(graph_from(kPhasedGraph), 2);
  RobotState robot = test::mvdfc_start_robot();
  SensorSignals sensors = sensors_with_force(vec({0, 0}));
  sensors.proximity[0] = 0.001;
  controller.reset(robot);
  for (int k = 1; k <= 10; ++k) controller.step(robot, sensors, 0.001);
  ASSERT_EQ(controller.phase(), 1);
  // a bad force in the press: its on_fault phase `stop`
  sensors.force[1] = std::nan("");
  EXPECT_NE(controller.step(robot, sensors, 0.001).faults & kFaultBadForceSignal, 0u);
  EXPECT_EQ(controller.phase(), 3);
  // stop times out after 50 periods and enters approach
  sensors.force[1] = 0.0;
  sensors.proximity[0] = 1.0;
  for (int k = 1; k <= 49; ++k) EXPECT_EQ(controller.step(robot, sensors, 0.001).faults, kFaultNone) << k;
  EXPECT_EQ(controller.phase(), 3);
  EXPECT_EQ(controller.step(robot, sensors, 0.001).faults, kFaultPhaseTimeout);
  EXPECT_EQ(controller.phase(), 0);
  EXPECT_EQ(controller.phase_transitions(), 3u);
  // reset starts again from the first phase
  controller.reset(robot);
  EXPECT_EQ(controller.phase(), 0);
  EXPECT_EQ(controller.phase_transitions(), 0u);
}

// Two trajectories in series (a wipe along x, then a slower path on the first one's axes):
// `trajectory_done` is 1 once both hold at their last waypoint, `NODE.done` each one's.
const char* const kTrajectoryGraph = R"(
axes: [x, z]
control_period: 0.001
nodes:
  wipe: {type: trajectory, start: [0.5, -0.45], waypoints: [{position: [0.6, -0.45], time: 0.05}]}
  slow: {type: trajectory, start: [0.5, -0.45], waypoints: [{position: [0.5, -0.46], time: 0.08}]}
  impedance: {type: impedance, reference: wipe, stiffness: 5000, damping_ratio: 1}
phases:
  - name: wipe
    until: wipe.done == 1 and trajectory_done == 0
  - name: wait
    until: trajectory_done == 1
  - name: lift
)";

TEST(Phases, APhaseWaitsForTheTrajectoriesToBeDone) {
  const auto graph = graph_from(kTrajectoryGraph);
  const auto& names = graph->phases().signal_names;
  ASSERT_GE(names.size(), 3u);
  EXPECT_EQ(std::vector<std::string>(names.end() - 3, names.end()),
            (std::vector<std::string>{"wipe.done", "slow.done", "trajectory_done"}));
  Controller controller(graph, 2);
  RobotState robot = test::mvdfc_start_robot();
  SensorSignals sensors = sensors_with_force(vec({0, 0}));
  controller.reset(robot);
  int wiped = -1, done = -1;
  for (int k = 1; k <= 200; ++k) {
    controller.step(robot, sensors, 0.001);
    if (wiped < 0 && controller.phase() == 1) wiped = k;
    if (done < 0 && controller.phase() == 2) done = k;
  }
  EXPECT_EQ(wiped, 50);  // wipe's last waypoint at 0.05 s: period 50 holds it, slow still moving
  EXPECT_EQ(done, 80);   // slow's at 0.08 s
  EXPECT_EQ(controller.phase_transitions(), 2u);
  // without a trajectory the signal does not exist: a located error naming the closest signal
  EXPECT_NE(
      error_of(std::string(test::kMvdfcGraph) + "phases:\n  - {name: a, until: trajectory_done == 1}\n  - {name: b}\n")
          .find("trajectory_done"),
      std::string::npos);
}

TEST(Phases, AGraphWithoutPhasesHasNone) {
  Controller controller(graph_from(test::kMvdfcGraph), 2);
  controller.reset(test::mvdfc_start_robot());
  EXPECT_EQ(controller.phase(), -1);
  EXPECT_TRUE(controller.graph().phases().empty());
}

TEST(Phases, MistakesAreLocatedErrors) {
  const std::string base = test::kMvdfcGraph;
  const auto expect_error = [&](const std::string& phases, const std::string& message) {
    EXPECT_EQ(error_of(base + phases), message) << phases;
  };
  expect_error("phases:\n  - name: a\n    until: forse.z > 2\n  - name: b\n",
               "<test>:32:12: error: phases[0].until: unknown signal 'forse.z' (did you mean 'force.z'?)");
  expect_error("phases:\n  - name: a\n    set: {target.position: [1, 2, 3]}\n",
               "<test>:32:28: error: phases[0].set.target.position: 3 values for input 'target.position', which has 2");
  expect_error("phases:\n  - name: a\n    until: phase_time > 1\n",
               "<test>:32:12: error: phases[0].until: the last phase has no phase to go to when its condition holds; "
               "give `next:` or add a phase after it");
  expect_error(
      "phases:\n  - name: a\n    timeout: 1\n",
      "<test>:32:14: error: phases[0].timeout: a timeout needs `on_fault:`, the phase to enter when it expires");
  expect_error("phases:\n  - name: a\n    on_fault: b\n",
               "<test>:32:15: error: phases[0].on_fault: no phase named 'b' (did you mean 'a'?) (the phases: a)");
  expect_error("phases:\n  - name: a\n    for: 1\n",
               "<test>:32:10: error: phases[0].for: `for:` debounces `until:`, and the phase has none");
  expect_error("phases:\n  - name: a\n  - name: a\n", "<test>:32:11: error: phases[1].name: a second phase named 'a'");
  expect_error("phases: []\n", "<test>:30:9: error: phases: an empty list; give at least one phase");
  const std::string unknown_input = error_of(base + "phases:\n  - name: a\n    set: {target.positon: [0, 0]}\n");
  EXPECT_EQ(unknown_input.rfind("<test>:32:11: error: phases[0].set.target.positon: the graph has no input "
                                "'target.positon' (did you mean 'target.position'?) (its inputs: target.position, ",
                                0),
            0u)
      << unknown_input;
}

}  // namespace
}  // namespace mvdc
