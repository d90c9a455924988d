// The seed paper's claims (Kanekiyo et al., sec. III-B Fig. 3 and sec. IV-B Figs. 7-8), each
// asserted with numbers measured from the scenarios in graphs/paper/ (the setup of docs/conventions.md).
// docs/reproduction.md shows the same numbers with the plots. The measured values quoted in the
// comments come from RelWithDebInfo on Debian 12 (Bullet 3.24, double precision); the bounds
// leave the margins stated next to them, so a regression in a layer, a virtual force, the sensor
// delay, the contact model or the arm fails here rather than in a reader's eyes.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner/runner.h"
#include "scenario/scenario.h"

namespace mvdc::sim {
namespace {

using CaseMetrics = std::map<std::string, double>;

std::string source_path(const std::string& relative) { return std::string(MVDC_SOURCE_DIR) + "/" + relative; }

// Runs every case of a scenario (writing nothing) and returns metrics by case name.
std::map<std::string, CaseMetrics> run_scenario(const std::string& relative, std::vector<std::string> sets = {}) {
  ScenarioOptions options;
  options.sets = parse_set_arguments(sets);
  std::map<std::string, CaseMetrics> out;
  for (const ScenarioCase& c : load_scenario(source_path(relative), options)) {
    const RunResult r = run_case(c, RunOptions{});
    EXPECT_TRUE(r.completed) << c.name;
    EXPECT_EQ(r.fault_steps, 0) << c.name;
    CaseMetrics m;
    for (const auto& [name, value] : r.metrics) m[name] = value;
    out[c.name] = m;
  }
  return out;
}

double get(const CaseMetrics& m, const std::string& name) {
  auto it = m.find(name);
  if (it == m.end()) {
    ADD_FAILURE() << "no metric " << name;
    return std::nan("");
  }
  return it->second;
}

// ---- Fig. 3: damping sweep at T = 10 ms (graphs/paper/damping_sweep.yaml) --------------------

class DampingSweep : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runs_ = new std::map<std::string, CaseMetrics>(run_scenario("graphs/paper/damping_sweep.yaml"));
  }
  static void TearDownTestSuite() {
    delete runs_;
    runs_ = nullptr;
  }
  static const CaseMetrics& at(const std::string& name) { return runs_->at(name); }
  static std::map<std::string, CaseMetrics>* runs_;
};
std::map<std::string, CaseMetrics>* DampingSweep::runs_ = nullptr;

TEST_F(DampingSweep, LowDampingOscillates) {
  // zeta = 1: sustained bouncing. Measured late_ripple (p-p over the last 0.5 s) 19.7 N, i.e. the
  // contact is lost and regained to the end; never settles (settling_time NaN), peak 19.7 N.
  const CaseMetrics& z1 = at("zeta_1");
  EXPECT_EQ(get(z1, "finite"), 1.0);
  EXPECT_GT(get(z1, "late_ripple"), 10.0);  // measured 19.7 N: margin 2x
  EXPECT_TRUE(std::isnan(get(z1, "settling_time")));
  EXPECT_GT(get(z1, "peak_force"), 15.0);  // measured 19.7 N
  // zeta = 2: a decaying oscillation. Measured ripple 3.65 N (p-p after first reaching 10 N),
  // overshoot 13.3 %, decayed by the end (late_ripple 6e-5 N).
  const CaseMetrics& z2 = at("zeta_2");
  EXPECT_GT(get(z2, "ripple"), 2.0);             // measured 3.65 N
  EXPECT_GT(get(z2, "overshoot_percent"), 8.0);  // measured 13.3 %
  EXPECT_LT(get(z2, "late_ripple"), 1e-3);       // measured 6.3e-5 N
}

