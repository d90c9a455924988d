// The closed loop on the paper scenario, and what a run writes.
#include "runner/runner.h"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "test_paths.h"
#include "tests/support/metrics.h"

namespace mvdc::sim {
namespace {

using test::source_path;

using test::metric;

ScenarioCase paper_case(std::vector<std::string> sets = {}) {
  return load_scenario(source_path("graphs/paper/paper_scenario.yaml"), {parse_set_arguments(sets), {}}).front();
}

// Issue 3: the MVDFC graph on the paper scenario with zeta = 3 holds 10 N +- 0.1 N. Measured:
// steady-state error 6e-14 N, peak 10.25 N, settling (2 %) 0.213 s after the integral switches on.
TEST(Run, PaperScenarioHoldsTenNewtons) {
  const RunResult r = run_case(paper_case(), {});
  ASSERT_TRUE(r.completed);
  EXPECT_EQ(r.fault_steps, 0);
  EXPECT_NEAR(metric(r.metrics, "steady_state_error"), 0.0, 0.1);
  EXPECT_LT(metric(r.metrics, "late_ripple"), 0.1);    // peak-to-peak over the last 0.5 s
  EXPECT_LT(metric(r.metrics, "settling_time"), 0.5);  // s after the integral switched on
  EXPECT_LT(metric(r.metrics, "peak_force"), 11.0);
  // contact starts where the tool reaches the surface: 5 cm of travel toward X0 = -0.505 m
  EXPECT_GT(metric(r.metrics, "contact_time"), 0.3);
  EXPECT_LT(metric(r.metrics, "contact_time"), 1.0);
  // the integral switches on after the sensed force (10 ms late) rises above 1 N
  EXPECT_GT(metric(r.metrics, "integral_on_time"), metric(r.metrics, "contact_time") + 0.0095);
}

TEST(Run, WritesTraceSummaryPlotAndEffectiveConfigWhole) {
  test::TempDir dir;
  RunOptions o;
  o.case_dir = dir / "default";
  const RunResult r = run_case(paper_case({"duration=0.5"}), o);
  ASSERT_TRUE(r.completed);
  std::ifstream trace(dir / "default/trace.csv");
  std::string header, line;
  std::getline(trace, header);
  for (const char* column :
       {"t,", "ee.x,", "ee.z,", "f_ext.x,", "f_ext.z,", "f_sensed.x,", "f_sensed.z,", "force_control.z,",
        "admittance.x,", "admittance.z,", "force_control.force_error_integral.integral.z,",
        "force_control.force_error_integral.active.z,", "tau.1,", "tau.2,"}) {
    EXPECT_NE(header.find(column), std::string::npos) << column;
  }
  long rows = 0;
  while (std::getline(trace, line)) ++rows;
  EXPECT_EQ(rows, 500);  // one row per 1 ms control step
  EXPECT_NE(test::read_text(dir / "default/summary.json").find("\"steady_state_error\""), std::string::npos);
  EXPECT_NE(test::read_text(dir / "default/effective.yaml").find("force_control"), std::string::npos);
  // no temporary file is left behind
  for (const auto& e : std::filesystem::directory_iterator(dir / "default")) {
    EXPECT_EQ(e.path().string().find(".tmp-"), std::string::npos) << e.path();
  }
}

// outputs.trace_every: N keeps rows 0, N, 2N, ... of the full trace, byte for byte.
TEST(Run, TraceEveryKeepsEveryNthRowOfTheFullTrace) {
  test::TempDir full, every;
  run_case(paper_case({"duration=0.5"}), {full / "c", true, false});
  run_case(paper_case({"duration=0.5", "outputs.trace_every=7"}), {every / "c", true, false});
  std::ifstream a(full / "c/trace.csv"), b(every / "c/trace.csv");
  std::string header_a, header_b, line;
  std::getline(a, header_a);
  std::getline(b, header_b);
  EXPECT_EQ(header_a, header_b);
  std::vector<std::string> kept;
  for (long k = 0; std::getline(a, line); ++k) {
    if (k % 7 == 0) kept.push_back(line);
  }
  std::vector<std::string> got;
  while (std::getline(b, line)) got.push_back(line);
  EXPECT_EQ(got.size(), 72u);  // steps 0, 7, ..., 497 of 500
  EXPECT_EQ(got, kept);
}

TEST(Run, TwoRunsAreBitwiseIdentical) {
  test::TempDir a, b;
  run_case(paper_case({"duration=0.8", "sensors.force.noise_std=0.2", "sensors.force.seed=7"}), {a / "c", true, false});
  run_case(paper_case({"duration=0.8", "sensors.force.noise_std=0.2", "sensors.force.seed=7"}), {b / "c", true, false});
  const std::string ta = test::read_text(a / "c/trace.csv");
  EXPECT_GT(ta.size(), 10000u);
  EXPECT_EQ(ta, test::read_text(b / "c/trace.csv"));
}

TEST(Run, ContactLossEventRemovesTheForce) {
  auto c = paper_case({"duration=2.5"});
  EventSpec loss;
  loss.time = 2.0;
  loss.object = "workpiece";
  loss.object_index = 0;
  c.events.push_back(loss);
  const RunResult r = run_case(c, {});
  // metrics judge up to the loss; the excursions describe the 0.5 s after it
  EXPECT_NEAR(metric(r.metrics, "steady_state_error"), 0.0, 0.1);
  EXPECT_TRUE(std::isfinite(metric(r.metrics, "loss_excursion_toward")));
  EXPECT_TRUE(std::isfinite(metric(r.metrics, "loss_excursion_away")));
}

}  // namespace
}  // namespace mvdc::sim
