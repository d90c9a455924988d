// The seed paper's Panda claims (sec. III-D, IV-B) on the simulated Panda-like arm:
// graphs/paper/panda_damping.yaml and graphs/paper/panda_contact_loss.yaml, run in the loop with
// the MVDFC graph graphs/panda_mvdfc.yaml. docs/reproduction.md ("Panda") shows the numbers.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <string>

#include "runner/runner.h"
#include "scenario/scenario.h"

namespace mvdc::sim {
namespace {

const std::string kPaper = std::string(MVDC_SOURCE_DIR) + "/graphs/paper/";

using MetricMap = std::map<std::string, double>;

std::map<std::string, MetricMap> run_all(const std::string& file) {
  std::map<std::string, MetricMap> out;
  ScenarioOptions so;  // MVDC_PANDA_SET="PATH=VALUE;PATH=VALUE" tries --set overrides (exploration only)
  if (const char* sets = std::getenv("MVDC_PANDA_SET")) {
    std::string all = sets;
    for (std::size_t from = 0; from < all.size();) {
      const std::size_t to = std::min(all.find(';', from), all.size());
      if (to > from) so.sets.push_back(parse_set_argument(all.substr(from, to - from)));
      from = to + 1;
    }
  }
  for (const ScenarioCase& c : load_scenario(kPaper + file, so)) {
    RunOptions options;  // MVDC_PANDA_OUT=DIR keeps the traces (DIR/<scenario>/<case>/trace.csv)
    if (const char* dir = std::getenv("MVDC_PANDA_OUT")) {
      options.case_dir = std::string(dir) + "/" + file.substr(0, file.size() - 5) + "/" + c.name;
      options.write_plot = false;
    }
    const RunResult r = run_case(c, options);
    EXPECT_TRUE(r.completed) << c.name;
    EXPECT_EQ(r.fault_steps, 0) << c.name;
    MetricMap m(r.metrics.begin(), r.metrics.end());
    std::printf("%s %-8s", file.c_str(), c.name.c_str());
    for (const auto& [k, v] : r.metrics) std::printf(" %s=%.4g", k.c_str(), v);
    std::printf("\n");
    out[c.name] = m;
  }
  return out;
}

TEST(PandaClaims, DampingSweep) {
  auto m = run_all("panda_damping.yaml");
  ASSERT_EQ(m.size(), 4u);
  for (auto& [name, v] : m) EXPECT_EQ(v["finite"], 1.0) << name;
  auto& z1 = m["zeta_1"];
  auto& z2 = m["zeta_2"];
  auto& z3 = m["zeta_3"];
  auto& z4 = m["zeta_4"];
  // low damping oscillates: large overshoot, still oscillating in the last 0.5 s, never settles
  EXPECT_GT(z1["overshoot_percent"], 100.0);
  EXPECT_GT(z1["late_ripple"], 5.0);
  EXPECT_GT(z2["late_ripple"], 2.0);
  EXPECT_TRUE(std::isnan(z1["settling_time"]));
  EXPECT_TRUE(std::isnan(z2["settling_time"]));
  // overshoot falls as zeta grows
  EXPECT_GT(z1["overshoot_percent"], z2["overshoot_percent"]);
  EXPECT_GT(z2["overshoot_percent"], z3["overshoot_percent"]);
  // zeta = 3 and 4: almost no oscillation (< 10 % overshoot, < 0.2 N late ripple), 10 N held
  for (auto* v : {&z3, &z4}) {
    EXPECT_LT((*v)["overshoot_percent"], 10.0);
    EXPECT_LT((*v)["late_ripple"], 0.2);
    EXPECT_LT(std::abs((*v)["steady_state_error"]), 0.05);
  }
  // ... with nearly the same settling time (within 25 % of each other)
  ASSERT_TRUE(std::isfinite(z3["settling_time"]) && std::isfinite(z4["settling_time"]));
  EXPECT_LT(std::abs(z4["settling_time"] - z3["settling_time"]), 0.25 * z3["settling_time"]);
}

TEST(PandaClaims, ContactLoss) {
  auto m = run_all("panda_contact_loss.yaml");
  ASSERT_EQ(m.size(), 2u);
  auto& a = m["zeta2_1"];  // zeta2 < zeta1
  auto& b = m["zeta2_4"];  // zeta2 = zeta1
  // both hold 10 N before the loss
  EXPECT_LT(std::abs(a["steady_state_error"]), 0.2);
  EXPECT_LT(std::abs(b["steady_state_error"]), 0.2);
  // zeta2 < zeta1: the tool moves away from where the workpiece was, more than toward it
  EXPECT_GT(a["loss_excursion_away"], 0.003);
  EXPECT_GT(a["loss_excursion_away"], 2.0 * a["loss_excursion_toward"]);
  // zeta2 = zeta1: it moves toward it and never away
  EXPECT_GT(b["loss_excursion_toward"], 0.003);
  EXPECT_LT(b["loss_excursion_away"], 0.0005);
  EXPECT_GT(b["loss_excursion_toward"], a["loss_excursion_toward"]);
}

}  // namespace
}  // namespace mvdc::sim
