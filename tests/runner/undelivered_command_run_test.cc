// The planar arm driven toward a target beyond its reach (1.7 m from the base; it reaches 1 m):
// it runs to full stretch, where the impedance's 3500 N along the arm gives no torque. The
// controller faults (kFaultCommandNotDelivered, 512 in the trace's faults column) once the tool
// has rested there for kUndeliveredPeriods steps, commands zero torque from then on, and
// summary.json counts the faulted steps.
#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "sim/runner/runner.h"
#include "test_paths.h"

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

std::vector<std::string> fields(const std::string& row) {
  std::vector<std::string> out;
  std::stringstream in(row);
  for (std::string field; std::getline(in, field, ',');) out.push_back(field);
  return out;
}

TEST(UndeliveredCommandRun, ATargetBeyondTheReachFaultsAndIsCountedInTheSummary) {
  test::TempDir dir;
  std::ofstream(dir / "far.yaml") << kScenario;
  const auto cases = load_scenario(dir / "far.yaml", {});
  RunOptions ro;
  ro.case_dir = dir / "far";
  ro.write_plot = false;
  const RunResult r = run_case(cases.front(), ro);
  ASSERT_TRUE(r.completed);
  // the trace: no fault until the latch, then 512 on every row (with zero torque)
  std::ifstream trace(dir / "far/trace.csv");
  std::string line;
  std::getline(trace, line);
  const std::vector<std::string> header = fields(line);
  auto column = [&](const std::string& name) {
    const auto at = std::find(header.begin(), header.end(), name);
    EXPECT_NE(at, header.end()) << name;
    return static_cast<std::size_t>(at - header.begin());
  };
  const std::size_t faults = column("faults"), tau1 = column("tau.1"), t = column("t");
  long first = -1, rows = 0;
  double first_time = 0.0;
  for (; std::getline(trace, line); ++rows) {
    const std::vector<std::string> f = fields(line);
    const long bits = std::stol(f.at(faults));
    if (first < 0 && bits != 0) {
      first = rows;
      first_time = std::stod(f.at(t));
    }
    if (first >= 0) {
      ASSERT_EQ(bits, 512) << "row " << rows;
      ASSERT_EQ(std::stod(f.at(tau1)), 0.0) << "row " << rows;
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
