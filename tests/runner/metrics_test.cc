// Metrics of one run on series with known answers (docs/scenarios.md defines each metric).
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "runner/metrics.h"
#include "tests/support/metrics.h"

namespace mvdc::sim {
namespace {

using test::metric;

// force held at `value` for `steps` control steps of 1 ms, appended to s
void hold(MetricSeries& s, double value, int steps) {
  for (int k = 0; k < steps; ++k) {
    s.t.push_back(static_cast<double>(s.t.size()) * 0.001);
    s.force.push_back(value);
    s.position.push_back(0.0);
  }
}

TEST(Metrics, ContactLossesCountsEveryFallFromContactToNoForce) {
  MetricsInput in;
  in.desired_force = 10.0;
  MetricSeries s;
  hold(s, 0.0, 100);  // approach: no contact yet, no loss
  hold(s, 5.0, 100);  // impact
  hold(s, 0.0, 10);   // a bounce: loss 1
  hold(s, 10.0, 200);
  hold(s, 0.0, 50);  // the workpiece removed: loss 2
  EXPECT_EQ(metric(compute_metrics(s, in), "contact_losses"), 2.0);

  MetricSeries never;
  hold(never, 0.0, 300);
  EXPECT_EQ(metric(compute_metrics(never, in), "contact_losses"), 0.0);

  // pressing along -z: contact is a negative force; a positive one is no contact
  MetricsInput down;
  down.desired_force = -10.0;
  MetricSeries pulled;
  hold(pulled, -10.0, 100);
  hold(pulled, 0.5, 10);  // loss 1
  hold(pulled, -10.0, 100);
  EXPECT_EQ(metric(compute_metrics(pulled, down), "contact_losses"), 1.0);
}

// One control step of 1 ms appended to s: the force, the reference's speed, the path error and
// the friction force.
void moving(MetricSeries& s, double force, double speed, double path, double friction) {
  s.t.push_back(static_cast<double>(s.t.size()) * 0.001);
  s.force.push_back(force);
  s.position.push_back(0.0);
  s.reference_speed.push_back(speed);
  s.path_error.push_back(path);
  s.friction_force.push_back(friction);
}

TEST(Metrics, MotionMetricsJudgeTheStepsWhereTheReferenceMovesInContact) {
  MetricsInput in;
  in.desired_force = 10.0;
  MetricSeries s;
  moving(s, 20.0, 0.0, 0.005, 9.0);   // at rest: none of it counts
  moving(s, 20.0, 1e-6, 0.005, 9.0);  // 1e-6 m/s is not moving (> 1e-6 is)
  // moving in contact: |f - F_d| = 1, 2, 0, 1, 2, 0; friction 0.3 f
  moving(s, 9.0, 0.05, 0.003, 2.7);
  moving(s, 12.0, 0.05, 0.003, 3.6);
  moving(s, 10.0, 2e-6, 0.003, 3.0);
  moving(s, 11.0, 0.05, 0.003, 3.3);
  moving(s, 0.0, 0.05, 0.004, 0.0);   // moving off the surface: path only
  moving(s, -1.0, 0.05, 0.004, 0.0);  // pulled, not pressed: no contact
  moving(s, 8.0, 0.05, 0.004, 2.4);
  moving(s, 10.0, 0.05, 0.004, 3.0);
  const Metrics m = compute_metrics(s, in);
  EXPECT_DOUBLE_EQ(metric(m, "force_rms_error_motion"), std::sqrt(10.0 / 6.0));
  EXPECT_DOUBLE_EQ(metric(m, "force_max_error_motion"), 2.0);
  // 4 steps 3 mm and 4 steps 4 mm: sqrt((4 * 9 + 4 * 16) / 8) mm
  EXPECT_NEAR(metric(m, "path_error_rms"), std::sqrt(12.5e-6), 1e-15);
  EXPECT_NEAR(metric(m, "friction_force_mean"), 18.0 / 6.0, 1e-15);

  // pressing along -z: contact is a negative force, F_d = -10
  MetricsInput down;
  down.desired_force = -10.0;
  MetricSeries pressed;
  moving(pressed, -9.0, 0.1, 0.0, 1.0);
  moving(pressed, -13.0, 0.1, 0.0, 3.0);
  moving(pressed, 2.0, 0.1, 0.0, 0.0);  // no contact
  const Metrics p = compute_metrics(pressed, down);
  EXPECT_DOUBLE_EQ(metric(p, "force_rms_error_motion"), std::sqrt(5.0));
  EXPECT_DOUBLE_EQ(metric(p, "force_max_error_motion"), 3.0);
  EXPECT_DOUBLE_EQ(metric(p, "path_error_rms"), 0.0);
  EXPECT_DOUBLE_EQ(metric(p, "friction_force_mean"), 2.0);
}

TEST(Metrics, MotionMetricsAreNullWhenTheyDoNotApply) {
  MetricsInput in;
  in.desired_force = 10.0;
  // the reference never moves
  MetricSeries still;
  moving(still, 10.0, 0.0, 0.001, 1.0);
  moving(still, 10.0, 0.0, 0.001, 1.0);
  for (const char* name : {"force_rms_error_motion", "force_max_error_motion", "path_error_rms", "friction_force_mean"})
    EXPECT_TRUE(std::isnan(metric(compute_metrics(still, in), name))) << name;
  // it moves, never in contact: only the path error applies
  MetricSeries air;
  moving(air, 0.0, 0.1, 0.002, 0.0);
  const Metrics a = compute_metrics(air, in);
  EXPECT_DOUBLE_EQ(metric(a, "path_error_rms"), 0.002);
  for (const char* name : {"force_rms_error_motion", "force_max_error_motion", "friction_force_mean"})
    EXPECT_TRUE(std::isnan(metric(a, name))) << name;
  // no reference (no source node): none applies; no path axes: no path error
  MetricSeries none;
  hold(none, 10.0, 5);
  for (const char* name : {"force_rms_error_motion", "force_max_error_motion", "path_error_rms", "friction_force_mean"})
    EXPECT_TRUE(std::isnan(metric(compute_metrics(none, in), name))) << name;
  air.path_error.clear();
  EXPECT_TRUE(std::isnan(metric(compute_metrics(air, in), "path_error_rms")));
}

TEST(Metrics, NewMetricsFollowTheExistingOnesInOrder) {
  const Metrics m = compute_metrics(MetricSeries{}, MetricsInput{});
  ASSERT_EQ(m.size(), 22u);
  EXPECT_EQ(m[16].first, "tracking_error_rms");
  EXPECT_EQ(m[17].first, "force_rms_error_motion");
  EXPECT_EQ(m[18].first, "force_max_error_motion");
  EXPECT_EQ(m[19].first, "path_error_rms");
  EXPECT_EQ(m[20].first, "friction_force_mean");
  EXPECT_EQ(m[21].first, "orientation_tracking_error_max");
  EXPECT_TRUE(std::isnan(m[21].second));  // no orientation series: the path does not turn the tool
}

// 1 s of 1 ms steps pressing 10 N: contact from the start, a bounce at t = 0.1 s (10 steps of no
// force), lost for good at t = 0.3 s. The tool stays at 0 until then, moves 0.5 mm toward the
// environment in 50 ms, then away at 2 cm/s.
MetricSeries wiped_over_an_edge() {
  MetricSeries s;
  for (int i = 0; i < 1000; ++i) {
    s.t.push_back(static_cast<double>(i) * 0.001);
    const bool bounce = i >= 100 && i < 110;
    s.force.push_back(i < 300 && !bounce ? 10.0 : 0.0);
    double z = 0.0;
    if (i >= 300 && i <= 350) z = -1e-5 * (i - 300);
    if (i > 350) z = -5e-4 + 2e-5 * (i - 350);
    s.position.push_back(z);
  }
  return s;
}

TEST(Metrics, LossAfterTakesTheFirstFallOfTheForceAtOrAfterIt) {
  const MetricSeries s = wiped_over_an_edge();
  MetricsInput in;
  in.desired_force = 10.0;
  EXPECT_EQ(judged_loss_time(s, in), -1.0);  // neither given
  in.loss_after = 0.2;
  EXPECT_DOUBLE_EQ(judged_loss_time(s, in), s.t[300]);
  in.loss_after = 0.1;  // at: the fall at t = 0.1 s (f(0.099) > 0, f(0.1) = 0)
  EXPECT_DOUBLE_EQ(judged_loss_time(s, in), s.t[100]);
  in.loss_after = 0.1005;  // after it: the next fall
  EXPECT_DOUBLE_EQ(judged_loss_time(s, in), s.t[300]);
  in.loss_after = 0.5;  // no fall left
  EXPECT_EQ(judged_loss_time(s, in), -1.0);
  in.loss_after = 0.2;
  in.loss_time = 0.6;  // a scheduled removal wins
  EXPECT_DOUBLE_EQ(judged_loss_time(s, in), 0.6);
  // pressing along -z: the fall of -f
  MetricSeries down = s;
  for (double& f : down.force) f = -f;
  MetricsInput d;
  d.desired_force = -10.0;
  d.loss_after = 0.2;
  EXPECT_DOUBLE_EQ(judged_loss_time(down, d), s.t[300]);
}

TEST(Metrics, LossAfterJudgesTheLossAsAScheduledOne) {
  const MetricSeries s = wiped_over_an_edge();
  MetricsInput in;
  in.desired_force = 10.0;
  const Metrics plain = compute_metrics(s, in);
  EXPECT_TRUE(std::isnan(metric(plain, "loss_excursion_toward")));
  EXPECT_DOUBLE_EQ(metric(plain, "steady_state_error"), -10.0);  // the window is the whole run: no force at its end

  in.loss_after = 0.2;
  const Metrics m = compute_metrics(s, in);
  // within 0.5 s of t = 0.3 s (through t = 0.8 s): 0.5 mm toward, then up to -0.5 + 0.02 * 450 mm away
  EXPECT_NEAR(metric(m, "loss_excursion_toward"), 5e-4, 1e-15);
  EXPECT_NEAR(metric(m, "loss_excursion_away"), -5e-4 + 2e-5 * 450, 1e-15);
  EXPECT_NEAR(metric(m, "loss_displacement_50ms"), -5e-4, 1e-15);
  // the judged window ends at the loss: its last 0.3 s hold the bounce, 10 of 300 steps at -10 N
  EXPECT_NEAR(metric(m, "steady_state_error"), -100.0 / 300.0, 1e-12);
  EXPECT_DOUBLE_EQ(metric(m, "peak_force"), 10.0);
  EXPECT_EQ(metric(m, "contact_losses"), 2.0);  // every fall counts, as before

  // exactly what a removal scheduled at the same instant gives
  MetricsInput scheduled;
  scheduled.desired_force = 10.0;
  scheduled.loss_time = s.t[300];
  const Metrics same = compute_metrics(s, scheduled);
  ASSERT_EQ(m.size(), same.size());
  for (std::size_t k = 0; k < m.size(); ++k) {
    if (std::isnan(m[k].second)) EXPECT_TRUE(std::isnan(same[k].second)) << m[k].first;
    else EXPECT_EQ(m[k].second, same[k].second) << m[k].first;
  }
}

// 3.1 s of 1 ms steps: the integral on at 0.1 s, f rising linearly to 10 N at 0.2 s, then 10 N +-
// 5 mN (5 Hz) until the tool reaches an edge at 2.5 s, where f falls linearly to 0 in 20 ms; after
// the loss the tool moves 1 mm/s toward the environment.
MetricSeries pressed_then_over_an_edge() {
  MetricSeries s;
  for (int i = 0; i < 3100; ++i) {
    const double t = static_cast<double>(i) * 0.001;
    s.t.push_back(t);
    double f = 0.0;
    if (i >= 100 && i < 200) f = 10.0 * (t - 0.1) / 0.1;
    if (i >= 200 && i < 2500) f = 10.0 + 0.005 * std::sin(2.0 * M_PI * 5.0 * t);
    if (i >= 2500 && i < 2520) f = 10.0 * (2520 - i) / 20.0;
    s.force.push_back(f);
    s.active.push_back(i >= 100 ? 1.0 : 0.0);
    s.position.push_back(i >= 2520 ? -1e-3 * (t - 2.52) : 0.0);
  }
  return s;
}

// A loss found after loss_after ends the fall over the edge: the window stops where the fall
// leaves the settle band (t = 2.5 s), so settling and ripple are the pressing phase's (before: settling null, ripple and
// late ripple 10 N, the fall itself); the excursions still count from the loss.
TEST(Metrics, LossAfterJudgesThePressingBeforeTheFallOverTheEdge) {
  const MetricSeries s = pressed_then_over_an_edge();
  MetricsInput in;
  in.desired_force = 10.0;
  in.loss_after = 2.0;
  ASSERT_DOUBLE_EQ(judged_loss_time(s, in), s.t[2520]);
  const Metrics m = compute_metrics(s, in);
  // into the 2 % band (9.8 N) at t = 0.198 s, 98 ms after the integral switched on
  EXPECT_NEAR(metric(m, "settling_time"), 0.098, 0.0011);
  // the 5 Hz ripple of 10 mN peak to peak (sampled at 1 ms: within 1e-6 N of it)
  EXPECT_NEAR(metric(m, "ripple"), 0.01, 1e-6);
  EXPECT_NEAR(metric(m, "late_ripple"), 0.01, 1e-6);
  // the last 0.3 s to the edge hold 1.5 periods: the mean of the sine's half period, 5 mN * 2 / (3 pi)
  EXPECT_NEAR(metric(m, "steady_state_error"), 0.005 * 2.0 / (3.0 * M_PI), 1e-6);
  EXPECT_NEAR(metric(m, "overshoot_percent"), 0.05, 1e-6);  // 5 mN of 10 N
  EXPECT_NEAR(metric(m, "peak_force"), 10.005, 1e-6);
  // from the loss at 2.52 s: 0.5 mm toward the environment in 0.5 s, 50 ms: 0.05 mm
  EXPECT_NEAR(metric(m, "loss_excursion_toward"), 5e-4, 1e-9);
  EXPECT_NEAR(metric(m, "loss_excursion_away"), 0.0, 1e-12);
  EXPECT_NEAR(metric(m, "loss_displacement_50ms"), -5e-5, 1e-9);
  // a removal scheduled at the same instant judges to the removal, as before
  MetricsInput scheduled;
  scheduled.desired_force = 10.0;
  scheduled.loss_time = s.t[2520];
  const Metrics removal = compute_metrics(s, scheduled);
  EXPECT_GT(metric(removal, "late_ripple"), 9.0);
  EXPECT_EQ(metric(removal, "loss_excursion_toward"), metric(m, "loss_excursion_toward"));
  // a force below the band for longer than 50 ms before the loss (here pressing 9 N for 2.3 s)
  // was not pressing at F_d: the window keeps to the loss, as for a removal
  MetricSeries low = s;
  for (std::size_t i = 200; i < 2520; ++i) low.force[i] -= 1.0;  // the fall from 9 N, to 0 at 2.518 s
  const Metrics found_low = compute_metrics(low, in);
  scheduled.loss_time = judged_loss_time(low, in);
  ASSERT_DOUBLE_EQ(scheduled.loss_time, low.t[2518]);
  const Metrics removal_low = compute_metrics(low, scheduled);
  for (std::size_t k = 0; k < found_low.size(); ++k) {
    if (std::isnan(found_low[k].second)) EXPECT_TRUE(std::isnan(removal_low[k].second)) << found_low[k].first;
    else EXPECT_EQ(found_low[k].second, removal_low[k].second) << found_low[k].first;
  }
}

}  // namespace
}  // namespace mvdc::sim