TEST_F(DampingSweep, HighDampingShowsAlmostNoOscillation) {
  // zeta = 3 and 4: one small overshoot and no ringing. Measured ripple 0.257 N / 0.476 N
  // (2.6 % / 4.8 % of F_d), overshoot 2.5 % / 4.6 %, late_ripple 2e-11 N / 6e-10 N.
  for (const char* name : {"zeta_3", "zeta_4"}) {
    const CaseMetrics& m = at(name);
    SCOPED_TRACE(name);
    EXPECT_EQ(get(m, "finite"), 1.0);
    EXPECT_LT(get(m, "ripple"), 0.75);            // margin >= 1.5x over 0.476 N
    EXPECT_LT(get(m, "overshoot_percent"), 7.5);  // margin >= 1.6x over 4.6 %
    EXPECT_LT(get(m, "late_ripple"), 1e-6);
    EXPECT_LT(std::abs(get(m, "steady_state_error")), 1e-3);
  }
  // Oscillation decreases with damping from 1 to 3: late ripple 19.7 N -> 6e-5 N -> 2e-11 N,
  // ripple (from first reach) 19.7 N -> 3.65 N -> 0.26 N. (zeta 4's single overshoot, 0.48 N, is
  // larger than zeta 3's; neither rings.)
  EXPECT_GT(get(at("zeta_1"), "ripple"), 3.0 * get(at("zeta_2"), "ripple"));
  EXPECT_GT(get(at("zeta_2"), "ripple"), 5.0 * get(at("zeta_3"), "ripple"));
}

TEST_F(DampingSweep, SettlingTimeNearlyIndependentOfDamping) {
  // settling_time is measured from the integral's switch-on (first contact, F > 1 N) to the last
  // exit from the 2 % band. Measured: zeta 2: 0.494 s, zeta 3: 0.213 s, zeta 4: 0.261 s
  // (zeta 1 never settles). Doubling D from zeta 2 to 4 does not lengthen it; zeta 3 -> 4 (+33 % D)
  // lengthens it by 23 %.
  const double s2 = get(at("zeta_2"), "settling_time");
  const double s3 = get(at("zeta_3"), "settling_time");
  const double s4 = get(at("zeta_4"), "settling_time");
  EXPECT_LT(s2, 0.7);       // measured 0.494 s
  EXPECT_LT(s3, 0.35);      // measured 0.213 s
  EXPECT_LT(s4, 0.35);      // measured 0.261 s
  EXPECT_LT(s4, s2);        // more damping, not slower: 0.261 < 0.494
  EXPECT_LT(s4 / s3, 1.5);  // measured 1.23
  EXPECT_GT(s4 / s3, 1.0 / 1.5);
  // What does grow with damping in our setup: the free-space approach (start 5 cm above the
  // surface), so contact happens later. Measured contact_time 0.413 / 0.633 / 0.851 s. The docs
  // state this difference; the test pins it so it stays visible.
  EXPECT_LT(get(at("zeta_2"), "contact_time"), get(at("zeta_3"), "contact_time"));
  EXPECT_LT(get(at("zeta_3"), "contact_time"), get(at("zeta_4"), "contact_time"));
}

// ---- Figs. 7-8: contact loss at t = 2.0 s (graphs/paper/contact_loss.yaml) -------------------

class ContactLoss : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    runs_ = new std::map<std::string, CaseMetrics>(run_scenario("graphs/paper/contact_loss.yaml"));
  }
  static void TearDownTestSuite() {
    delete runs_;
    runs_ = nullptr;
  }
  static const CaseMetrics& at(const std::string& name) { return runs_->at(name); }
  static std::map<std::string, CaseMetrics>* runs_;
};
std::map<std::string, CaseMetrics>* ContactLoss::runs_ = nullptr;

TEST_F(ContactLoss, ForceIsHeldBeforeTheLoss) {
  // steady_state_error is the mean force error over the 0.3 s before the loss.
  // Measured -0.015 N (zeta2 = 1, still creeping in) and -8e-6 N (zeta2 = 4).
  for (const char* name : {"zeta2_1", "zeta2_4", "zeta2_1_no_reset"}) {
    SCOPED_TRACE(name);
    EXPECT_EQ(get(at(name), "finite"), 1.0);
    EXPECT_LT(std::abs(get(at(name), "steady_state_error")), 0.1);
  }
}

TEST_F(ContactLoss, SmallerOuterDampingMovesAwayFromTheEnvironment) {
  // zeta2 = 1 < zeta1 = 4 (Fig. 8): within 0.5 s after the loss the end-effector rises 5.83 mm
  // above where it was (loss_excursion_away); its only motion toward the environment is a 1.02 mm
  // dip in the first ~20 ms (the impedance spring's 2 mm deflection released while the delayed
  // sensor still reads 10 N). Net displacement after 50 ms: +0.27 mm (away).
  const CaseMetrics& m = at("zeta2_1");
  EXPECT_GT(get(m, "loss_excursion_away"), 4e-3);                                   // measured 5.83 mm
  EXPECT_LT(get(m, "loss_excursion_toward"), 1.5e-3);                               // measured 1.02 mm
  EXPECT_GT(get(m, "loss_excursion_away"), 4.0 * get(m, "loss_excursion_toward"));  // ratio 5.7
  EXPECT_GT(get(m, "loss_displacement_50ms"), 0.0);                                 // measured +0.27 mm
}

