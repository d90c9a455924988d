// The motion metrics judged against the commanded force (docs/scenarios.md): the force_error_integral's
// desired.<axis> at each step when the graph has one, metrics.desired_force otherwise.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "runner/closed_loop.h"
#include "runner/metric_recorder.h"
#include "runner/metrics.h"
#include "test_paths.h"
#include "tests/support/metrics.h"

namespace mvdc::sim {
namespace {

using test::metric;

// 1000 steps of 1 ms, the reference moving, the force following a 5 -> 15 N ramp exactly.
MetricSeries ramp_series() {
  MetricSeries s;
  for (int i = 0; i < 1000; ++i) {
    const double t = 1e-3 * i;
    s.t.push_back(t);
    s.force.push_back(5.0 + 10.0 * t);
    s.sensed_force.push_back(5.0 + 10.0 * t);
    s.position.push_back(-0.5);
    s.reference_speed.push_back(0.05);
    s.path_error.push_back(0.0);
  }
  return s;
}

TEST(CommandedForceMetrics, AForceOnItsRampHasNoMotionError) {
  MetricSeries s = ramp_series();
  s.desired_force = s.force;
  MetricsInput in;
  in.desired_force = 15.0;  // the ramp's end
  const Metrics m = compute_metrics(s, in);
  EXPECT_EQ(metric(m, "force_rms_error_motion"), 0.0);
  EXPECT_EQ(metric(m, "force_max_error_motion"), 0.0);
}

TEST(CommandedForceMetrics, WithoutACommandedForceTheConstantIsTheJudge) {
  const MetricSeries s = ramp_series();
  MetricsInput in;
  in.desired_force = 15.0;
  const Metrics m = compute_metrics(s, in);
  // |f - 15| = 10 (1 - t): rms over t = 0, 1 ms, .., 999 ms; close to 10 / sqrt(3) = 5.7735 N
  double sum2 = 0.0;
  for (int i = 0; i < 1000; ++i) sum2 += std::pow(10.0 * (1.0 - 1e-3 * i), 2);
  EXPECT_NEAR(metric(m, "force_rms_error_motion"), std::sqrt(sum2 / 1000.0), 1e-12);
  EXPECT_NEAR(metric(m, "force_rms_error_motion"), 10.0 / std::sqrt(3.0), 0.01);
  EXPECT_NEAR(metric(m, "force_max_error_motion"), 10.0, 1e-12);
}

TEST(CommandedForceMetrics, AWipeWithARampedForceIsJudgedAgainstTheRamp) {
  const auto cases = load_scenario(test::source_path("tests/runner/motion_scenarios/wipe_force_ramp.yaml"), {});
  ASSERT_EQ(cases.size(), 1u);
  ClosedLoop loop(cases.front());
  MetricRecorder metrics(loop);
  loop.add_observer(metrics);
  ASSERT_TRUE(loop.run());
  const MetricSeries& s = metrics.series();
  ASSERT_EQ(s.desired_force.size(), s.t.size());
  // the commanded force: 10 N before t = 2 s, 15 N from t = 3 s; the step at t = 2.5 s commands the
  // ramp's value at the end of its period, 501 of its 1000 ms: 10 + 5 x 0.501 N
  EXPECT_EQ(s.desired_force[1000], 10.0);
  EXPECT_NEAR(s.desired_force[2500], 12.505, 1e-9);
  EXPECT_EQ(s.desired_force[3500], 15.0);
  const Metrics judged = metrics.metrics();
  MetricSeries constant = s;
  constant.desired_force.clear();
  MetricsInput in;
  in.desired_force = cases.front().metrics.desired_force;  // 15 N
  const Metrics against_constant = compute_metrics(constant, in);
  const double rms = metric(judged, "force_rms_error_motion");
  const double rms_constant = metric(against_constant, "force_rms_error_motion");
  EXPECT_LT(rms, 0.2) << "measured against the ramp";                                       // 0.131 N
  EXPECT_GT(rms_constant, 2.0) << "against 15 N the 10 N before the ramp counts as error";  // 2.705 N
  RecordProperty("rms_against_commanded", std::to_string(rms));
  RecordProperty("rms_against_constant", std::to_string(rms_constant));
  std::printf("force_rms_error_motion: %.4f N against the commanded force, %.4f N against 15 N\n", rms, rms_constant);
}

}  // namespace
}  // namespace mvdc::sim
