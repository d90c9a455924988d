// graphs/tasks/curved.yaml with Bullet: the wiping task on the crest of a cylinder (R = 0.3 m, axis
// along y through (0.5, -0.8)), the normal turning under the tool by +-19.47 deg. The geometry the
// scenario's expect: lines cannot see: the tool stays on the cylinder (its depth along the radial
// normal), the contact force splits into F_n along the normal and mu F_n along the tangent, the
// normal force follows f_z / (cos theta + mu sin theta), and the arc reference beats the straight one.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "runner/runner.h"
#include "runner/trace_sink.h"
#include "scenario/scenario.h"
#include "tests/support/metrics.h"
#include "tests/support/scenario_run.h"

namespace mvdc::sim {
namespace {

const std::string kScenario = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/curved.yaml";
constexpr double kCx = 0.5, kCz = -0.8, kRadius = 0.3, kMu = 0.3;  // m, m, m, -

using test::CaseRun;
using test::number_text;

const std::map<std::string, CaseRun>& runs() {
  static const std::map<std::string, CaseRun> all = [] {
    std::map<std::string, CaseRun> out;
    for (const ScenarioCase& c : load_scenario(kScenario, ScenarioOptions{})) {
      test::run_loaded_case(c, out[c.name]);
    }
    return out;
  }();
  return all;
}

double metric(const CaseRun& run, const std::string& name) { return test::metric(run.metrics, name); }

// The contact at one trace row, in the cylinder's frame: theta from the vertical (+ toward +x),
// the depth R - |p - c| (m), F_n along the outward normal and f_t along the tangent (N).
struct Contact {
  double t, theta, depth, normal, tangential, fz;
};

std::vector<Contact> contacts(const TraceColumns& trace, double from, double to) {
  const auto t = trace.column("t"), x = trace.column("ee.x"), z = trace.column("ee.z");
  const auto fx = trace.column("f_ext.x"), fz = trace.column("f_ext.z");
  std::vector<Contact> out;
  for (std::size_t k = 1; k < t.size(); ++k) {
    if (t[k] < from - 1e-9 || t[k] > to + 1e-9) continue;
    // f_ext of row k is the force of the physics step that ended at t_k, computed from the state at
    // its start: the tool position of row k - 1 (one physics step per control period)
    const double dx = x[k - 1] - kCx, dz = z[k - 1] - kCz, rho = std::hypot(dx, dz);
    const double nx = dx / rho, nz = dz / rho;
    // the tangent along the motion (+x over the crest): (nz, -nx)
    out.push_back({t[k], std::atan2(dx, dz), kRadius - rho, fx[k] * nx + fz[k] * nz, fx[k] * nz - fz[k] * nx, fz[k]});
  }
  return out;
}

double max_abs_error(const TraceColumns& trace, double from, double to) {
  double worst = 0.0;
  for (const Contact& c : contacts(trace, from, to)) worst = std::max(worst, std::abs(c.fz - 10.0));
  return worst;
}

TEST(Curved, ToolStaysOnTheCylinderAlongItsNormal) {
  for (const auto& [name, run] : runs()) {
    SCOPED_TRACE(name);
    // from the start of the path to the end of the run: pressed 0.17-0.25 mm into the cylinder along
    // its radial normal (F_n / K = 9.6 .. 11.9 N / 50 000 N/m = 0.19 .. 0.24 mm, and the transients)
    double shallowest = 1.0, deepest = 0.0;
    for (const Contact& c : contacts(run.trace, 1.5, 6.0)) {
      shallowest = std::min(shallowest, c.depth);
      deepest = std::max(deepest, c.depth);
    }
    RecordProperty(name + "_depth_min_m", number_text(shallowest));
    RecordProperty(name + "_depth_max_m", number_text(deepest));
    EXPECT_GT(shallowest, 1.5e-4);  // measured 0.165 mm (arc), 0.182 mm (straight)
    EXPECT_LT(deepest, 3.0e-4);     // 0.249 mm, 0.271 mm
    EXPECT_EQ(metric(run, "contact_losses"), 0.0);
    // the path crosses the crest: the normal turns by asin(0.1 / 0.3) = 19.47 deg either way
    const auto along = contacts(run.trace, 1.5, 5.5);
    const auto [lo, hi] = std::minmax_element(along.begin(), along.end(),
                                              [](const Contact& a, const Contact& b) { return a.theta < b.theta; });
    EXPECT_NEAR(lo->theta * 180.0 / M_PI, -19.47, 0.1);
    EXPECT_NEAR(hi->theta * 180.0 / M_PI, 19.47, 0.1);
  }
}

TEST(Curved, FrictionIsMuTimesTheNormalForceAndTheNormalForceFollowsTheTilt) {
  const CaseRun& arc = runs().at("arc_reference");
  // sliding from t = 1.6 s to the end of the path: the friction is mu F_n against the motion, so its
  // component along the tangent of the motion (nz, -nx) is f_t = -mu F_n, and the world z of the
  // contact force is f_z = F_n (cos theta + mu sin theta)
  double worst_ratio = 0.0, worst_split = 0.0, largest = 0.0, smallest = 1e9;
  for (const Contact& c : contacts(arc.trace, 1.6, 5.5)) {
    worst_ratio = std::max(worst_ratio, std::abs(-c.tangential / (kMu * c.normal) - 1.0));
    worst_split = std::max(worst_split, std::abs(c.normal * (std::cos(c.theta) + kMu * std::sin(c.theta)) - c.fz));
    largest = std::max(largest, c.normal);
    smallest = std::min(smallest, c.normal);
  }
  RecordProperty("friction_ratio_error", number_text(worst_ratio));
  RecordProperty("normal_force_max_N", number_text(largest));
  RecordProperty("normal_force_min_N", number_text(smallest));
  // the regularised Coulomb law slides at exactly mu F_n along the closed-form normal: measured
  // 8.9e-16 and 3.6e-15 N
  EXPECT_LT(worst_ratio, 1e-12);
  EXPECT_LT(worst_split, 1e-12);
  // 10 N along z needs F_n = 10 / (cos theta + mu sin theta): 11.87 N at theta = -19.47 deg on the
  // way up, 9.59 N at +19.47 deg on the way down. Measured: 12.25 N at t = 1.613 s (the start's
  // transient, f_z above 10 N) and 9.528 N at t = 5.233 s (f_z 9.95 N)
  EXPECT_GT(largest, 11.87);
  EXPECT_LT(largest, 12.5);
  EXPECT_LT(smallest, 10.0 / (std::cos(19.47 * M_PI / 180) + kMu * std::sin(19.47 * M_PI / 180)));
  EXPECT_GT(smallest, 9.45);
}

TEST(Curved, TheArcReferenceHoldsTheForceBetterThanTheStraightOne) {
  const TraceColumns& arc = runs().at("arc_reference").trace;
  const TraceColumns& straight = runs().at("straight_reference").trace;
  // after the start (t = 1.7 s) to the end of the path: measured 0.125 N on the arc, 0.50 N straight
  const double a = max_abs_error(arc, 1.7, 5.5), s = max_abs_error(straight, 1.7, 5.5);
  RecordProperty("arc_max_error_N", number_text(a));
  RecordProperty("straight_max_error_N", number_text(s));
  EXPECT_LT(a, 0.15);
  EXPECT_GT(s, 3.0 * a);
  // the straight path's error grows toward the end, where the surface drops at 0.354 x 0.05 m/s:
  // 0.48-0.50 N over the last 0.1 s (the arc: at most 0.060 N)
  EXPECT_GT(max_abs_error(straight, 5.4, 5.5), 0.45);
  EXPECT_LT(max_abs_error(arc, 5.4, 5.5), 0.08);
  // both follow x alike: the path error is the impedance's lag behind the friction (x only)
  EXPECT_NEAR(metric(runs().at("arc_reference"), "path_error_rms"),
              metric(runs().at("straight_reference"), "path_error_rms"), 1e-4);
}

}  // namespace
}  // namespace mvdc::sim
