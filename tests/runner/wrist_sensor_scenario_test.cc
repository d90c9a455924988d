// graphs/paper/panda_wrist_sensor.yaml (issue 14): the Panda pressing 10 N through a wrist F/T
// sensor with a 0.5 kg tool, a (2, -1, 3) N bias, drift and noise. `conditioned` (tare + tool
// compensation) holds the TRUE contact force at 10 N; `raw` (frame and sign only) holds its
// reading at 10 N, so the true force is off by the tool's weight plus the bias's world-z part.
// docs/reproduction.md ("Panda", wrist sensor) has the numbers.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <span>
#include <string>

#include <Eigen/Geometry>

#include "tests/support/scenario_run.h"

namespace mvdc::sim {
namespace {

const std::string kFile = std::string(MVDC_SOURCE_DIR) + "/graphs/paper/panda_wrist_sensor.yaml";
// the steady-state window: the last second (contact settles by about 0.9 s)
constexpr double kFrom = 2.0, kTo = 3.0;

double window_mean(const test::CaseRun& run, const char* column) {
  const std::span<const double> t = run.trace.column("t"), v = run.trace.column(column);
  EXPECT_FALSE(v.empty()) << column;
  double sum = 0.0;
  int n = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    if (t[i] + 1e-9 < kFrom || t[i] > kTo) continue;
    sum += v[i];
    ++n;
  }
  return n > 0 ? sum / n : NAN;
}

double window_max_error(const test::CaseRun& run, const char* column, double target) {
  const std::span<const double> t = run.trace.column("t"), v = run.trace.column(column);
  double worst = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i)
    if (t[i] + 1e-9 >= kFrom && t[i] <= kTo) worst = std::max(worst, std::abs(v[i] - target));
  return worst;
}

// The case as loaded, for its sensor's parameters and the arm's start.
ScenarioCase load_case(const std::string& name) {
  ScenarioOptions options;
  options.cases = {name};
  return load_scenario(kFile, options).front();
}

TEST(WristSensorScenario, TheToolIsInTheArmsModelAndTheTraceHasTheRawReading) {
  const ScenarioCase c = load_case("conditioned");
  ASSERT_TRUE(c.wrist.has_value());
  EXPECT_DOUBLE_EQ(c.wrist->tool_mass, 0.5);
  EXPECT_DOUBLE_EQ(c.robot.urdf.chain->payload_mass(), 0.5);
  const std::vector<std::string> columns = trace_columns(c);
  for (const char* name : {"wrench.fx", "wrench.fy", "wrench.fz", "wrench.tx", "wrench.ty", "wrench.tz"})
    EXPECT_NE(std::find(columns.begin(), columns.end(), name), columns.end()) << name;
}

TEST(WristSensorScenario, ConditionedHoldsTheTrueContactForceAtTenNewtons) {
  const test::CaseRun run = test::run_scenario_case(kFile, "conditioned");
  const double f_true = window_mean(run, "f_ext.z");
  const double f_used = window_mean(run, "f_sensed.z");  // the force the controller derived
  std::printf("conditioned, t = %g..%g s: mean f_ext.z %.4f N (largest error %.4f N), controller's force %.4f N\n",
              kFrom, kTo, f_true, window_max_error(run, "f_ext.z", 10.0), f_used);
  RecordProperty("conditioned_f_ext_z", test::number_text(f_true));
  EXPECT_NEAR(f_true, 10.0, 0.1);  // measured 10.019 N: the drift since the tare, 0.01 N/s x 2.4 s, is most of it
  EXPECT_LT(window_max_error(run, "f_ext.z", 10.0), 0.1);  // every sample (measured: 0.036 N)
  EXPECT_NEAR(f_used, 10.0, 0.01);                         // the integral holds what it reads
  // during the tare (the first 0.2 s) the tool is in the air: the reading is the tool's weight and the bias
  // the tare: 200 steps (0.2 s) in the air, during which the controller's force is 0 (it holds)
  const std::span<const double> t = run.trace.column("t"), contact = run.trace.column("contact");
  const std::span<const double> used = run.trace.column("f_sensed.z");
  for (std::size_t i = 0; i < 200; ++i) {
    ASSERT_EQ(contact[i], 0.0) << t[i];
    ASSERT_EQ(used[i], 0.0) << t[i];
  }
  EXPECT_NE(used[200], 0.0);
}

TEST(WristSensorScenario, RawIsOffByTheToolsWeightAndTheBiasWorldZPart) {
  const ScenarioCase c = load_case("raw");
  const WristSensorParams& w = *c.wrist;
  // R_ws at the start (the impedance holds the tool's orientation): the closed form of the offset,
  // m |g| - (R_ws (b + d t))_z at the window's middle time
  const Eigen::Matrix3d R_wt = c.robot.urdf.chain->tool_link_pose(*c.robot.initial_joint_positions).linear();
  const Eigen::Matrix3d R_ws = R_wt * w.rotation;
  const double t_mid = 0.5 * (kFrom + kTo);
  const double weight = -w.tool_mass * c.gravity.z();
  const double bias_z = (R_ws * w.bias.head<3>()).z();
  const double drift_z = (R_ws * w.drift.head<3>()).z() * t_mid;
  const double offset = weight - bias_z - drift_z;
  const test::CaseRun run = test::run_scenario_case(kFile, "raw");
  const double f_true = window_mean(run, "f_ext.z");
  std::printf(
      "raw, t = %g..%g s: mean f_ext.z %.4f N; offset %.4f N, closed form %.4f N = m|g| %.4f - (R_ws b)_z %.4f "
      "- (R_ws d t)_z %.4f\n",
      kFrom, kTo, f_true, f_true - 10.0, offset, weight, bias_z, drift_z);
  RecordProperty("raw_f_ext_z", test::number_text(f_true));
  EXPECT_NEAR(bias_z, -3.0, 1e-6);  // the sensor's z is the tool axis, pointing down
  // measured 0.0009 N from the closed form; 0.01 N leaves room for what the closed form leaves out:
  // the controller's own residual (its force is 10 within 0.001 N over the window), the noise's
  // window mean (0.05 N / sqrt(1000), about 0.002 N) and the tool's tilt from straight down
  EXPECT_NEAR(f_true - 10.0, offset, 0.01);
  EXPECT_NEAR(window_mean(run, "f_sensed.z"), 10.0, 0.01);  // what the controller holds
  // the raw reading itself, sensor frame: its z is the world's -z, so
  // wrench.fz = -(F_c,z - m|g|) + b_z + d_z t (measured: within 0.0003 N of the window means)
  const double reading = window_mean(run, "wrench.fz");
  const double expected_reading = -(f_true - weight) + w.bias[2] + w.drift[2] * t_mid;
  std::printf("raw, t = %g..%g s: mean wrench.fz %.5f N, closed form %.5f N\n", kFrom, kTo, reading, expected_reading);
  EXPECT_NEAR(reading, expected_reading, 0.005);
}

}  // namespace
}  // namespace mvdc::sim
