// The paper scenario (graphs/paper/damping_sweep.yaml, zeta in {1, 2, 3, 4}): the predicted delay
// margin of the sampled loop against the simulated stability boundary, found by bisection on the
// force-sensor dead time (whole control periods) with the envelope-growth criterion of
// analysis/oscillation_verdict.h. Agreement within 20 % (docs/analysis.md).
#include <cmath>
#include <cstdio>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "analysis/analyze.h"
#include "analysis/stability_map.h"
#include "scenario/scenario.h"

namespace mvdc::analysis {
namespace {

const std::string kScenario = std::string(MVDC_SOURCE_DIR) + "/graphs/paper/damping_sweep.yaml";

bool unstable_at(const std::string& c, int samples, double dt) {
  sim::ScenarioOptions o;
  o.cases = {c};
  o.sets = parse_set_arguments({fmt::format("sensors.force.dead_time={:.9g}", samples * dt)});
  return simulate_and_judge(sim::load_scenario(kScenario, o).front()).unstable();
}

TEST(Validation, PaperScenarioPredictedMarginsAgreeWithSimulation) {
  for (int zeta = 1; zeta <= 4; ++zeta) {
    const std::string c = "zeta_" + std::to_string(zeta);
    sim::ScenarioOptions o;
    o.cases = {c};
    const AnalysisReport r = analyze_case(sim::load_scenario(kScenario, o).front());
    ASSERT_EQ(r.sampled.kind, DelayMargin::Kind::kFinite) << c;
    const double dt = r.lin.control_period;
    const double predicted = r.sampled.margin;
    // bracket: stable at 0.6x, unstable at 1.5x the prediction, then bisect to one period
    int stable = std::max(0, static_cast<int>(std::floor(0.6 * predicted / dt)));
    int unstable = static_cast<int>(std::ceil(1.5 * predicted / dt));
    int runs = 2;
    ASSERT_FALSE(unstable_at(c, stable, dt)) << c << ": unstable already at " << stable << " ms";
    ASSERT_TRUE(unstable_at(c, unstable, dt)) << c << ": still stable at " << unstable << " ms";
    while (unstable - stable > 1) {
      const int mid = (stable + unstable) / 2;
      (unstable_at(c, mid, dt) ? unstable : stable) = mid;
      ++runs;
    }
    const double simulated = 0.5 * (stable + unstable) * dt;
    const double error = (predicted - simulated) / simulated;
    std::printf(
        "[ validation ] zeta %d: predicted %.2f ms (continuous %.2f ms), simulated boundary %d..%d ms, error %+.1f%% (%d runs)\n",
        zeta, predicted * 1e3, r.continuous.margin * 1e3, stable, unstable, 100.0 * error, runs);
    EXPECT_LT(std::abs(error), 0.20) << c;
  }
}

}  // namespace
}  // namespace mvdc::analysis
