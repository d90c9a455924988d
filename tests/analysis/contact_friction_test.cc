// Friction in the stability analysis (analysis/contact_friction.h, docs/analysis.md
// "Friction"): the sticking and sliding contact matrices in closed form, the regime decision, and
// the shipped stick-slip scenario (graphs/tasks/incline_stick_slip.yaml) predicted against its
// simulation: the limit cycle's frequency, the verdicts, the frictionless model's miss.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/analyze.h"
#include "analysis/contact_friction.h"
#include "analysis/stability_map.h"
#include "runner/closed_loop.h"
#include "scenario/scenario.h"

namespace mvdc::analysis {
namespace {

const std::string kScenario = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/incline_stick_slip.yaml";
const double kTilt = 15.0 * M_PI / 180.0;

AxisVector vec(std::initializer_list<double> v) {
  AxisVector x(static_cast<Eigen::Index>(v.size()));
  Eigen::Index i = 0;
  for (double e : v) x[i++] = e;
  return x;
}

sim::ContactParams law(double mu_k, double mu_s = -1.0) {
  sim::ContactParams c;
  c.stiffness = 5.0e4;
  c.damping = 30.0;
  c.friction = mu_k;
  c.static_friction = mu_s;
  return c;
}

TEST(ContactFriction, StickingIsTheAnchorSpringAlongTheSurface) {
  // 15 deg incline on axes (x, z): sticking adds k_t (I - n n^T); with k_t = K, c_t = D (the
  // contact law's) the contact is isotropic: K I, D I
  const std::vector<std::string> axes{"x", "z"};
  const AxisVector n = vec({std::sin(kTilt), std::cos(kTilt)});
  const AxisMatrix P = tangent_projector(n, axes);
  const ContactMatrices stick = contact_matrices(law(0.4), ContactRegime::kSticking, n, P, AxisVector::Zero(2));
  EXPECT_LT((stick.K - 5.0e4 * AxisMatrix::Identity(2, 2)).norm(), 1e-10);
  EXPECT_LT((stick.D - 30.0 * AxisMatrix::Identity(2, 2)).norm(), 1e-13);
  const ContactMatrices none = contact_matrices(law(0.0), ContactRegime::kFrictionless, n, P, AxisVector::Zero(2));
  EXPECT_EQ(none.K, AxisMatrix(5.0e4 * n * n.transpose()));
  EXPECT_NEAR(none.K(0, 1), 5.0e4 * std::sin(kTilt) * std::cos(kTilt), 1e-10);
  // sliding: dF = (n + mu_k t) dF_n, so K (n + mu_k t) n^T: no stiffness along the surface
  const AxisVector t = vec({-std::cos(kTilt), std::sin(kTilt)});
  const ContactMatrices slide = contact_matrices(law(0.3), ContactRegime::kSliding, n, P, t);
  EXPECT_LT((slide.K - 5.0e4 * (n + 0.3 * t) * n.transpose()).norm(), 1e-10);
  EXPECT_NEAR((slide.K * t).norm(), 0.0, 1e-10);
  EXPECT_NEAR(t.dot(slide.K * n), 0.3 * 5.0e4, 1e-9);
  // an axis that is no world axis gets no tangential spring
  const AxisMatrix P3 = tangent_projector(vec({0.0, 1.0, 0.0}), {"x", "z", "ry"});
  EXPECT_EQ(P3, AxisMatrix(vec({1.0, 0.0, 0.0}).asDiagonal()));
}

TEST(ContactFriction, RegimeIsStickingWithinTheStaticCone) {
  const std::vector<std::string> axes{"x", "z"};
  const AxisVector n = vec({std::sin(kTilt), std::cos(kTilt)});
  const AxisMatrix P = tangent_projector(n, axes);
  const AxisVector down = vec({0.0, 10.0});  // a vertical 10 N press on the incline
  const RegimeDecision d = decide_regime(law(0.4), n, P, down);
  EXPECT_EQ(d.regime, ContactRegime::kSticking);
  EXPECT_NEAR(d.normal_force, 10.0 * std::cos(kTilt), 1e-12);
  EXPECT_NEAR(d.tangential_force, 10.0 * std::sin(kTilt), 1e-12);
  EXPECT_NEAR(d.limit, 0.4 * 10.0 * std::cos(kTilt), 1e-12);
  EXPECT_NEAR(d.direction.dot(n), 0.0, 1e-15);
  // mu_s = 0.25 < tan 15 = 0.268: it slides; mu_s decides, not mu_k
  EXPECT_EQ(decide_regime(law(0.2, 0.25), n, P, down).regime, ContactRegime::kSliding);
  EXPECT_EQ(decide_regime(law(0.2, 0.27), n, P, down).regime, ContactRegime::kSticking);
  // no tangential force needed: it sticks whatever mu; frictionless is its own regime
  EXPECT_EQ(decide_regime(law(0.01), n, P, AxisVector(10.0 * n)).regime, ContactRegime::kSticking);
  EXPECT_EQ(decide_regime(law(0.0), n, P, down).regime, ContactRegime::kFrictionless);
  // the anchor: where the straight approach first touches the face
  const auto a = approach_contact(vec({0.5, -0.495}), vec({0.5, -0.505}), n, n.dot(vec({0.5, -0.5})));
  ASSERT_TRUE(a.has_value());
  EXPECT_NEAR((*a - vec({0.5, -0.5})).norm(), 0.0, 1e-12);
  EXPECT_FALSE(approach_contact(vec({0.5, -0.51}), vec({0.5, -0.505}), n, n.dot(vec({0.5, -0.5}))).has_value());
}

sim::ScenarioCase incline(const std::string& c, std::vector<std::string> sets = {}) {
  sim::ScenarioOptions o;
  o.cases = {c};
  o.sets = parse_set_arguments(sets);
  return sim::load_scenario(kScenario, o).front();
}

// the simulated contact force (world x and z) and friction magnitude per control step
struct Recorder : sim::StepObserver {
  std::vector<double> t, fx, fz, friction;
  void on_step(const sim::ClosedLoop& loop) override {
    t.push_back(loop.time());
    fx.push_back(loop.true_force()[0]);
    fz.push_back(loop.true_force()[loop.true_force().size() - 1]);  // z, the last axis (x, z or x, y, z)
    friction.push_back(loop.true_friction_force().norm());
  }
};

TEST(ContactFriction, PredictsTheStickSlipLimitCycleOfTheIncline) {
  const sim::ScenarioCase c = incline("zeta_3");
  const AnalysisReport r = analyze_case(c);
  EXPECT_EQ(r.lin.op.regime, ContactRegime::kSticking);
  EXPECT_NEAR(r.lin.op.tangential_force, 10.0 * std::sin(kTilt), 1e-6);  // F = (0, 10): the anchor straight below
  EXPECT_NEAR(r.lin.op.friction_limit, 0.4 * 10.0 * std::cos(kTilt), 1e-6);
  EXPECT_TRUE(r.lin.force_loop_axis[0] && r.lin.force_loop_axis[1]);  // the surface carries the force back too
  EXPECT_NEAR(r.sampled.margin, 0.97e-3, 0.01e-3);
  EXPECT_FALSE(r.configured_stable);
  ASSERT_TRUE(r.stick_slip);

  // the simulation: the limit cycle's frequency (upward crossings of f_ext.x's mean over 1-2 s),
  // its amplitude, and the friction at mu F_n in each cycle (it slips)
  Recorder rec;
  sim::ClosedLoop loop(c);
  loop.add_observer(rec);
  loop.run();
  std::vector<double> x, times;
  double slip = 0.0;
  for (std::size_t k = 0; k < rec.t.size(); ++k) {
    if (rec.t[k] < 1.0 || rec.t[k] > 2.0) continue;
    x.push_back(rec.fx[k]);
    times.push_back(rec.t[k]);
    const double fn = std::sin(kTilt) * rec.fx[k] + std::cos(kTilt) * rec.fz[k];
    slip = std::max(slip, rec.friction[k] / (0.4 * fn));
  }
  double mean = 0.0;
  for (double v : x) mean += v / static_cast<double>(x.size());
  std::vector<double> up;
  for (std::size_t k = 1; k < x.size(); ++k)
    if (x[k - 1] < mean && x[k] >= mean) up.push_back(times[k]);
  ASSERT_GT(up.size(), 10u);
  const double measured = static_cast<double>(up.size() - 1) / (up.back() - up.front());
  const double peak_to_peak = *std::max_element(x.begin(), x.end()) - *std::min_element(x.begin(), x.end());
  std::printf("[ incline ] zeta_3: predicted %.2f Hz, simulated %.2f Hz, f_ext.x %.2f N p-p, |f_t| / mu F_n max %.4f\n",
              r.configured_frequency_hz, measured, peak_to_peak, slip);
  EXPECT_NEAR(measured, 22.4, 0.3);
  EXPECT_NEAR(r.configured_frequency_hz / measured - 1.0, 0.0, 0.05);  // +2.2 %
  EXPECT_GT(peak_to_peak, 2.5);
  EXPECT_NEAR(slip, 1.0, 1e-6);  // the friction reaches mu F_n: it slips
  EXPECT_TRUE(simulate_and_judge(c).unstable());

  // the frictionless model of the same case calls it stable, as the analysis used to
  const AnalysisReport frictionless = analyze_case(incline("zeta_3", {"environment.objects.incline.friction=0"}));
  EXPECT_EQ(frictionless.lin.op.regime, ContactRegime::kFrictionless);
  EXPECT_TRUE(frictionless.configured_stable);
  EXPECT_NEAR(frictionless.sampled.margin, 21.97e-3, 0.01e-3);
}

TEST(ContactFriction, TheStableCaseSticksStillAsPredicted) {
  const sim::ScenarioCase c = incline("zeta_6");
  const AnalysisReport r = analyze_case(c);
  EXPECT_EQ(r.lin.op.regime, ContactRegime::kSticking);
  EXPECT_TRUE(r.configured_stable);
  EXPECT_FALSE(r.stick_slip);
  EXPECT_NEAR(r.sampled.margin, 55.58e-3, 0.01e-3);
  Recorder rec;
  sim::ClosedLoop loop(c);
  loop.add_observer(rec);
  loop.run();
  // it holds the predicted 10 sin 15 N along the surface, still
  const double ft = std::cos(kTilt) * rec.fx.back() - std::sin(kTilt) * rec.fz.back();
  EXPECT_NEAR(std::abs(ft), 10.0 * std::sin(kTilt), 1e-3);
  EXPECT_FALSE(simulate_and_judge(c).unstable());
}

TEST(ContactFriction, AStabilitySwitchIsNotCalledInsideTheMargin) {
  // both layers at zeta = 4: the sticking loop is unstable from 3.03 ms to about 9 ms and stable
  // again at 10 ms (spectral radius 0.99912; the simulation decays x0.41 per second)
  const AnalysisReport r = analyze_case(incline(
      "zeta_3", {"controller.nodes.force_control.damping_ratio=4", "controller.nodes.admittance.damping_ratio=4"}));
  EXPECT_NEAR(r.sampled.margin, 3.03e-3, 0.01e-3);
  EXPECT_TRUE(r.configured_stable);
  EXPECT_NEAR(r.configured_spectral_radius, 0.99912, 1e-5);
  EXPECT_NE(report_text({r}).find("is stable again beyond the margin's first crossing at 3.03 ms (a stability switch: "
                                  "unstable over some dead times in between)"),
            std::string::npos);
}

// The Panda wiping task (graphs/tasks/panda_wiping.yaml, z_only) at rest after its circle: the
// sticking contact puts the first crossing at 24.51 ms (69.40 ms ignoring friction; the arm in joint space), unstable at
// 30-35 ms and stable again from 40 ms; 12 s runs show the stick-slip cycle at 35 ms and none at 50 ms.
TEST(ContactFriction, PandaWipingStickSlipsBetweenTheCrossings) {
  const std::string file = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/panda_wiping.yaml";
  auto panda = [&](double dead_time) {
    sim::ScenarioOptions o;
    o.cases = {"z_only"};
    o.sets = parse_set_arguments({"sensors.force.dead_time=" + std::to_string(dead_time), "duration=12"});
    return sim::load_scenario(file, o).front();
  };
  const sim::ScenarioCase at35 = panda(0.035), at50 = panda(0.05);
  const AnalysisReport r35 = analyze_case(at35), r50 = analyze_case(at50);
  EXPECT_EQ(r35.lin.op.regime, ContactRegime::kSticking);
  EXPECT_NEAR(r35.sampled.margin, 24.51e-3, 0.01e-3);
  ASSERT_TRUE(r35.stick_slip);
  EXPECT_TRUE(r50.configured_stable);
  auto late = [](const sim::ScenarioCase& c, double& frequency, double& slip) {
    Recorder rec;
    sim::ClosedLoop loop(c);
    loop.add_observer(rec);
    loop.run();
    std::vector<double> z, t;
    slip = 0.0;
    for (std::size_t k = 0; k < rec.t.size(); ++k) {
      if (rec.t[k] < 9.0) continue;
      z.push_back(rec.fz[k]);
      t.push_back(rec.t[k]);
      slip = std::max(slip, rec.friction[k] / (0.3 * rec.fz[k]));
    }
    double mean = 0.0;
    for (double v : z) mean += v / static_cast<double>(z.size());
    std::vector<double> up;
    for (std::size_t k = 1; k < z.size(); ++k)
      if (z[k - 1] < mean && z[k] >= mean) up.push_back(t[k]);
    frequency = up.size() > 1 ? static_cast<double>(up.size() - 1) / (up.back() - up.front()) : 0.0;
    return *std::max_element(z.begin(), z.end()) - *std::min_element(z.begin(), z.end());
  };
  double f35 = 0.0, slip35 = 0.0, f50 = 0.0, slip50 = 0.0;
  const double pp35 = late(at35, f35, slip35), pp50 = late(at50, f50, slip50);
  std::printf("[ panda wiping ] 35 ms: predicted %.2f Hz, simulated %.2f Hz, %.2f N p-p; 50 ms: %.3f N p-p\n",
              r35.configured_frequency_hz, f35, pp35, pp50);
  EXPECT_GT(pp35, 5.0);                                             // 8.28 N over 9-12 s
  EXPECT_NEAR(slip35, 1.0, 1e-6);                                   // it slips at mu F_n
  EXPECT_NEAR(r35.configured_frequency_hz / f35 - 1.0, 0.0, 0.05);  // 6.1 against 6.07 Hz
  EXPECT_LT(pp50, 0.5);                                             // 0.24 N: the 0.05 N sensor noise driving the loop
  EXPECT_LT(slip50, 0.99);
}

TEST(ContactFriction, SlidingSettlesWhereKineticFrictionHolds) {
  // mu = 0.2 < tan 15: the vertical press cannot stick at the first contact; the analysis takes
  // the point where the tool stops sliding, |f_t| = mu_k F_n
  const sim::ScenarioCase c = incline("zeta_6", {"environment.objects.incline.friction=0.2"});
  const AnalysisReport r = analyze_case(c);
  EXPECT_EQ(r.lin.op.regime, ContactRegime::kSliding);
  EXPECT_NEAR(r.lin.op.tangential_force, 10.0 * std::sin(kTilt), 1e-6);  // what sticking would need
  const AxisVector n = vec({std::sin(kTilt), std::cos(kTilt)});
  const AxisVector F = r.lin.op.contact_force;
  const double fn = n.dot(F);
  EXPECT_NEAR((F - fn * n).norm() / fn, 0.2, 1e-9);
  // the simulation slides 1.4 mm down the slope and stops there: (0.50142, -0.50058) m
  sim::ClosedLoop loop(c);
  loop.run();
  // (it re-sticks 10 um short: the anchor holds it once |f_trial| <= mu_k F_n while it slows)
  EXPECT_NEAR(loop.robot().x[0], 0.501408, 1e-6);
  EXPECT_NEAR(loop.robot().x[0], r.lin.op.tool_position[0], 1.5e-5);
  EXPECT_NEAR(loop.robot().x[1], r.lin.op.tool_position[1], 1.5e-5);
  EXPECT_NEAR((loop.true_force() - F).norm(), 0.0, 1e-3);
}

}  // namespace
}  // namespace mvdc::analysis
