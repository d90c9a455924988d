// The planar arm driven toward a target beyond its reach (1.7 m from the base; it reaches 1 m):
// it runs to full stretch, where the impedance's 3500 N along the arm gives no torque. The
// controller faults (kFaultCommandNotDelivered, 512 in the trace's faults column) once the tool
// has rested there for kUndeliveredPeriods steps, commands zero torque from then on, and
// summary.json counts the faulted steps.
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "tests/runner/trace_csv.h"

namespace mvdc::sim {
namespace {

constexpr const char* kScenario = R"(duration: 3.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
controller:
  axes: [x, z]
  control_period: 0.001
  nodes:
    target:
      type: target
      position: [1.7, -0.45]
    impedance:
      type: impedance
      reference: target
      stiffness: 5000
      damping_ratio: 1
)";

TEST(UndeliveredCommandRun, ATargetBeyondTheReachFaultsAndIsCountedInTheSummary) {
  test::TempDir dir;
  const RunResult r = test::run_scenario_text(dir, "far", kScenario);
  ASSERT_TRUE(r.completed);
  // the trace: no fault until the latch, then 512 on every row (with zero torque)
  const test::TraceCsv trace = test::read_trace_csv(dir / "far/trace.csv");
  const std::size_t faults = trace.column("faults"), tau1 = trace.column("tau.1"), t = trace.column("t");
  long first = -1, rows = 0;
  double first_time = 0.0;
  for (; rows < static_cast<long>(trace.rows.size()); ++rows) {
    const std::vector<double>& f = trace.rows[static_cast<std::size_t>(rows)];
    const auto bits = static_cast<long>(f.at(faults));
    if (first < 0 && bits != 0) {
      first = rows;
      first_time = f.at(t);
    }
    if (first >= 0) {
      ASSERT_EQ(bits, 512) << "row " << rows;
      ASSERT_EQ(f.at(tau1), 0.0) << "row " << rows;
    }
  }
  std::printf("target beyond the reach: faulted from t = %.3f s, %ld of %ld steps\n", first_time, rows - first, rows);
  ASSERT_GT(first, 0);
  EXPECT_EQ(rows, 3000);
  EXPECT_EQ(r.fault_steps, rows - first);
  // the arm needs a while to stretch and come to rest, and the fault comes before the end
  EXPECT_GT(first_time, 0.1);
  EXPECT_LT(first_time, 2.0);
  const std::string summary = test::read_text(dir / "far/summary.json");
  EXPECT_TRUE(summary.ends_with(",\n  \"fault_steps\": " + std::to_string(rows - first) + "\n}\n")) << summary;
}

}  // namespace
}  // namespace mvdc::sim
