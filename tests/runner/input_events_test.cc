// Scenario `set:` events (scenario/scenario.cc, closed_loop.cc): read and checked at load, handed
// to Controller::set_input at the first control step at or after their time, ramped when asked.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner/closed_loop.h"
#include "runner/runner.h"
#include "studies/sweep.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

// the target's position (x, z) after every control step
struct TargetObserver : StepObserver {
  explicit TargetObserver(int node) : target(node) {}
  void on_step(const ClosedLoop& loop) override {
    const NodeMotion& m = loop.controller().motion(target);
    x.push_back(m.x[0]);
    z.push_back(m.x[1]);
    dx_zero = dx_zero && m.dx.isZero(0.0) && m.ddx.isZero(0.0);
  }
  int target;
  std::vector<double> x, z;
  bool dx_zero = true;
};

TEST(InputEvents, ReadSortedWithTheirValuesBroadcast) {
  const auto cases = load_scenario(test::source_path("tests/runner/input_scenarios/move_target.yaml"), {});
  ASSERT_EQ(cases.size(), 1u);
  const auto& events = cases[0].events;
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].action, EventSpec::Action::kSet);
  EXPECT_DOUBLE_EQ(events[0].time, 0.5005);  // sorted by time
  EXPECT_DOUBLE_EQ(events[0].ramp, 0.0);
  ASSERT_EQ(events[0].inputs.size(), 1u);
  EXPECT_EQ(events[0].inputs[0].name, "target.position");
  EXPECT_EQ(events[0].inputs[0].input, cases[0].graph->find_input("target.position"));
  EXPECT_EQ(events[0].inputs[0].values, (std::vector<double>{-0.46, -0.46}));  // one number: every entry
  EXPECT_DOUBLE_EQ(events[1].ramp, 0.1);
  EXPECT_EQ(events[1].inputs[0].values, (std::vector<double>{0.5, -0.45}));
}

TEST(InputEvents, ApplyAtTheFirstStepAtOrAfterTheirTimeAndRamp) {
  const auto cases = load_scenario(test::source_path("tests/runner/input_scenarios/move_target.yaml"), {});
  const ScenarioCase& c = cases[0];
  ClosedLoop loop(c);
  TargetObserver seen(c.graph->find("target"));
  loop.add_observer(seen);
  ASSERT_TRUE(loop.run());
  ASSERT_EQ(seen.x.size(), 1500u);
  // the YAML value up to the step at 0.500 s; the step at 0.501 s (the first at or after 0.5005 s) has the new one
  EXPECT_EQ(seen.x[500], 0.5);
  EXPECT_EQ(seen.z[500], -0.505);
  EXPECT_EQ(seen.x[501], -0.46);
  EXPECT_EQ(seen.z[501], -0.46);
  // the ramp from (-0.46, -0.46) to (0.5, -0.45) over 100 periods: step 1000 + k holds (k + 1) / 100 of it
  EXPECT_EQ(seen.x[999], -0.46);
  for (int k = 0; k < 100; ++k) {
    const double s = (k + 1) / 100.0;
    EXPECT_NEAR(seen.x[static_cast<std::size_t>(1000 + k)], -0.46 + s * 0.96, 1e-15) << k;
    EXPECT_NEAR(seen.z[static_cast<std::size_t>(1000 + k)], -0.46 + s * 0.01, 1e-15) << k;
  }
  EXPECT_EQ(seen.x[1099], 0.5);  // exact at the end
  EXPECT_EQ(seen.z[1099], -0.45);
  EXPECT_EQ(seen.x[1499], 0.5);
  EXPECT_TRUE(seen.dx_zero);  // a target is at rest between its values
}

