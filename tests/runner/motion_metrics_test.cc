// The motion metrics, metrics.loss_after and the f_friction.* trace columns in the closed loop, on
// a plain impedance wiping a plane (tests/runner/motion_scenarios/wipe_plane.yaml; docs/scenarios.md).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "run_cli.h"
#include "runner/closed_loop.h"
#include "runner/metric_recorder.h"
#include "runner/runner.h"
#include "test_paths.h"
#include "tests/support/metrics.h"

namespace mvdc::sim {
namespace {

using test::metric;
using test::source_path;

const char* const kWipe = "tests/runner/motion_scenarios/wipe_plane.yaml";
// the wipe turned into a lift-off: the reference rises 12 mm while it moves 5 cm along x
const char* const kLift = "controller.nodes.target.waypoints[1].position=[0.5, -0.49]";

ScenarioCase wipe_case(std::vector<std::string> sets = {}) {
  return load_scenario(source_path(kWipe), {parse_set_arguments(sets), {}}).front();
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream in(line);
  std::string field;
  while (std::getline(in, field, ',')) out.push_back(field);
  if (!line.empty() && line.back() == ',') out.emplace_back();  // an empty last field
  return out;
}

const std::vector<std::string> kMotionMetrics{"force_rms_error_motion", "force_max_error_motion", "path_error_rms",
                                              "friction_force_mean"};

// In contact the impedance (5000 N/m) and the plane (50000 N/m) are springs in series on the
// reference's 2 mm: f = 5000 * 50000 / 55000 * 0.002 = 9.0909 N, 0.9091 N short of F_d = 10 N.
// Measured: force_rms_error_motion 0.90894 N, force_max_error_motion 1.0819 N (the start of the
// motion), path_error_rms 0.144 mm (the velocity jumps of the linear path at 0.2 s and 0.7 s).
TEST(MotionMetrics, ImpedanceWipingAPlaneFallsShortBySpringsInSeries) {
  const ScenarioCase loop_case = wipe_case();  // the loop keeps a reference to it
  ClosedLoop loop(loop_case);
  MetricRecorder metrics(loop);
  loop.add_observer(metrics);
  ASSERT_TRUE(loop.run());
  ASSERT_EQ(loop.tracked_node(), loop.scenario().graph->find("target"));
  ASSERT_TRUE(metrics.has_path_axes());
  const MetricSeries& s = metrics.series();
  // the reference moves at 0.1 m/s from t = 0.2 s to 0.7 s: 500 steps
  const auto moving =
      std::count_if(s.reference_speed.begin(), s.reference_speed.end(), [](double v) { return v > kMovingSpeed; });
  EXPECT_NEAR(static_cast<double>(moving), 500.0, 1.0);
  for (double v : s.reference_speed) {
    if (v > kMovingSpeed) {
      EXPECT_NEAR(v, 0.1, 1e-9);
    }
  }
  const Metrics m = metrics.metrics();
  const double shortfall = 10.0 - 5000.0 * 50000.0 / 55000.0 * 0.002;
  EXPECT_NEAR(metric(m, "force_rms_error_motion"), shortfall, 5e-4);
  EXPECT_GT(metric(m, "force_max_error_motion"), shortfall);
  EXPECT_LT(metric(m, "force_max_error_motion"), 1.1);
  EXPECT_GT(metric(m, "path_error_rms"), 1e-5);
  EXPECT_LT(metric(m, "path_error_rms"), 2e-4);
  EXPECT_EQ(metric(m, "friction_force_mean"), 0.0);  // frictionless plane
  EXPECT_EQ(metric(m, "contact_losses"), 0.0);
  EXPECT_TRUE(std::isnan(metric(m, "loss_excursion_away")));  // no removal, no loss_after
}

TEST(MotionMetrics, AppearInSummaryJsonAndSummaryCsvAfterTheExistingOnes) {
  test::TempDir dir;
  const test::CliResult r = test::run_cli(std::string("run ") + kWipe + " --no-plot --out " + (dir / "out"));
  ASSERT_EQ(r.status, 0) << r.output;
  // mvdc run prints them too, in a table of the cases whose reference moves
  const auto table = r.output.find("while the reference moves:\ncase ");
  ASSERT_NE(table, std::string::npos) << r.output;
  const auto row_start = r.output.find("\ndefault ", table);
  ASSERT_NE(row_start, std::string::npos) << r.output;
  const std::string printed = r.output.substr(row_start + 1, r.output.find('\n', row_start + 1) - row_start - 1);
  EXPECT_NE(printed.find(" 0.9089 "), std::string::npos) << printed;  // force_rms_error_motion, N
  std::ifstream csv(dir / "out/summary.csv");
  std::string header, row;
  std::getline(csv, header);
  std::getline(csv, row);
  const std::vector<std::string> names = split(header), values = split(row);
  ASSERT_EQ(names.size(), values.size());
  ASSERT_GE(names.size(), 6u);
  // the existing columns first, unchanged, then the four new ones, then orientation_tracking_error_max
  const auto tracking = std::find(names.begin(), names.end(), "tracking_error_rms");
  ASSERT_EQ(names.end() - tracking, 6);
  EXPECT_EQ(std::vector<std::string>(tracking + 1, names.end() - 1), kMotionMetrics);
  EXPECT_EQ(names.back(), "orientation_tracking_error_max");
  EXPECT_NEAR(std::stod(values[names.size() - 5]), 0.9089, 1e-3);  // force_rms_error_motion, as above
  EXPECT_EQ(values[names.size() - 2], "0");                        // friction_force_mean
  EXPECT_EQ(values.back(), "");                                    // the path does not turn the tool
  const std::string json = test::read_text(dir / "out/default/summary.json");
  for (const auto& name : kMotionMetrics) EXPECT_NE(json.find("\"" + name + "\": "), std::string::npos) << name;
  EXPECT_LT(json.find("\"tracking_error_rms\""), json.find("\"force_rms_error_motion\""));
  EXPECT_NE(json.find("\"friction_force_mean\": 0,\n"), std::string::npos) << json;
  EXPECT_NE(json.find("\"orientation_tracking_error_max\": null\n}"), std::string::npos) << json;
  EXPECT_NE(json.find("\"loss_excursion_away\": null"), std::string::npos) << json;
}

// The reference rises 12 mm over the 0.5 s of motion (v = 0.024 m/s up): the impedance's pull
// K (z_ref - z) + D v_ref on the tool held at the surface z = -0.5 m (D = 2 sqrt(K) = 141.4 N*s/m)
// reaches zero when z_ref = -0.5 - D v / K = -0.500679 m, at t = 0.2 + (0.002 - 0.000679) / 0.024
// = 0.2550 s (measured 0.258 s: the arm's own inertia). With loss_after the loss metrics judge that
// instant; without, they do not apply.
TEST(MotionMetrics, LossAfterFindsTheToolLeavingThePlaneWithoutARemoval) {
  const ScenarioCase plain_case = wipe_case({kLift});  // the loop keeps a reference to it
  ClosedLoop plain_loop(plain_case);
  MetricRecorder plain(plain_loop);
  plain_loop.add_observer(plain);
  ASSERT_TRUE(plain_loop.run());
  EXPECT_LT(plain.judged_loss_time(), 0.0);
  EXPECT_TRUE(std::isnan(metric(plain.metrics(), "loss_excursion_away")));
  EXPECT_EQ(metric(plain.metrics(), "contact_losses"), 1.0);

  const ScenarioCase loop_case = wipe_case({kLift, "metrics.loss_after=0.25"});  // the loop keeps a reference to it
  ClosedLoop loop(loop_case);
  MetricRecorder metrics(loop);
  loop.add_observer(metrics);
  ASSERT_TRUE(loop.run());
  EXPECT_LT(metrics.loss_time(), 0.0);  // nothing scheduled
  const double loss = metrics.judged_loss_time();
  const double damping = 2.0 * std::sqrt(5000.0), v = 0.012 / 0.5;
  EXPECT_NEAR(loss, 0.2 + (0.002 - damping * v / 5000.0) / v, 0.004);
  // it is the first step without force, the one before it pressed
  const MetricSeries& s = metrics.series();
  const auto i = static_cast<std::size_t>(std::lround(loss / 0.001));
  EXPECT_EQ(s.t[i], loss);
  EXPECT_EQ(s.force[i], 0.0);
  EXPECT_GT(s.force[i - 1], 0.0);
  const Metrics m = metrics.metrics();
  // the tool follows the reference up: in 50 ms at most its 1.2 mm, within 0.5 s its 10 mm
  EXPECT_GT(metric(m, "loss_displacement_50ms"), 0.0);
  EXPECT_LT(metric(m, "loss_displacement_50ms"), 0.024 * 0.05);
  EXPECT_NEAR(metric(m, "loss_excursion_away"), 0.01, 1e-4);  // measured 10.03 mm
  EXPECT_EQ(metric(m, "loss_excursion_toward"), 0.0);
  // and the judged window ends there: its peak is the impact's
  EXPECT_EQ(metric(m, "peak_force"), metric(plain.metrics(), "peak_force"));
  // a loss_after past the fall finds none
  const ScenarioCase late_case = wipe_case({kLift, "metrics.loss_after=0.5"});  // the loop keeps a reference to it
  ClosedLoop late_loop(late_case);
  MetricRecorder late(late_loop);
  late_loop.add_observer(late);
  ASSERT_TRUE(late_loop.run());
  EXPECT_LT(late.judged_loss_time(), 0.0);
}

TEST(MotionMetrics, FrictionColumnsOnlyWhenAnObjectHasFriction) {
  const ScenarioCase frictionless = wipe_case();
  const std::vector<std::string> plain = trace_columns(frictionless);
  EXPECT_FALSE(has_friction(frictionless));
  for (const auto& c : plain) EXPECT_EQ(c.find("f_friction"), std::string::npos) << c;

  ScenarioCase rough = wipe_case();
  rough.objects[0].contact.friction = 0.3;
  ASSERT_TRUE(has_friction(rough));
  const std::vector<std::string> columns = trace_columns(rough);
  // f_friction.x, f_friction.z right after f_sensed.*, everything else as before
  std::vector<std::string> expected = plain;
  const auto after = std::find(expected.begin(), expected.end(), "f_sensed.z") + 1;
  expected.insert(after, {"f_friction.x", "f_friction.z"});
  EXPECT_EQ(columns, expected);

  test::TempDir dir;
  RunOptions o;
  o.case_dir = dir / "rough";
  o.write_plot = false;
  const RunResult r = run_case(rough, o);
  ASSERT_TRUE(r.completed);
  std::ifstream trace(dir / "rough/trace.csv");
  std::string header, line;
  std::getline(trace, header);
  EXPECT_EQ(split(header), columns);
  const auto fx = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), "f_friction.x") - columns.begin());
  const auto fz = static_cast<std::size_t>(std::find(columns.begin(), columns.end(), "f_ext.z") - columns.begin());
  long rows = 0;
  double peak_normal = 0.0;
  while (std::getline(trace, line)) {
    const auto v = split(line);
    ASSERT_EQ(v.size(), columns.size());
    EXPECT_TRUE(std::isfinite(std::stod(v[fx])));
    peak_normal = std::max(peak_normal, std::stod(v[fz]));
    ++rows;
  }
  EXPECT_EQ(rows, 900);
  // Coulomb: the mean tangential force is at most mu times the largest normal force (0 until the
  // friction model acts)
  const double mean = metric(r.metrics, "friction_force_mean");
  EXPECT_GE(mean, 0.0);
  EXPECT_LE(mean, 0.3 * peak_normal);
}

}  // namespace
}  // namespace mvdc::sim
