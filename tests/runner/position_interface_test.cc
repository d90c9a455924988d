// graphs/tasks/position_interface.yaml with Bullet (docs/robots.md, "Position-controlled arms"):
// the paper's MVDFC chain ending in a joint_position_command, the 2-link arm driven through its
// simulated position servo, pressing the paper's workpiece. The scenario's `expect:` holds 10 N
// within 0.2 N; this test measures the steady force of each case, the trace's joint command
// columns (the servo's deflection in contact) and the position servo's scenario keys.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner/closed_loop.h"
#include "runner/runner.h"
#include "scenario/scenario.h"
#include "test_paths.h"
#include "tests/support/metrics.h"
#include "tests/support/scenario_run.h"

namespace mvdc::sim {
namespace {

const std::string kScenario = test::source_path("graphs/tasks/position_interface.yaml");

using test::CaseRun;

struct Window {
  double worst = 0.0;  // max |f - 10|, N
  double mean = 0.0;   // mean f, N
};

Window steady(const TraceColumns& trace, double from, double to) {
  const auto t = trace.column("t"), f = trace.column("f_ext.z");
  Window w;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < from - 1e-9 || t[k] > to + 1e-9) continue;
    w.worst = std::max(w.worst, std::abs(f[k] - 10.0));
    w.mean += f[k];
    ++n;
  }
  EXPECT_GT(n, 0);
  w.mean /= n;
  return w;
}

TEST(PositionInterface, ThePositionServoedArmHolds10NWithin02N) {
  for (const char* name : {"servo_30hz", "servo_50hz"}) {
    SCOPED_TRACE(name);
    const CaseRun run = test::run_scenario_case(kScenario, name);
    const Window w = steady(run.trace, 2.0, 3.0);
    RecordProperty(std::string(name) + "_worst", test::number_text(w.worst));
    // measured: 3.4e-7 N (30 Hz), 1.7e-6 N (50 Hz); the issue asks for 0.2 N
    EXPECT_LT(w.worst, 1e-3);
    EXPECT_NEAR(w.mean, 10.0, 1e-4);
    EXPECT_EQ(test::metric(run.metrics, "finite"), 1.0);
  }
}

TEST(PositionInterface, ThePositionServoedPandaHolds10NWithin02N) {
  // graphs/tasks/panda_position_interface.yaml: 7 joints, friction, the force estimate's noise
  const CaseRun run =
      test::run_scenario_case(test::source_path("graphs/tasks/panda_position_interface.yaml"), "default");
  const Window w = steady(run.trace, 2.0, 3.0);
  RecordProperty("panda_worst", test::number_text(w.worst));
  // measured: 0.069 N worst, 10.002 N mean
  EXPECT_LT(w.worst, 0.2);
  EXPECT_NEAR(w.mean, 10.0, 0.02);
  const auto dq7 = run.trace.column("dq_cmd.7");
  EXPECT_EQ(dq7.size(), run.trace.column("t").size());
}

TEST(PositionInterface, TheTraceCarriesTheJointCommandsAndNoTorque) {
  const CaseRun run = test::run_scenario_case(kScenario, "servo_30hz");
  const auto t = run.trace.column("t");
  const auto q1 = run.trace.column("q_cmd.1"), q2 = run.trace.column("q_cmd.2");
  const auto dq2 = run.trace.column("dq_cmd.2");
  const auto tau1 = run.trace.column("tau.1"), limits = run.trace.column("limits");
  ASSERT_EQ(q1.size(), t.size());
  for (std::size_t k = 0; k < t.size(); ++k) {
    EXPECT_EQ(tau1[k], 0.0);
    EXPECT_EQ(limits[k], 0.0);
  }
  // at rest in the end: the command stands still, the tool 0.2 mm into the workpiece (10 N /
  // 50 000 N/m), and the command (the admittance) below it by the servo's deflection under 10 N:
  // 10 N / (Lambda_z w^2), Lambda_z = 1/3 kg the arm's task inertia along z at (0.5, -0.5) (link 2
  // horizontal: m l^2 / 3 about the elbow, over l^2), w = 2 pi 30 Hz; measured 0.8443 mm
  EXPECT_LT(std::abs(dq2.back()), 1e-6);
  EXPECT_NEAR(run.trace.column("ee.z").back(), -0.5 - 10.0 / 50000.0, 1e-7);
  const double w = 2.0 * std::numbers::pi * 30.0;
  const double deflection = run.trace.column("ee.z").back() - run.trace.column("admittance.z").back();
  EXPECT_NEAR(deflection, 10.0 / (w * w / 3.0), 0.005 * 10.0 / (w * w / 3.0));
  EXPECT_TRUE(std::isfinite(q1.back()) && std::isfinite(q2.back()));
}

TEST(PositionInterface, ATorqueScenarioHasNoJointCommandColumns) {
  const std::vector<ScenarioCase> cases = load_scenario(test::source_path("graphs/paper/paper_scenario.yaml"), {});
  const std::vector<std::string> columns = trace_columns(cases.front());
  for (const std::string& c : columns) EXPECT_EQ(c.find("q_cmd"), std::string::npos) << c;
  const std::vector<ScenarioCase> position = load_scenario(kScenario, {});
  const std::vector<std::string> with = trace_columns(position.front());
  const std::vector<std::string> expected{"q_cmd.1", "q_cmd.2", "dq_cmd.1", "dq_cmd.2"};
  auto at = std::find(with.begin(), with.end(), "q_cmd.1");
  ASSERT_NE(at, with.end());
  EXPECT_EQ(std::vector<std::string>(at, at + 4), expected);
}

}  // namespace
}  // namespace mvdc::sim
