// Faults injected from scenario YAML, end to end: finite torques, the fault reported, recovery.
#include <cmath>

#include <gtest/gtest.h>

#include "runner/runner.h"
#include "tests/support/metrics.h"

namespace mvdc::sim {
namespace {

using test::metric;

RunResult run_with_fault(const std::string& fault) {
  // the paper scenario pressing 10 N; a 50 ms fault of the force sensor at t = 1.5 s
  ScenarioOptions o;
  o.sets = parse_set_arguments(
      {"duration=2.5", "events=[{time: 1.5, fault: " + fault + ", sensor: force, duration: 0.05, magnitude: 30}]",
       "controller.safety={max_force_age: 3}"});
  auto cases = load_scenario(std::string(MVDC_SOURCE_DIR) + "/graphs/paper/paper_scenario.yaml", o);
  return run_case(cases.front(), {});
}

TEST(FaultInjection, EachFaultIsReportedAndRecovered) {
  for (const char* fault : {"nan", "freeze", "dropout", "spike"}) {
    SCOPED_TRACE(fault);
    const RunResult r = run_with_fault(fault);
    ASSERT_TRUE(r.completed);
    EXPECT_EQ(metric(r.metrics, "finite"), 1.0);
    // nan: every faulty period is reported; dropout: the first period still carries the last new
    // sample, the counter then stands for 3 periods (max_force_age) -> periods 4..50 are stale; a frozen value or a
    // spike looks like data (not a fault) — the spike shows as a force excursion instead
    const std::string f = fault;
    if (f == "nan") {
      EXPECT_EQ(r.fault_steps, 50);
    }
    if (f == "dropout") {
      EXPECT_EQ(r.fault_steps, 47);
    }
    if (f == "freeze" || f == "spike") {
      EXPECT_EQ(r.fault_steps, 0);
    }
    // back at 10 N before the end
    EXPECT_NEAR(metric(r.metrics, "steady_state_error"), 0.0, 0.1);
  }
}

}  // namespace
}  // namespace mvdc::sim
