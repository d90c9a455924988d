// The one closed loop (sim/runner/closed_loop.h): run_case is the loop plus files, events and
// faults act in it, an observer sees every step.
#include "sim/runner/closed_loop.h"

#include <cmath>

#include <gtest/gtest.h>

#include "sim/runner/runner.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

ScenarioCase load_case(const std::string& file, std::vector<std::string> sets, const std::string& name = {}) {
  ScenarioOptions o;
  o.sets = parse_set_arguments(sets);
  if (!name.empty()) o.cases = {name};
  return load_scenario(test::source_path(file), o).front();
}

struct CountingObserver : StepObserver {
  void on_step(const ClosedLoop& loop) override {
    EXPECT_NEAR(loop.time(), static_cast<double>(steps) * loop.scenario().control_period, 1e-12);
    ++steps;
    contact_steps += loop.in_contact();
  }
  long steps = 0;
  long contact_steps = 0;
};

TEST(ClosedLoop, RunCaseIsTheLoopPlusFiles) {
  const ScenarioCase c = load_case("graphs/paper/paper_scenario.yaml", {"duration=1.0"});
  ClosedLoop loop(c);
  CountingObserver seen;
  ASSERT_TRUE(loop.run(nullptr, &seen));
  EXPECT_EQ(seen.steps, 1000);
  EXPECT_EQ(loop.steps(), 1000);
  EXPECT_EQ(loop.series().t.size(), 1000u);
  long pressing = 0;
  for (double f : loop.series().force) pressing += f > 0.0;
  EXPECT_EQ(seen.contact_steps, pressing);  // contact from 0.633 s: 367 steps
  EXPECT_EQ(pressing, 367);
  const RunResult r = run_case(c, {});
  ASSERT_EQ(r.metrics.size(), loop.metrics().size());
  for (std::size_t i = 0; i < r.metrics.size(); ++i) {
    const double a = r.metrics[i].second, b = loop.metrics()[i].second;
    EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << r.metrics[i].first << ": " << a << " vs " << b;
  }
}

TEST(ClosedLoop, CancelledBeforeTheFirstStep) {
  const ScenarioCase c = load_case("graphs/paper/paper_scenario.yaml", {"duration=0.1"});
  ClosedLoop loop(c);
  const std::atomic<bool> cancel{true};
  EXPECT_FALSE(loop.run(&cancel));
  EXPECT_EQ(loop.steps_done(), 0);
}

TEST(ClosedLoop, FaultsAndObjectEventsActInTheLoop) {
  // a NaN fault of the force sensor 1.0..1.05 s, then the workpiece removed at 1.5 s
  const ScenarioCase c =
      load_case("graphs/paper/contact_loss.yaml",
                {"duration=2.0",
                 "events=[{time: 1.0, fault: nan, sensor: force, duration: 0.05}, {time: 1.5, remove: workpiece}]"},
                "zeta2_4");
  ClosedLoop loop(c);
  ASSERT_TRUE(loop.run());
  const MetricSeries& s = loop.series();
  long nan_steps = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const bool in_fault = s.t[i] + 1e-9 >= 1.0 && s.t[i] + 1e-9 < 1.05;
    EXPECT_EQ(std::isnan(s.sensed_force[i]), in_fault) << s.t[i];
    nan_steps += std::isnan(s.sensed_force[i]);
    EXPECT_TRUE(std::isfinite(s.force[i])) << s.t[i];
  }
  EXPECT_EQ(nan_steps, 50);
  EXPECT_EQ(loop.fault_steps(), 50);  // every NaN period reported by the controller
  EXPECT_DOUBLE_EQ(loop.loss_time(), 1.5);
  EXPECT_GT(s.force[1499], 5.0);  // pressing until the removal
  EXPECT_EQ(s.force[1600], 0.0);  // nothing to press after it
  EXPECT_EQ(run_case(c, {}).fault_steps, 50);
}

TEST(ClosedLoop, AForceFaultOnASensorGraphActsOnTheWristReading) {
  // a graph with `sensor:` reads the wrist reading, not `force`: a NaN fault of the force sensor
  // 0.3..0.35 s (after the 0.2 s tare) is a NaN reading, reported by the controller every period
  const ScenarioCase c =
      load_case("graphs/paper/panda_wrist_sensor.yaml",
                {"duration=0.5", "events=[{time: 0.3, fault: nan, sensor: force, duration: 0.05}]"}, "conditioned");
  ClosedLoop loop(c);
  ASSERT_TRUE(loop.run());
  const MetricSeries& s = loop.series();
  long nan_steps = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const bool in_fault = s.t[i] + 1e-9 >= 0.3 && s.t[i] + 1e-9 < 0.35;
    EXPECT_EQ(std::isnan(s.sensed_force[i]), in_fault) << s.t[i];
    nan_steps += std::isnan(s.sensed_force[i]);
  }
  EXPECT_EQ(nan_steps, 50);
  EXPECT_EQ(loop.fault_steps(), 50);
}

}  // namespace
}  // namespace mvdc::sim
