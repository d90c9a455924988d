// graphs/tasks/inclined.yaml with Bullet: force control along the normal of a plane tilted 20 deg
// about y, position control along it, in one key (`task_frame`). The claims (drift along
// the plane at most 1 mm, the normal force within 0.1 N of 10 N at the end), the trace's task and
// world columns, and the same task on a flat plane without a frame: the planar arm is not rotation
// invariant (its joints and link inertias sit differently against the two planes), so the two
// runs differ; the test measures by how much and asserts what holds.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner/runner.h"
#include "runner/trace_sink.h"
#include "scenario/scenario.h"
#include "tests/support/scenario_run.h"

namespace mvdc::sim {
namespace {

using test::number_text;

const std::string kScenario = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/inclined.yaml";
const double kTilt = 20.0 * M_PI / 180.0;
const double kContactX = 0.640856;  // task x of the contact point (the target's), m

TraceColumns run(const std::vector<std::string>& sets = {}) {
  ScenarioOptions options;
  options.sets = parse_set_arguments(sets);
  const std::vector<ScenarioCase> cases = load_scenario(kScenario, options);
  EXPECT_EQ(cases.size(), 1u);
  TraceColumns trace;
  RunOptions run_options;
  run_options.trace_sink = &trace;
  const RunResult r = run_case(cases.front(), run_options);
  EXPECT_TRUE(r.completed);
  EXPECT_EQ(r.fault_steps, 0);
  return trace;
}

// max |column - value| over samples with t in [from, to]
double max_deviation(const TraceColumns& trace, const std::string& name, double value, double from, double to) {
  const auto t = trace.column("t"), v = trace.column(name);
  EXPECT_EQ(v.size(), t.size()) << name;
  double worst = 0.0;
  for (std::size_t k = 0; k < t.size() && k < v.size(); ++k) {
    if (t[k] >= from - 1e-9 && t[k] <= to + 1e-9) worst = std::max(worst, std::abs(v[k] - value));
  }
  return worst;
}

TEST(Inclined, HoldsTenNewtonsAlongTheNormalAndDriftsLessThanAMillimetreAlongThePlane) {
  const TraceColumns trace = run();
  // drift along the plane: the task x from the contact point over the whole run; measured 0.356 mm
  const double drift = max_deviation(trace, "ee.x", kContactX, 0.0, 3.0);
  RecordProperty("drift_along_plane_m", number_text(drift));
  EXPECT_LT(drift, 1e-3);
  // the normal force at the end (2.5..3 s); measured within 2e-11 N
  const double normal = max_deviation(trace, "f_ext.z", 10.0, 2.5, 3.0);
  RecordProperty("normal_force_error_end_N", number_text(normal));
  EXPECT_LT(normal, 0.1);
  // it did press: the peak normal force
  const auto fz = trace.column("f_ext.z");
  EXPECT_GT(*std::max_element(fz.begin(), fz.end()), 10.0);
  // a frictionless plane pushes only along its normal: nothing along the task x
  EXPECT_LT(max_deviation(trace, "f_ext.x", 0.0, 0.0, 3.0), 1e-9);
}

TEST(Inclined, TraceHasTaskFrameColumnsAndTheWorldsBeside) {
  const TraceColumns trace = run();
  const double c = std::cos(kTilt), s = std::sin(kTilt);
  // world = S task, S = [[c, s], [-s, c]] on (x, z): task z = (sin, cos) in the world
  const auto ex = trace.column("ee.x"), ez = trace.column("ee.z");
  const auto wx = trace.column("ee_world.x"), wz = trace.column("ee_world.z");
  const auto fx = trace.column("f_ext.x"), fz = trace.column("f_ext.z");
  const auto fwx = trace.column("f_ext_world.x"), fwz = trace.column("f_ext_world.z");
  ASSERT_FALSE(wx.empty());
  ASSERT_FALSE(fwz.empty());
  double worst_position = 0.0, worst_force = 0.0;
  for (std::size_t k = 0; k < ex.size(); ++k) {
    worst_position =
        std::max({worst_position, std::abs(c * ex[k] + s * ez[k] - wx[k]), std::abs(-s * ex[k] + c * ez[k] - wz[k])});
    worst_force =
        std::max({worst_force, std::abs(c * fx[k] + s * fz[k] - fwx[k]), std::abs(-s * fx[k] + c * fz[k] - fwz[k])});
  }
  EXPECT_LT(worst_position, 1e-12);
  EXPECT_LT(worst_force, 1e-9);
  // in the world the 10 N normal force has 10 sin 20 = 3.42 N along x
  EXPECT_LT(max_deviation(trace, "f_ext_world.x", 10.0 * s, 2.5, 3.0), 0.1 * s);
  EXPECT_LT(max_deviation(trace, "f_ext_world.z", 10.0 * c, 2.5, 3.0), 0.1 * c);
}

TEST(Inclined, FlatPlaneWithoutFrameIsTheSameTaskUpToTheArmsConfiguration) {
  // the same scenario on a flat plane at z = -0.5 with the paper's start and target, frame angle 0
  const TraceColumns tilted = run();
  const TraceColumns flat =
      run({"environment.objects.incline.normal=[0, 0, 1]", "environment.objects.incline.offset=-0.5",
           "controller.task_frame.rotation_angle=0", "robot.initial_tool_position=[0.5, -0.45]",
           "controller.nodes.target.position=[0.5, -0.505]"});
  EXPECT_TRUE(flat.column("ee_world.x").empty()) << "an identity frame is no frame: no world columns";
  const auto ft = tilted.column("f_ext.z"), ff = flat.column("f_ext.z");
  const auto xt = tilted.column("ee.x"), xf = flat.column("ee.x");
  ASSERT_EQ(ft.size(), ff.size());
  double force_difference = 0.0, drift_difference = 0.0;
  for (std::size_t k = 0; k < ft.size(); ++k) {
    force_difference = std::max(force_difference, std::abs(ft[k] - ff[k]));
    drift_difference = std::max(drift_difference, std::abs((xt[k] - kContactX) - (xf[k] - 0.5)));
  }
  RecordProperty("normal_force_difference_N", number_text(force_difference));
  RecordProperty("drift_difference_m", number_text(drift_difference));
  // both hold 10 N at the end
  EXPECT_LT(max_deviation(flat, "f_ext.z", 10.0, 2.5, 3.0), 0.1);
  // not the same to 1e-9 (the arm is not rotation invariant), but the same task: measured
  // differences of 0.202 N in the normal force (during the transient) and 0.281 mm in the drift
  EXPECT_GT(force_difference, 1e-3);
  EXPECT_LT(force_difference, 0.5);
  EXPECT_LT(drift_difference, 1e-3);
}

}  // namespace
}  // namespace mvdc::sim
