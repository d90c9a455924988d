// graphs/tasks/wiping.yaml with Bullet (docs/tasks.md, "Contact tasks"): the planar arm presses
// 10 N while its reference moves 0.2 m along x at 0.05 m/s over a surface with Coulomb friction
// mu = 0.3, sensor dead time 10 ms; three controllers on the same path. What the scenario's
// `expect:` cannot say, because it compares cases, settings or closed forms: MVDFC against the
// impedance, the impedance's force against the springs-in-series value, the friction against
// mu F_n, what feeding the friction to the admittance (its gain on x) costs along the path, and
// that the impedance, which never reads the force sensor, does not care about its dead time.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner/runner.h"
#include "runner/trace_sink.h"
#include "scenario/scenario.h"
#include "test_paths.h"
#include "tests/support/metrics.h"
#include "tests/support/scenario_run.h"

namespace mvdc::sim {
namespace {

const std::string kScenario = test::source_path("graphs/tasks/wiping.yaml");
constexpr double kMoveTo = 5.5;  // s: the reference moves 0.4 -> 0.6 m along x from t = 1.5 s
constexpr double kSpeed = 0.05;  // m/s
constexpr double kMu = 0.3;      // the workpiece's friction coefficient

using test::CaseRun;
using test::metric;
using test::number_text;

CaseRun run(const std::string& case_name, const std::vector<std::string>& sets = {}) {
  return test::run_scenario_case(kScenario, case_name, sets);
}

// mean of a column over samples with t in [from, to]
double mean(const TraceColumns& trace, const std::string& name, double from, double to) {
  const auto t = trace.column("t"), v = trace.column(name);
  EXPECT_EQ(v.size(), t.size()) << name;
  double sum = 0.0;
  int n = 0;
  for (std::size_t k = 0; k < t.size() && k < v.size(); ++k) {
    if (t[k] >= from - 1e-9 && t[k] <= to + 1e-9) {
      sum += v[k];
      ++n;
    }
  }
  EXPECT_GT(n, 0) << name;
  return n > 0 ? sum / n : NAN;
}

// the tool's lag behind the reference along x at time t, m (the reference at the same instant:
// a trace row holds the reference after the step, so the previous row's)
double lag_at(const TraceColumns& trace, double t) {
  const auto ts = trace.column("t"), x = trace.column("ee.x"), ref = trace.column("target.x");
  for (std::size_t k = 1; k < ts.size(); ++k)
    if (ts[k] >= t - 1e-9) return ref[k - 1] - x[k];
  ADD_FAILURE() << "no sample at t = " << t;
  return NAN;
}

TEST(Wiping, MvdfcHoldsTheForceWhileMovingBetterThanTheImpedance) {
  const CaseRun mvdfc = run("mvdfc");
  const CaseRun impedance = run("impedance");
  const double rms = metric(mvdfc.metrics, "force_rms_error_motion");
  const double max = metric(mvdfc.metrics, "force_max_error_motion");
  RecordProperty("mvdfc_force_rms_error_motion_N", number_text(rms));
  RecordProperty("mvdfc_force_max_error_motion_N", number_text(max));
  EXPECT_LT(rms, 0.5);  // the bound
  // the impedance's error during motion is its static one, 10 - 9.09 N (next test)
  const double impedance_rms = metric(impedance.metrics, "force_rms_error_motion");
  RecordProperty("impedance_force_rms_error_motion_N", number_text(impedance_rms));
  EXPECT_GT(impedance_rms, 0.85);
  EXPECT_LT(rms, impedance_rms / 5.0);
}

TEST(Wiping, TheImpedancesForceIsSetByTheSurfacesStiffness) {
  // the reference 2 mm into a surface of K_env = 50 000 N/m under K_di = 5000 N/m: the tool sinks
  // d with K_di (2 mm - d) = K_env d, F = 2 mm K_di K_env / (K_di + K_env) = 9.0909 N
  const CaseRun impedance = run("impedance");
  const double expected = 0.002 * 5000.0 * 50000.0 / 55000.0;
  const double measured = mean(impedance.trace, "f_ext.z", 2.0, kMoveTo);
  RecordProperty("impedance_mean_force_N", number_text(measured));
  EXPECT_NEAR(measured, expected, 0.01);
  // the two layers' reference depth, 22.2 mm (10/500 + 10/5000 + 10/50000 m), gives 10 N
  const CaseRun series = run("series_admittance_impedance");
  EXPECT_NEAR(mean(series.trace, "f_ext.z", 2.0, kMoveTo), 10.0, 0.01);
}

TEST(Wiping, TheFrictionIsMuTimesTheNormalForceAgainstTheMotion) {
  const CaseRun mvdfc = run("mvdfc");
  // sliding at 10 N: 3 N along -x (f_friction.x), measured mean 2.997 N over the motion
  EXPECT_NEAR(metric(mvdfc.metrics, "friction_force_mean"), kMu * 10.0, 0.01);
  EXPECT_NEAR(mean(mvdfc.trace, "f_friction.x", 2.0, kMoveTo), -kMu * 10.0, 1e-3);
  // the impedance presses 9.09 N, so its friction is 0.3 x 9.09 = 2.727 N
  const CaseRun impedance = run("impedance");
  EXPECT_NEAR(metric(impedance.metrics, "friction_force_mean"), kMu * 0.002 * 5000.0 * 50000.0 / 55000.0, 0.01);
}

TEST(Wiping, FeedingTheFrictionToTheAdmittanceCostsTheSeriesCompliance) {
  // shipped: the admittance on z only, so along x the impedance alone resists the 3 N of friction:
  // the tool lags 3 N / K_di = 0.6 mm while sliding at constant speed (t = 3..5 s)
  const CaseRun shipped = run("mvdfc");
  const double lag = mean(shipped.trace, "ee.x", 3.0, 5.0), ref = mean(shipped.trace, "target.x", 3.0, 5.0);
  const double friction = kMu * 10.0;
  // the trace's target is the next instant's (one period ahead: 0.05 mm at 0.05 m/s)
  const double shipped_lag = (ref - kSpeed * 0.001) - lag;
  RecordProperty("shipped_lag_m", number_text(shipped_lag));
  EXPECT_NEAR(shipped_lag, friction / 5000.0, 0.1e-3);
  EXPECT_NEAR(lag_at(shipped.trace, 4.0), shipped_lag, 0.02e-3);
  // the paper's admittance on both axes: it gives way too, 3 N (1/K_da + 1/K_di) = 6.6 mm behind
  const CaseRun both = run("mvdfc", {"controller.nodes.admittance.virtual_forces[0].gain=[1, 1]"});
  const double both_lag = lag_at(both.trace, 4.0);
  RecordProperty("admittance_on_x_lag_m", number_text(both_lag));
  EXPECT_NEAR(both_lag, friction * (1.0 / 500.0 + 1.0 / 5000.0), 0.6e-3);
  EXPECT_GT(metric(both.metrics, "path_error_rms"), 10.0 * metric(shipped.metrics, "path_error_rms"));
  // and the force still holds during the motion (measured 0.029 N rms, 0.43 N at most)
  EXPECT_LT(metric(both.metrics, "force_rms_error_motion"), 0.1);
  EXPECT_LT(metric(both.metrics, "force_max_error_motion"), 0.6);
}

TEST(Wiping, TheImpedanceDoesNotReadTheForceSensorSoItsDeadTimeDoesNotMatter) {
  const CaseRun at_10ms = run("impedance");
  const CaseRun at_30ms = run("impedance", {"sensors.force.dead_time=0.03"});
  const auto a = at_10ms.trace.column("f_ext.z"), b = at_30ms.trace.column("f_ext.z");
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t k = 0; k < a.size(); ++k) ASSERT_EQ(a[k], b[k]) << k;  // bitwise
}

}  // namespace
}  // namespace mvdc::sim