TEST_F(ContactLoss, EqualDampingMovesTowardTheEnvironment) {
  // zeta2 = zeta1 = 4 (Fig. 7): the end-effector only moves toward where the environment was:
  // 4.09 mm within 0.5 s (to X0 = 5 mm below the surface), never away (0 mm); -1.95 mm after 50 ms.
  const CaseMetrics& m = at("zeta2_4");
  EXPECT_GT(get(m, "loss_excursion_toward"), 3e-3);    // measured 4.09 mm
  EXPECT_LT(get(m, "loss_excursion_away"), 1e-4);      // measured 0
  EXPECT_LT(get(m, "loss_displacement_50ms"), -1e-3);  // measured -1.95 mm
}

TEST_F(ContactLoss, WithoutTheResetTheArmRunsAway) {
  // reset_on_contact_loss: false keeps integrating k_i (0 - F_d) = -200 N/s: the arm accelerates
  // into the force direction, 177 mm within 0.5 s (vs 1.0 mm with the reset, same gains).
  const double runaway = get(at("zeta2_1_no_reset"), "loss_excursion_toward");
  EXPECT_GT(runaway, 0.1);                                                 // measured 0.177 m
  EXPECT_GT(runaway, 50.0 * get(at("zeta2_1"), "loss_excursion_toward"));  // ratio 175
  EXPECT_EQ(get(at("zeta2_1_no_reset"), "loss_excursion_away"), 0.0);
}

// ---- beyond the paper: largest stable dead time per zeta (graphs/paper/delay_sweep.yaml) -----

TEST(DelaySweep, LargestStableDelayGrowsWithDamping) {
  // Stable: finite and late_ripple < 0.1 N (p-p of the contact force over the last 0.5 s of 3 s).
  // Measured on the grid 0, 5, ..., 40 ms, largest stable delay: zeta 1: 5 ms, 2: 10 ms, 3: 15 ms,
  // 4: 30 ms. The closest calls: zeta 3 at 20 ms (late_ripple 0.116 N, still decaying) and zeta 4
  // at 35 ms (0.159 N); zeta 4 at 30 ms is 7e-4 N, zeta 2 at 10 ms 6e-5 N.
  const std::vector<double> delays{0.0, 0.005, 0.01, 0.015, 0.02, 0.025, 0.03, 0.035, 0.04};
  std::map<std::string, double> largest{{"zeta_1", -1}, {"zeta_2", -1}, {"zeta_3", -1}, {"zeta_4", -1}};
  std::map<std::string, std::vector<bool>> stable;
  for (double T : delays) {
    const auto runs = run_scenario("graphs/paper/delay_sweep.yaml", {"sensors.force.dead_time=" + std::to_string(T)});
    for (const auto& [name, m] : runs) {
      const bool ok = get(m, "finite") == 1.0 && get(m, "late_ripple") < 0.1;
      stable[name].push_back(ok);
    }
  }
  for (auto& [name, flags] : stable) {
    // the largest delay below which every grid point is stable
    for (std::size_t i = 0; i < flags.size() && flags[i]; ++i) largest[name] = delays[i];
  }
  EXPECT_NEAR(largest["zeta_1"], 0.005, 1e-9);
  EXPECT_NEAR(largest["zeta_2"], 0.010, 1e-9);
  EXPECT_NEAR(largest["zeta_3"], 0.015, 1e-9);
  EXPECT_NEAR(largest["zeta_4"], 0.030, 1e-9);
  EXPECT_LT(largest["zeta_1"], largest["zeta_2"]);
  EXPECT_LT(largest["zeta_2"], largest["zeta_3"]);
  EXPECT_LT(largest["zeta_3"], largest["zeta_4"]);
  // and past the limit it really is unstable, not marginal: zeta 1 at 10 ms rings 19.7 N p-p.
  EXPECT_FALSE(stable["zeta_1"][2]);
  EXPECT_FALSE(stable["zeta_4"].back());  // zeta 4 at 40 ms: 19.8 N p-p
}

}  // namespace
}  // namespace mvdc::sim
