// graphs/tasks/step_down.yaml with Bullet (docs/tasks.md, "Contact tasks"): the wiping task over a
// 5 mm step down; contact is lost at the edge (x = 0.5 m, t = 3.5 s) while the tool moves. The
// paper's contact-loss rule (sec. IV-B): zeta2 < zeta1 lifts the tool after the edge, zeta2 =
// zeta1 lets it follow the surface down. The scenario's `expect:` asserts each case's loss
// excursions; this test adds what compares cases or reads the trace around the loss: how long the
// tool is off the surface, and the force each controller presses the lower face with.
#include <algorithm>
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

const std::string kScenario = test::source_path("graphs/tasks/step_down.yaml");
constexpr double kEdgeTime = 3.5;  // s: the reference reaches the edge x = 0.5 m

using test::CaseRun;
using test::metric;
using test::number_text;

CaseRun run(const std::string& case_name) { return test::run_scenario_case(kScenario, case_name); }

// the first instant after `after` at which the true normal force falls from > 0 to 0 (loss), or
// rises from 0 to > 0 (touch); NaN when none
double first_change(const TraceColumns& trace, double after, bool loss) {
  const auto t = trace.column("t"), f = trace.column("f_ext.z");
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k] < after) continue;
    if (loss ? (f[k - 1] > 0.0 && !(f[k] > 0.0)) : (!(f[k - 1] > 0.0) && f[k] > 0.0)) return t[k];
  }
  return NAN;
}

