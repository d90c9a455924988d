// The simulated stability verdict (analysis/oscillation_verdict.h) on series with a known
// answer, and `stability-map --simulate` on the paper scenarios against the prediction: the issue's
// two commands (contact loss with its removal event; the damping sweep with 0.05 N sensor noise).
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "analysis/oscillation_verdict.h"
#include "analysis/stability_map.h"
#include "scenario/scenario.h"
#include "studies/sweep.h"
#include "tests/runner/test_paths.h"

namespace mvdc::analysis {
namespace {

using Kind = SimulatedVerdict::Kind;
constexpr double kDt = 0.001;

// free motion until `contact` s (sensed: noise only), then pressing 10 N with an oscillation of
// amplitude a0 * exp(rate t) at 10 Hz; the true force clipped at 0 (a unilateral contact)
sim::MetricSeries series(double duration, double contact, double a0, double rate, double noise = 0.0,
                         unsigned seed = 1) {
  sim::MetricSeries s;
  std::mt19937 rng(seed);
  std::normal_distribution<double> gauss(0.0, noise > 0.0 ? noise : 1.0);
  for (long k = 0; k < std::lround(duration / kDt); ++k) {
    const double t = static_cast<double>(k) * kDt;
    const double in = t - contact;
    const double f = in < 0.0 ? 0.0 : std::max(0.0, 10.0 + a0 * std::exp(rate * in) * std::sin(2.0 * M_PI * 10.0 * in));
    s.t.push_back(t);
    s.force.push_back(f);
    s.sensed_force.push_back(f + (noise > 0.0 ? gauss(rng) : 0.0));
    s.position.push_back(0.0);
  }
  return s;
}

SimulatedVerdict judge(const sim::MetricSeries& s, std::vector<EventInterval> events = {}) {
  JudgedRun run;
  run.series = &s;
  run.desired_force = 10.0;
  run.dead_time = 0.01;
  run.events = std::move(events);
  return judge_oscillation(run);
}

TEST(OscillationVerdict, DecayingIsStableGrowingIsUnstable) {
  const auto decaying = series(3.0, 0.4, 3.0, -2.0);
  const SimulatedVerdict d = judge(decaying);
  EXPECT_EQ(d.kind, Kind::kStable) << d.reason;
  EXPECT_NEAR(d.window_from, 0.4, 1e-9);
  EXPECT_NEAR(d.window_to, 3.0, 1e-9);
  EXPECT_EQ(d.noise_floor, 0.0);
  // the envelope of a sine is amplitude / sqrt 2; a third of the window (0.867 s) decays by e^-1.73
  EXPECT_NEAR(d.late_envelope / d.earlier_envelope, std::exp(-2.0 * 2.6 / 3.0), 0.02);
  const SimulatedVerdict g = judge(series(3.0, 0.4, 0.1, 0.5));
  EXPECT_EQ(g.kind, Kind::kUnstable) << g.reason;
  EXPECT_NEAR(g.late_envelope / g.earlier_envelope, std::exp(0.5 * 2.6 / 3.0), 0.02);
}

TEST(OscillationVerdict, NoiseIsNotOscillation) {
  // a settled contact under 0.05 N sensor noise: the old fixed 0.05 N threshold called it oscillating
  const SimulatedVerdict v = judge(series(3.0, 0.4, 0.0, 0.0, 0.05));
  EXPECT_EQ(v.kind, Kind::kStable) << v.reason;
  EXPECT_NEAR(v.noise_floor, 0.05, 0.005);  // measured in the free motion 0.011..0.4 s
  EXPECT_LT(v.late_envelope, 0.02);         // what is left after the noise floor is taken out (sampling error)
  // a persistent 0.5 N oscillation in the same noise is one
  EXPECT_EQ(judge(series(3.0, 0.4, 0.5, 0.0, 0.05)).kind, Kind::kUnstable);
}

TEST(OscillationVerdict, ABouncingLimitCycleIsUnstableEvenWhenItsAmplitudeWanders) {
  // amplitude 30 N falling to 10.6 N: the late envelope is below 0.8 x the earlier one, but the
  // contact opens in every cycle
  const SimulatedVerdict v = judge(series(3.0, 0.4, 30.0, -0.4));
  EXPECT_LT(v.late_envelope, 0.8 * v.earlier_envelope);
  EXPECT_EQ(v.kind, Kind::kUnstable);
  EXPECT_NE(v.reason.find("the contact opens"), std::string::npos) << v.reason;
}

TEST(OscillationVerdict, EventsBoundTheWindow) {
  // growth until a removal at 2.0 s, then (out of contact) nothing: judged on 0.4..2.0 s only
  auto s = series(3.0, 0.4, 0.1, 1.0);
  for (std::size_t i = 0; i < s.t.size(); ++i)
    if (s.t[i] >= 2.0) s.force[i] = s.sensed_force[i] = 0.0;
  const SimulatedVerdict removed = judge(s, {{2.0, 2.0}});
  EXPECT_EQ(removed.kind, Kind::kUnstable) << removed.reason;
  EXPECT_NEAR(removed.window_to, 2.0, 1e-9);
  // without the event the run leaves the contact: cannot judge, and says why
  const SimulatedVerdict left = judge(s);
  EXPECT_EQ(left.kind, Kind::kCannotJudge);
  EXPECT_EQ(left.reason, "the tool is out of contact over the last third of the window (2.133..3.000 s)");
  // a fault 1.0..1.05 s: the window ends where it starts, too short to judge
  const SimulatedVerdict fault = judge(series(3.0, 0.4, 3.0, -2.0), {{1.0, 1.05}});
  EXPECT_EQ(fault.kind, Kind::kCannotJudge);
  EXPECT_EQ(fault.reason, "the window in contact without events, 0.400..1.000 s, is shorter than 0.75 s");
}

TEST(OscillationVerdict, CannotJudgeWithoutContactOrNoiseFloor) {
  EXPECT_EQ(judge(series(3.0, 5.0, 0.0, 0.0)).reason, "no contact in the run");
  EXPECT_EQ(judge(series(3.0, 0.03, 0.0, 0.0)).reason,
            "0.019 s of free motion before contact: at least 0.05 s are needed to measure the noise floor");
  auto s = series(3.0, 0.4, 0.0, 0.0);
  s.force[2000] = NAN;
  const SimulatedVerdict v = judge(s);
  EXPECT_EQ(v.kind, Kind::kUnstable);
  EXPECT_EQ(v.reason, "the contact force is non-finite at t = 2.000 s");
}

// The first simulated-unstable dead time of a value's row, s (inf: none).
double first_unstable(const std::vector<MapCell>& cells, const std::string& value) {
  for (const MapCell& c : cells)
    if (c.value == value && c.verdict.unstable()) return c.dead_time;
  return INFINITY;
}

std::vector<MapCell> simulated_map(const std::string& scenario, const std::string& cases,
                                   std::vector<std::string> sets) {
  StabilityMapOptions o;
  o.param = sim::parse_sweep_param("case=" + cases);
  o.delay_argument = "0:0.04:0.005";
  o.delays = parse_delay_range(o.delay_argument);
  o.scenario.sets = parse_set_arguments(sets);
  o.simulate = true;
  o.jobs = 2;
  o.progress = false;
  std::string note;
  return stability_map(test::source_path(scenario), o, note);
}

// The boundary agrees with the prediction within one grid step: the first unstable delay is the
// first the prediction calls unstable, or one step either side.
void expect_agreement(const std::vector<MapCell>& cells, const std::string& value, double expected_first_unstable) {
  const double step = 0.005;
  double predicted = INFINITY;
  for (const MapCell& c : cells) {
    if (c.value != value) continue;
    EXPECT_TRUE(c.simulated);
    EXPECT_NE(c.verdict.kind, Kind::kCannotJudge) << value << " at " << c.dead_time << ": " << c.verdict.reason;
    if (!c.predicted_stable && !std::isfinite(predicted)) predicted = c.dead_time;
  }
  const double simulated = first_unstable(cells, value);
  EXPECT_LE(std::abs(simulated - predicted), step + 1e-9)
      << value << ": simulated " << simulated << " s, predicted " << predicted << " s";
  EXPECT_NEAR(simulated, expected_first_unstable, 1e-9) << value;  // measured
}

// mvdc stability-map graphs/paper/contact_loss.yaml --param case=zeta2_1,zeta2_4 --delay 0:0.04:0.005 --simulate
// Predicted margins 19.59 ms (zeta2 = 1) and 38.78 ms (zeta2 = 4); the removal at 2.0 s ends the
// judged window (the old criterion judged the free motion after it and called every cell stable).
TEST(StabilityMapSimulate, ContactLossAgreesWithThePrediction) {
  const auto cells = simulated_map("graphs/paper/contact_loss.yaml", "zeta2_1,zeta2_4", {});
  ASSERT_EQ(cells.size(), 18u);
  expect_agreement(cells, "zeta2_1", 0.020);
  expect_agreement(cells, "zeta2_4", 0.040);
  for (const MapCell& c : cells) {
    EXPECT_NEAR(c.verdict.window_to, 2.0, 1e-9);
    EXPECT_EQ(c.verdict.noise_floor, 0.0);  // no sensor noise configured
  }
  // measured: above the margin the envelope grows or persists at 5-9 N; at 35 ms (zeta2 = 4,
  // 90 % of its margin) it still decays, 0.75 N -> 0.32 N
  EXPECT_GT(cells[4].verdict.late_envelope, 3.0);
  EXPECT_NEAR(cells[16].verdict.late_envelope, 0.32, 0.05);
  EXPECT_NEAR(cells[16].verdict.earlier_envelope, 0.75, 0.1);
}

// The damping sweep with --set sensors.force.noise_std=0.05 (the old fixed 0.05 N threshold
// called every cell oscillating). Predicted 7.56, 11.87, 22.38, 38.78 ms for zeta 1..4.
TEST(StabilityMapSimulate, NoisyDampingSweepAgreesWithThePrediction) {
  const auto cells =
      simulated_map("graphs/paper/damping_sweep.yaml", "zeta_1,zeta_2,zeta_3,zeta_4", {"sensors.force.noise_std=0.05"});
  ASSERT_EQ(cells.size(), 36u);
  expect_agreement(cells, "zeta_1", 0.010);
  expect_agreement(cells, "zeta_2", 0.015);
  expect_agreement(cells, "zeta_3", 0.025);
  expect_agreement(cells, "zeta_4", 0.040);
  for (const MapCell& c : cells) {
    EXPECT_NEAR(c.verdict.noise_floor, 0.05, 0.006) << c.value << " " << c.dead_time;  // measured 0.048..0.055 N
    if (!c.verdict.unstable()) {
      EXPECT_LT(c.verdict.late_envelope, 0.1) << c.value << " " << c.dead_time;
    }
  }
}

// A sensor fault in a simulated cell: the loop injects it (the old copy of the loop skipped
// faults and indexed the object list with the fault's object index -1) and the window ends where
// it starts.
TEST(StabilityMapSimulate, AFaultEndsTheJudgedWindow) {
  sim::ScenarioOptions o;
  o.cases = {"zeta_3"};
  o.sets = parse_set_arguments({"events=[{time: 2.5, fault: spike, sensor: force, duration: 0.05, magnitude: 30}]"});
  const SimulatedVerdict v =
      simulate_and_judge(sim::load_scenario(test::source_path("graphs/paper/damping_sweep.yaml"), o).front());
  EXPECT_EQ(v.kind, Kind::kStable) << v.reason;
  EXPECT_NEAR(v.window_from, 0.633, 1e-9);  // the first contact
  EXPECT_NEAR(v.window_to, 2.5, 1e-9);
  o.sets = parse_set_arguments({"events=[{time: 1.0, fault: spike, sensor: force, duration: 0.05, magnitude: 30}]"});
  const SimulatedVerdict early =
      simulate_and_judge(sim::load_scenario(test::source_path("graphs/paper/damping_sweep.yaml"), o).front());
  EXPECT_EQ(early.kind, Kind::kCannotJudge);
  EXPECT_EQ(early.reason, "the window in contact without events, 0.633..1.000 s, is shorter than 0.75 s");
}

TEST(StabilityMapSimulate, TheCsvNamesTheCriterionAndRoundTrips) {
  std::vector<MapCell> cells(2);
  cells[0].value = "a";
  cells[0].dead_time = 0.01;
  cells[0].margin = 0.02;
  cells[0].predicted_stable = true;
  cells[0].simulated = true;
  cells[0].verdict.kind = Kind::kCannotJudge;
  cells[0].verdict.window_from = 0.5;
  cells[0].verdict.window_to = 0.8;
  cells[1] = cells[0];
  cells[1].simulated = false;
  const std::string csv = stability_map_csv("p", cells);
  EXPECT_EQ(
      csv,
      "p,dead_time_s,predicted_margin_s,continuous_margin_s,predicted_stable,simulated,criterion,simulated_verdict,window_from_s,"
      "window_to_s,noise_floor_N,earlier_envelope_N,late_envelope_N\n"
      "a,0.01,0.02,0,1,1,envelope_growth,cannot_judge,0.5,0.8,0,0,0\n"
      "a,0.01,0.02,0,1,0,,,,,,,\n");
  const auto back = parse_stability_map_csv(csv);
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].verdict.kind, Kind::kCannotJudge);
  EXPECT_EQ(back[0].verdict.window_to, 0.8);
  EXPECT_FALSE(back[1].simulated);
}

}  // namespace
}  // namespace mvdc::analysis