// The trace of a run with events is the same, bit for bit, every time (the input schedule is data).
TEST(InputEvents, RunsWithEventsAreDeterministic) {
  const auto cases = load_scenario(test::source_path("tests/runner/input_scenarios/move_target.yaml"), {});
  auto torques = [&] {
    ClosedLoop loop(cases[0]);
    std::vector<double> out;
    while (!loop.finished()) {
      loop.step();
      for (int j = 0; j < loop.joints(); ++j) out.push_back(loop.output().torque[j]);
    }
    return out;
  };
  const std::vector<double> a = torques(), b = torques();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

// A ramp on an input that is applied at once only (a plugin's `goal`, like a trajectory's) is a
// located error at the event's ramp:; without ramp: the same event is fine and applies at its step.
TEST(InputEvents, ARampOnAnInputAppliedAtOnceOnlyIsALocatedError) {
  test::TempDir dir;
  const std::string scenario = R"(duration: 0.1
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
controller:
  axes: [x, z]
  control_period: 0.001
  plugins: [)" + std::string(GOAL_SOURCE_PLUGIN_PATH) +
                               R"(]
  nodes:
    goal:
      type: goal_source
    impedance:
      type: impedance
      reference: goal
      stiffness: 5000
      damping_ratio: 1
events:
  - time: 0.05
    set:
      goal.goal: [0.5, -0.46, 1.0]
)";
  std::ofstream(dir / "ramped.yaml") << scenario << "    ramp: 0.02\n";
  std::string message;
  try {
    load_scenario(dir / "ramped.yaml", {});
  } catch (const ConfigError& e) {
    message = e.what();
  }
  EXPECT_EQ(message, dir / "ramped.yaml" +
                         ":21:11: error: events[0].ramp: goal.goal cannot be ramped (it is applied at once): set it in "
                         "an event without ramp:");
  std::ofstream(dir / "at_once.yaml") << scenario;
  const auto cases = load_scenario(dir / "at_once.yaml", {});
  ClosedLoop loop(cases[0]);
  TargetObserver seen(cases[0].graph->find("goal"));
  loop.add_observer(seen);
  ASSERT_TRUE(loop.run());
  EXPECT_EQ(seen.z[49], -0.45);
  EXPECT_EQ(seen.z[50], -0.46);
}

// A set: value refused at run time (a hand-made case that bypassed the load check, which makes
// `admittance.stiffness: -500` a located error in a file) changes nothing, does not stop the run,
// sets limit bit 64 in the step it was handed to and is counted in summary.json.
TEST(InputEvents, ARefusedRunTimeValueIsCountedInTheSummary) {
  ScenarioOptions o;
  o.cases = {"instant"};
  o.sets = parse_set_arguments({"duration=2.1"});
  ScenarioCase c = load_scenario(test::source_path("graphs/tasks/retune.yaml"), o).front();
  int refused = 0;
  for (EventSpec& e : c.events) {
    for (InputSetting& setting : e.inputs) {
      if (setting.name == "admittance.stiffness") {
        setting.values = {-500.0};
        ++refused;
      }
    }
  }
  ASSERT_EQ(refused, 1);
  test::TempDir dir;
  RunOptions ro;
  ro.case_dir = dir / "instant";
  ro.write_plot = false;
  const RunResult r = run_case(c, ro);
  ASSERT_TRUE(r.completed);
  EXPECT_EQ(r.fault_steps, 0);
  EXPECT_EQ(r.rejected_inputs, 1);  // the stiffness; the damping ratio of the same event was taken
  const std::string summary = test::read_text(dir / "instant/summary.json");
  EXPECT_TRUE(summary.ends_with(",\n  \"rejected_inputs\": 1\n}\n")) << summary;
  EXPECT_EQ(summary.find("fault_steps"), std::string::npos);
  // the limits column: 64 in the row of t = 2 s only (the step the event was handed to)
  auto fields = [](const std::string& row) {
    std::vector<std::string> out;
    std::stringstream in(row);
    for (std::string field; std::getline(in, field, ',');) out.push_back(field);
    return out;
  };
  std::ifstream trace(dir / "instant/trace.csv");
  std::string line;
  std::getline(trace, line);
  const std::vector<std::string> header = fields(line);
  const auto limits = static_cast<std::size_t>(std::find(header.begin(), header.end(), "limits") - header.begin());
  ASSERT_LT(limits, header.size());
  std::vector<long> flagged;
  for (long row = 0; std::getline(trace, line); ++row) {
    if (std::stol(fields(line).at(limits)) & 64) flagged.push_back(row);
  }
  EXPECT_EQ(flagged, (std::vector<long>{2000}));
}

// summary.csv has the counts' columns only when some run of the table has one.
TEST(InputEvents, SummaryTableCountsColumnsOnlyWhenSomeRunHasOne) {
  std::vector<SweepRun> runs(2);
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i].index = static_cast<long>(i);
    runs[i].case_name = i == 0 ? "a" : "b";
    runs[i].result.metrics = {{"peak_force", 10.5}};
  }
  EXPECT_EQ(sweep_summary_csv({}, runs, true), "run,case,peak_force\n0,a,10.5\n1,b,10.5\n");
  runs[1].result.rejected_inputs = 3;
  EXPECT_EQ(sweep_summary_csv({}, runs, true), "run,case,peak_force,rejected_inputs\n0,a,10.5,0\n1,b,10.5,3\n");
  runs[0].result.fault_steps = 7;
  EXPECT_EQ(sweep_summary_csv({}, runs, true),
            "run,case,peak_force,fault_steps,rejected_inputs\n0,a,10.5,7,0\n1,b,10.5,0,3\n");
}

}  // namespace
}  // namespace mvdc::sim