double mean(const TraceColumns& trace, const std::string& name, double from, double to) {
  const auto t = trace.column("t"), v = trace.column(name);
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

TEST(StepDown, Zeta2BelowZeta1LiftsTheToolAfterTheEdgeZeta2EqualZeta1FollowsTheSurfaceDown) {
  const CaseRun lifts = run("zeta2_1");
  const CaseRun follows = run("zeta2_4");
  // both lose the contact at the edge, 12 ms after the reference reaches it: the friction makes the
  // tool lag 0.55 mm (11 ms at 0.05 m/s); measured 3.512 s in both
  const double loss_1 = first_change(lifts.trace, 2.0, true), loss_4 = first_change(follows.trace, 2.0, true);
  EXPECT_GT(loss_1, kEdgeTime);
  EXPECT_LT(loss_1, kEdgeTime + 0.02);
  EXPECT_NEAR(loss_4, loss_1, 0.002);
  // zeta2 < zeta1: up after the edge, above where it lost the contact; zeta2 = zeta1: never up
  const double away_1 = metric(lifts.metrics, "loss_excursion_away");
  const double away_4 = metric(follows.metrics, "loss_excursion_away");
  RecordProperty("zeta2_1_loss_excursion_away_m", number_text(away_1));
  RecordProperty("zeta2_4_loss_excursion_away_m", number_text(away_4));
  EXPECT_GT(away_1, 1.5e-3);  // 1.72 mm
  EXPECT_LT(away_4, 1e-5);
  // zeta2 = zeta1 comes down onto the lower face (4.8 mm below the upper one's 0.2 mm press) ...
  const double toward_4 = metric(follows.metrics, "loss_excursion_toward");
  RecordProperty("zeta2_4_loss_excursion_toward_m", number_text(toward_4));
  EXPECT_GT(toward_4, 4.5e-3);  // 4.98 mm
  EXPECT_LT(toward_4, 5.0e-3);
  // ... and touches it again three times sooner (measured 0.172 s against 0.504 s) than zeta2 < zeta1, whose lift leaves more of the
  // lower face unwiped (0.05 m/s times the time off the surface)
  const double off_1 = first_change(lifts.trace, loss_1, false) - loss_1;
  const double off_4 = first_change(follows.trace, loss_4, false) - loss_4;
  RecordProperty("zeta2_1_time_off_surface_s", number_text(off_1));
  RecordProperty("zeta2_4_time_off_surface_s", number_text(off_4));
  EXPECT_GT(off_1, 0.4);
  EXPECT_LT(off_4, 0.2);
  EXPECT_GT(off_1, 2.5 * off_4);
}

// The edge is a clean loss: the upper box keeps pushing the tool up out of its top face until the
// tool point leaves it (the face it entered through), never along +x out of its side face in the
// last 0.2 mm; its friction pulls along -x. One contact loss per case, the impedance's included.
TEST(StepDown, TheEdgePushesNoToolSidewaysAndIsOneContactLoss) {
  for (const char* name : {"zeta2_1", "zeta2_4", "series_admittance_impedance", "impedance"}) {
    const CaseRun r = run(name);
    const auto t = r.trace.column("t"), fx = r.trace.column("f_ext.x");
    double most_forward = -INFINITY;  // N: the largest f_ext.x around the edge
    for (std::size_t k = 0; k < t.size(); ++k)
      if (t[k] > kEdgeTime - 0.1 && t[k] < kEdgeTime + 0.1) most_forward = std::max(most_forward, fx[k]);
    RecordProperty(std::string(name) + "_largest_f_ext_x_at_the_edge_N", number_text(most_forward));
    EXPECT_LE(most_forward, 0.0) << name;
    EXPECT_EQ(metric(r.metrics, "contact_losses"), 1.0) << name;
  }
}

TEST(StepDown, MvdfcPressesTheLowerFaceWithTenNewtonsTheOthersDoNot) {
  // on the lower face, 1.5 s after the edge (t = 5..5.5 s, still moving)
  EXPECT_NEAR(mean(run("zeta2_1").trace, "f_ext.z", 5.0, 5.5), 10.0, 0.1);
  EXPECT_NEAR(mean(run("zeta2_4").trace, "f_ext.z", 5.0, 5.5), 10.0, 0.01);
  // the two layers: the force follows the reference's depth below the face, through the springs
  // in series: (22.2 - 5) mm / (1/500 + 1/5000 + 1/50000) m/N = 7.748 N
  EXPECT_NEAR(mean(run("series_admittance_impedance").trace, "f_ext.z", 5.0, 5.5), 0.0172 / 0.00222, 0.02);
  // the impedance: its reference is 3 mm above the lower face; it never touches it again
  const CaseRun impedance = run("impedance");
  EXPECT_EQ(mean(impedance.trace, "f_ext.z", kEdgeTime + 0.1, 6.0), 0.0);
  EXPECT_TRUE(std::isnan(first_change(impedance.trace, kEdgeTime + 0.05, false)));
}

// metrics.loss_after ends the judged window where the force falls out of 10 N +- 2 % at the edge:
// the metrics judge the pressing on the upper face (before: settling_time null, late_ripple 10 N
// and ripple the peak force in every MVDFC case, the fall itself). Measured: zeta2_4 settles in
// 0.249 s, late ripple 7e-8 N, ripple 0.644 N (its overshoot and the start of the wipe); zeta2_1 0.631 s,
// 3.6e-4 N.
TEST(StepDown, MetricsJudgeThePressingBeforeTheEdge) {
  const CaseRun follows = run("zeta2_4");
  EXPECT_NEAR(metric(follows.metrics, "settling_time"), 0.249, 0.01);
  EXPECT_LT(metric(follows.metrics, "late_ripple"), 1e-3);
  EXPECT_LT(metric(follows.metrics, "ripple"), 1.0);
  EXPECT_LT(std::abs(metric(follows.metrics, "steady_state_error")), 1e-3);
  const CaseRun lifts = run("zeta2_1");
  EXPECT_NEAR(metric(lifts.metrics, "settling_time"), 0.631, 0.01);
  EXPECT_LT(metric(lifts.metrics, "late_ripple"), 1e-2);
  EXPECT_LT(std::abs(metric(lifts.metrics, "steady_state_error")), 1e-2);
  // the excursions still count from the loss: zeta2_4 4.98 mm down, never up
  EXPECT_NEAR(metric(follows.metrics, "loss_excursion_toward"), 4.98e-3, 0.05e-3);
}

}  // namespace
}  // namespace mvdc::sim
