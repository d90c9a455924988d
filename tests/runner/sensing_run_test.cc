// The sensors in the closed loop (issue 18): the proximity reading through contact on the 4-layer
// proximity graph, and the force sample's timing (sensors.force.sample) on the paper scenario.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/analyze.h"
#include "runner/runner.h"
#include "test_paths.h"
#include "tests/support/metrics.h"

namespace mvdc::sim {
namespace {

using test::source_path;

using test::metric;

ScenarioCase one_case(const std::string& file, const std::string& name, std::vector<std::string> sets = {}) {
  return load_scenario(source_path(file), {parse_set_arguments(sets), {name}}).front();
}

// 18.1: graphs/proximity_approach.yaml. Before the fix the reading was +inf for the whole contact,
// the braking vanished at impact, and the peak impact force was 9.09 N (9.38 N without braking).
// Measured with the fix: the reading is 0 at every contact step, peak impact 0.92 N.
TEST(ProximityInTheLoop, ReadsZeroThroughTheContactAndSoftensTheImpact) {
  test::TempDir dir;
  const RunResult braked = run_case(one_case("graphs/proximity_approach.yaml", "proximity"), {dir / "p", true, false});
  ASSERT_TRUE(braked.completed);
  EXPECT_EQ(braked.fault_steps, 0);
  std::ifstream trace(dir / "p/trace.csv");
  std::string line;
  std::getline(trace, line);
  std::vector<std::string> columns;
  for (std::stringstream s(line); std::getline(s, line, ',');) columns.push_back(line);
  const auto column = [&](const std::string& name) {
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) return i;
    ADD_FAILURE() << "no column " << name;
    return std::size_t{0};
  };
  const std::size_t proximity = column("proximity.0"), contact = column("contact"), z = column("ee.z");
  long touching = 0, rows = 0;
  while (std::getline(trace, line)) {
    std::vector<double> v;
    for (std::stringstream s(line); std::getline(s, line, ',');) v.push_back(std::stod(line));
    ++rows;
    if (v[contact] == 1.0) {
      ++touching;
      ASSERT_EQ(v[proximity], 0.0) << "t " << v[0];
    } else if (v[z] + 0.5 < 0.049) {
      ASSERT_NEAR(v[proximity], std::max(0.0, v[z] + 0.5), 1e-6) << "t " << v[0];  // within range: the gap
    }
  }
  EXPECT_EQ(rows, 3000);
  EXPECT_GT(touching, 1500);  // first contact at 1.357 s, held to the end
  EXPECT_LT(metric(braked.metrics, "peak_impact_force"), 1.5);
  EXPECT_NEAR(metric(braked.metrics, "steady_state_error"), 0.0, 0.05);

  const RunResult unbraked = run_case(one_case("graphs/proximity_approach.yaml", "no_proximity"), {});
  EXPECT_GT(metric(unbraked.metrics, "peak_impact_force"), 9.0);
}

// 18.9: sampled at the control instant, the sensor loses the extra physics step of latency: the
// paper's zeta = 2 case at T = 10 ms then runs exactly like the default sampling at T = 9 ms.
// Measured ripple: 3.649 N (default, 10 ms), 2.516 N (control_instant, 10 ms; default, 9 ms).
TEST(ForceSampleTiming, ControlInstantRemovesOneStepOfDeadTime) {
  const std::string file = "graphs/paper/damping_sweep.yaml";
  const RunResult standard = run_case(one_case(file, "zeta_2"), {});
  const RunResult instant = run_case(one_case(file, "zeta_2", {"sensors.force.sample=control_instant"}), {});
  const RunResult shorter = run_case(one_case(file, "zeta_2", {"sensors.force.dead_time=0.009"}), {});
  EXPECT_NEAR(metric(standard.metrics, "ripple"), 3.649, 0.01);
  EXPECT_NEAR(metric(instant.metrics, "ripple"), 2.516, 0.01);
  for (const char* name : {"ripple", "peak_force", "settling_time", "peak_impact_force", "contact_time"}) {
    EXPECT_NEAR(metric(instant.metrics, name), metric(shorter.metrics, name), 1e-8) << name;
  }
  // and the stability analysis models the same choice: its sampled margin grows by one period
  const analysis::AnalysisReport a = analysis::analyze_case(one_case(file, "zeta_2"));
  const analysis::AnalysisReport b =
      analysis::analyze_case(one_case(file, "zeta_2", {"sensors.force.sample=control_instant"}));
  EXPECT_NEAR(b.sampled.margin - a.sampled.margin, 0.001, 1e-5);  // s
}

}  // namespace
}  // namespace mvdc::sim
