// `expect:` in scenario files: read for every case and per case, checked against the metrics,
// the analysis values and the case's trace columns; and check_case's numbers on real runs.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "../runner/test_paths.h"
#include "expect/case_check.h"
#include "runner/runner.h"
#include "scenario/expectations.h"
#include "scenario/scenario.h"

namespace mvdc::expect {
namespace {

using test::source_path;

const std::string kPress = "tests/expect/scenarios/press.yaml";

std::vector<std::string> texts(const sim::ScenarioCase& c) {
  std::vector<std::string> out;
  for (const auto& e : c.expectations) out.push_back(e.scope + ": " + e.expression.text());
  return out;
}

TEST(Expectations, EveryCaseGetsTheCommonOnesThenItsOwn) {
  const auto cases = sim::load_scenario(source_path(kPress), {});
  ASSERT_EQ(cases.size(), 2u);
  EXPECT_EQ(texts(cases[0]),
            (std::vector<std::string>{"expect: finite == 1", "expect: peak_force < 15",
                                      "cases.zeta_3.expect: settling_time < 0.35",
                                      "cases.zeta_3.expect: max(abs(f_ext.z - 10), t=1.2..1.5) < 0.2"}));
  EXPECT_EQ(texts(cases[1]), (std::vector<std::string>{"expect: finite == 1", "expect: peak_force < 15",
                                                       "cases.zeta_4.expect: abs(steady_state_error) < 0.01"}));
  // a case's expect: is not an override: zeta_3 has no overrides and runs the file's graph
  EXPECT_EQ(cases[0].effective_yaml.find("expect: abs"), std::string::npos);
  EXPECT_EQ(cases[0].expectations[3].expression.source().start.to_string(), source_path(kPress) + ":39:9");
}

TEST(Expectations, NamesAreTheSummaryMetricsAndTheAnalysisValues) {
  const auto metrics = sim::summary_metric_names();
  for (const char* name : {"peak_force", "settling_time", "steady_state_error", "late_ripple", "finite"})
    EXPECT_NE(std::find(metrics.begin(), metrics.end(), name), metrics.end()) << name;
  EXPECT_EQ(sim::analysis_metric_names(),
            (std::vector<std::string>{"delay_margin_s", "continuous_delay_margin_s", "configured_spectral_radius",
                                      "configured_dead_time_stable", "dominant_damping_ratio", "least_damping_ratio",
                                      "stick_slip_frequency_hz"}));
}

TEST(Expectations, TraceColumnsAreKnownBeforeTheRun) {
  const auto cases = sim::load_scenario(source_path(kPress), {});
  const auto columns = sim::trace_columns(cases[0]);
  sim::TraceColumns trace;
  sim::RunOptions options;
  options.trace_sink = &trace;
  sim::ScenarioCase shorter = cases[0];
  shorter.duration = 0.01;
  sim::run_case(shorter, options);
  EXPECT_EQ(trace.columns(), columns);
  EXPECT_EQ(trace.rows(), 10u);  // t = 0 .. 9 ms
  EXPECT_EQ(columns.front(), "t");
  EXPECT_NE(std::find(columns.begin(), columns.end(), "f_ext.z"), columns.end());
  EXPECT_NE(std::find(columns.begin(), columns.end(), "tau.2"), columns.end());
}

// check_case on real runs: windows over the time column have closed forms; the analysis value is
// docs/analysis.md's margin for zeta = 3
TEST(CheckCase, WindowsAndAnalysisOnARun) {
  sim::ScenarioOptions options;
  options.cases = {"zeta_3"};
  options.sets =
      parse_set_arguments({"expect=[\"mean(t, t=0..1) == 0\", \"max(t, t=0.2..0.5) < 0.4995\", "
                           "\"min(t, t=0.25..1) < 0.2495\", \"delay_margin_s > 0.0223 and delay_margin_s < 0.0225\"]"});
  const auto cases = sim::load_scenario(source_path(kPress), options);
  ASSERT_EQ(cases.size(), 1u);
  const CaseResult r = check_case(cases[0], nullptr);
  EXPECT_TRUE(r.run_error.empty()) << r.run_error;
  ASSERT_EQ(r.expectations.size(), 6u);
  // samples at t = k ms, k = 0 .. 1000 in the window: the mean is 0.5 s; both ends are inclusive
  EXPECT_FALSE(r.expectations[0].pass);
  EXPECT_EQ(r.expectations[0].measured, "mean(t, t=0..1) = 0.5, bound == 0");
  EXPECT_FALSE(r.expectations[1].pass);
  EXPECT_EQ(r.expectations[1].measured, "max(t, t=0.2..0.5) = 0.5, bound < 0.4995");
  EXPECT_FALSE(r.expectations[2].pass);
  EXPECT_EQ(r.expectations[2].measured, "min(t, t=0.25..1) = 0.25, bound < 0.2495");
  // 22.38 ms (sampled loop, docs/analysis.md), the number `mvdc analyze` prints
  EXPECT_TRUE(r.expectations[3].pass) << r.expectations[3].measured;
  EXPECT_EQ(r.expectations[3].measured.rfind("delay_margin_s = 0.0223", 0), 0u) << r.expectations[3].measured;
  // the case's own expectations still follow the (replaced) common ones
  EXPECT_EQ(r.expectations[4].expression, "settling_time < 0.35");
}

TEST(CheckCase, AFailingRunFailsEveryExpectationWithItsMessage) {
  sim::ScenarioOptions options;
  options.cases = {"zeta_4"};
  auto cases = sim::load_scenario(source_path(kPress), options);
  // out of reach of the 1 m arm: validation refuses this in a file, so it is set on the loaded
  // case to make the run itself fail
  AxisVector far(2);
  far << 2.5, 0.0;
  cases[0].robot.initial_tool_position = far;
  const CaseResult r = check_case(cases[0], nullptr);
  ASSERT_EQ(r.expectations.size(), 3u);
  for (const auto& e : r.expectations) {
    EXPECT_FALSE(e.pass);
    EXPECT_EQ(e.measured, r.run_error);
  }
  EXPECT_EQ(r.run_error.rfind("the run failed: " + source_path(kPress) + ": robot: initial configuration: ", 0), 0u)
      << r.run_error;
}

// A condition on f_friction.* holds for a frictionless case too (a friction sweep's baseline):
// its trace.csv has no such column, the condition reads 0 there. Before, the load failed with
// "unknown trace column 'f_friction.x'".
TEST(CheckCase, FrictionColumnsReadZeroOnAFrictionlessCase) {
  sim::ScenarioOptions options;
  options.cases = {"zeta_3"};
  options.sets = parse_set_arguments({"duration=0.3",
                                      "expect=[\"max(abs(f_friction.x), t=0..0.3) == 0\", "
                                      "\"mean(f_friction.z, t=0.1..0.2) < 1e-12\"]"});
  const auto cases = sim::load_scenario(source_path(kPress), options);
  ASSERT_EQ(cases.size(), 1u);
  ASSERT_FALSE(sim::has_friction(cases[0]));
  const auto columns = sim::trace_columns(cases[0]);
  EXPECT_EQ(std::find(columns.begin(), columns.end(), "f_friction.x"), columns.end());  // trace.csv unchanged
  const CaseResult r = check_case(cases[0], nullptr);
  EXPECT_TRUE(r.run_error.empty()) << r.run_error;
  ASSERT_EQ(r.expectations.size(), 4u);  // and the case's own two
  EXPECT_TRUE(r.expectations[0].pass) << r.expectations[0].measured;
  EXPECT_EQ(r.expectations[0].measured, "max(abs(f_friction.x), t=0..0.3) = 0, bound == 0");
  EXPECT_TRUE(r.expectations[1].pass) << r.expectations[1].measured;
  // a column no case can have is still an error at load
  options.sets = parse_set_arguments({"expect=[\"max(f_friction.y, t=0..1) == 0\"]"});
  EXPECT_THROW(sim::load_scenario(source_path(kPress), options), ConfigError);
}

}  // namespace
}  // namespace mvdc::expect
