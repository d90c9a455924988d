// The one closed loop (runner/closed_loop.h): run_case is the loop plus files, events and
// faults act in it, an observer sees every step.
#include "runner/closed_loop.h"

#include <cmath>
#include <stdexcept>

#include <gtest/gtest.h>

#include "runner/metric_recorder.h"
#include "runner/runner.h"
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
  MetricRecorder metrics(loop);
  CountingObserver seen;
  loop.add_observer(metrics);
  loop.add_observer(seen);
  ASSERT_TRUE(loop.run());
  EXPECT_EQ(seen.steps, 1000);
  EXPECT_EQ(loop.steps(), 1000);
  EXPECT_EQ(metrics.series().t.size(), 1000u);
  long pressing = 0;
  for (double f : metrics.series().force) pressing += f > 0.0;
  EXPECT_EQ(seen.contact_steps, pressing);  // contact from 0.633 s: 367 steps
  EXPECT_EQ(pressing, 367);
  const RunResult r = run_case(c, {});
  ASSERT_EQ(r.metrics.size(), metrics.metrics().size());
  for (std::size_t i = 0; i < r.metrics.size(); ++i) {
    const double a = r.metrics[i].second, b = metrics.metrics()[i].second;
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
  MetricRecorder metrics(loop);
  loop.add_observer(metrics);
  ASSERT_TRUE(loop.run());
  const MetricSeries& s = metrics.series();
  long nan_steps = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const bool in_fault = s.t[i] + 1e-9 >= 1.0 && s.t[i] + 1e-9 < 1.05;
    EXPECT_EQ(std::isnan(s.sensed_force[i]), in_fault) << s.t[i];
    nan_steps += std::isnan(s.sensed_force[i]);
    EXPECT_TRUE(std::isfinite(s.force[i])) << s.t[i];
  }
  EXPECT_EQ(nan_steps, 50);
  EXPECT_EQ(loop.fault_steps(), 50);  // every NaN period reported by the controller
  EXPECT_DOUBLE_EQ(metrics.loss_time(), 1.5);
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
  MetricRecorder metrics(loop);
  loop.add_observer(metrics);
  ASSERT_TRUE(loop.run());
  const MetricSeries& s = metrics.series();
  long nan_steps = 0;
  for (std::size_t i = 0; i < s.t.size(); ++i) {
    const bool in_fault = s.t[i] + 1e-9 >= 0.3 && s.t[i] + 1e-9 < 0.35;
    EXPECT_EQ(std::isnan(s.sensed_force[i]), in_fault) << s.t[i];
    nan_steps += std::isnan(s.sensed_force[i]);
  }
  EXPECT_EQ(nan_steps, 50);
  EXPECT_EQ(loop.fault_steps(), 50);
}

// The metrics are an observer of the loop: a MetricRecorder's metrics are compute_metrics of the
// series it recorded (with the case's inputs), and a loop without one runs the same steps to the
// same state: the workpiece removed at 1.5 s.
TEST(ClosedLoop, MetricsAreAnObserverAndTheLoopRunsWithoutOne) {
  const ScenarioCase c = load_case("graphs/paper/contact_loss.yaml",
                                   {"duration=2.0", "events=[{time: 1.5, remove: workpiece}]"}, "zeta2_4");
  ClosedLoop loop(c);
  MetricRecorder metrics(loop);
  loop.add_observer(metrics);
  ASSERT_TRUE(loop.run());
  const MetricSeries& s = metrics.series();
  ASSERT_EQ(s.t.size(), 2000u);
  MetricsInput in;
  in.desired_force = c.metrics.desired_force;
  in.settle_band = c.metrics.settle_band;
  in.loss_time = 1.5;
  in.loss_after = c.metrics.loss_after;
  EXPECT_EQ(metrics.loss_time(), 1.5);
  EXPECT_EQ(metrics.judged_loss_time(), 1.5);
  const Metrics expected = compute_metrics(s, in), m = metrics.metrics();
  ASSERT_EQ(m.size(), expected.size());
  for (std::size_t i = 0; i < m.size(); ++i) {
    EXPECT_EQ(m[i].first, expected[i].first);
    const double a = m[i].second, b = expected[i].second;
    EXPECT_TRUE(a == b || (std::isnan(a) && std::isnan(b))) << m[i].first << ": " << a << " vs " << b;
  }
  // pressing from the step at 0.851 s to the one at 1.5 s (which still reads the period before the
  // removal): 650 steps
  long pressing = 0;
  for (double f : s.force) pressing += f > 0.0;
  EXPECT_EQ(pressing, 650);
  EXPECT_EQ(s.force[850], 0.0);
  EXPECT_GT(s.force[851], 0.0);
  EXPECT_GT(s.force[1500], 0.0);
  EXPECT_EQ(s.force[1501], 0.0);

  ClosedLoop bare(c);
  CountingObserver seen;
  bare.add_observer(seen);
  ASSERT_TRUE(bare.run());
  EXPECT_EQ(seen.steps, 2000);
  EXPECT_EQ(seen.contact_steps, pressing);
  EXPECT_EQ(bare.fault_steps(), 0);
  EXPECT_FALSE(bare.in_contact());  // nothing to press after the removal
  // the same world, bit for bit: the recorder only reads the loop
  for (int a = 0; a < bare.robot().x.size(); ++a) EXPECT_EQ(bare.robot().x[a], loop.robot().x[a]) << a;
  EXPECT_EQ(bare.tool_position()[metrics.axis()], s.position.back());

  // a recorder attached after the first step would judge a part of the run: refused
  ClosedLoop late_loop(c);
  late_loop.step();
  MetricRecorder late(late_loop);
  late_loop.add_observer(late);
  late_loop.step();
  EXPECT_THROW(late.metrics(), std::logic_error);
  // and a loop takes at most kMaxObservers
  for (int k = 1; k < ClosedLoop::kMaxObservers; ++k) late_loop.add_observer(seen);
  EXPECT_THROW(late_loop.add_observer(seen), std::logic_error);
}

}  // namespace
}  // namespace mvdc::sim
