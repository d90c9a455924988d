// graphs/tasks/panda_wiping.yaml on the simulated Panda-like arm: a circle of 5 cm diameter drawn on
// a horizontal workpiece (mu = 0.3) while pressing 10 N. The geometry the scenario's expect: lines
// cannot see: the reference is the 60-gon whose chords dip at most r (1 - cos 3 deg) = 34.3 um
// inside the circle, the tool draws the circle within half a millimetre radially (z_only) although
// it trails the reference along it, the friction is mu F_n while sliding, and the admittance on
// x and y (all_axes) shrinks the circle and leaves the tool stuck short of the end.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/scenario_run.h"

namespace mvdc::sim {
namespace {

const std::string kScenario = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/panda_wiping.yaml";
constexpr double kCx = 0.281891, kCy = 0.0, kR = 0.025, kMu = 0.3;  // m, m, m, -
constexpr double kLapStart = 2.0, kLapEnd = 5.0;                    // s

using test::number_text;

// every case of the scenario, run once for all the tests
const std::map<std::string, TraceColumns>& traces() {
  static const std::map<std::string, TraceColumns> all = [] {
    std::map<std::string, TraceColumns> out;
    for (const ScenarioCase& c : load_scenario(kScenario, ScenarioOptions{})) {
      test::CaseRun run;
      test::run_loaded_case(c, run);
      out[c.name] = std::move(run.trace);
    }
    return out;
  }();
  return all;
}

// min and max over the lap of |(x, y) - c| - r, m, for the columns PREFIX.x, PREFIX.y
std::pair<double, double> radial_range(const TraceColumns& trace, const std::string& prefix) {
  const auto t = trace.column("t"), x = trace.column(prefix + ".x"), y = trace.column(prefix + ".y");
  double lo = 1.0, hi = -1.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] <= kLapStart + 1e-9 || t[k] > kLapEnd + 1e-9) continue;
    const double d = std::hypot(x[k] - kCx, y[k] - kCy) - kR;
    lo = std::min(lo, d);
    hi = std::max(hi, d);
  }
  return {lo, hi};
}

TEST(PandaWiping, TheReferenceIsTheSixtyGonWithinItsClosedFormDeviation) {
  const auto [lo, hi] = radial_range(traces().at("z_only"), "target");
  const double sag = kR * (1.0 - std::cos(M_PI / 60.0));  // 34.26 um, mid-chord
  RecordProperty("reference_radial_min_m", number_text(lo));
  // the chords' midpoints reach the sag (a sample within 0.2 um of the midpoint: 1 ms of a 50 ms
  // chord), the waypoints sit on the circle to their 1 um rounding
  EXPECT_NEAR(lo, -sag, 1e-6);
  EXPECT_LT(hi, 1e-6);
  EXPECT_GT(hi, -1e-6);
}

TEST(PandaWiping, TheToolDrawsTheCircleAndSlidesAtMuTimesTheNormalForce) {
  const TraceColumns& trace = traces().at("z_only");
  // radially within half a millimetre of the circle (measured -0.158 .. +0.473 mm), although it
  // trails the reference by path_error_rms = 2.10 mm along it (the friction on the impedance)
  const auto [lo, hi] = radial_range(trace, "ee");
  RecordProperty("tool_radial_min_m", number_text(lo));
  RecordProperty("tool_radial_max_m", number_text(hi));
  EXPECT_GT(lo, -0.0005);
  EXPECT_LT(hi, 0.0005);
  // in contact and sliding over the lap (after the first and before the last 0.1 s): the friction
  // lies in the plane and is mu f_z, f_z being the normal force of a horizontal face
  const auto t = trace.column("t"), fz = trace.column("f_ext.z");
  const auto fx = trace.column("f_friction.x"), fy = trace.column("f_friction.y"), fzf = trace.column("f_friction.z");
  const auto contact = trace.column("contact");
  ASSERT_FALSE(fx.empty());
  double worst = 0.0, out_of_plane = 0.0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] >= 1.0) {
      EXPECT_EQ(contact[k], 1.0) << "t = " << t[k];
    }
    if (t[k] < kLapStart + 0.1 || t[k] > kLapEnd - 0.1) continue;
    worst = std::max(worst, std::abs(std::hypot(fx[k], fy[k]) / (kMu * fz[k]) - 1.0));
    out_of_plane = std::max(out_of_plane, std::abs(fzf[k]));
  }
  RecordProperty("friction_ratio_error", number_text(worst));
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(out_of_plane, 0.0);
}

TEST(PandaWiping, TheAdmittanceOnXAndYShrinksTheCircleAndSticksShortOfTheEnd) {
  const auto [lo_z, hi_z] = radial_range(traces().at("z_only"), "ee");
  const auto [lo_all, hi_all] = radial_range(traces().at("all_axes"), "ee");
  RecordProperty("all_axes_radial_min_m", number_text(lo_all));
  // all_axes draws inside the circle (-3.62 .. -0.09 mm): the admittance gives way to the friction,
  // which points back along the path, and the tool cuts the corner
  EXPECT_LT(lo_all, -0.003);
  EXPECT_LT(hi_all, 0.0);
  EXPECT_LT(lo_all, 5.0 * lo_z);
  // 1 s after the path stops at c + (r, 0) the tool is stuck where the friction holds it: 0.87 mm
  // from the end (z_only), 6.04 mm (all_axes)
  const auto end_error = [](const TraceColumns& trace) {
    const auto x = trace.column("ee.x"), y = trace.column("ee.y");
    return std::hypot(x.back() - (kCx + kR), y.back() - kCy);
  };
  const double z_only = end_error(traces().at("z_only")), all_axes = end_error(traces().at("all_axes"));
  RecordProperty("z_only_end_error_m", number_text(z_only));
  RecordProperty("all_axes_end_error_m", number_text(all_axes));
  EXPECT_LT(z_only, 0.0012);
  EXPECT_GT(all_axes, 0.005);
}

}  // namespace
}  // namespace mvdc::sim
