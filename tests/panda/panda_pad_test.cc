// graphs/tasks/panda_pad.yaml on the simulated Panda-like arm: a 3 cm pad pressed 10 N onto a
// workpiece tilted by 3 deg. The pad's contact moment really turns the arm: in the steady press the
// impedance's orientation hold balances it (M_x = K_o * turn, the turn about the world x axis), and
// with the soft hold the turn is the closed form of two rotational springs, the hold K_o against
// the pad's tilt stiffness K_c = K r^2 / 4 (docs/simulator.md): turn = theta K_c / (K_o + K_c).
#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/scenario_run.h"

namespace mvdc::sim {
namespace {

const std::string kScenario = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/panda_pad.yaml";
constexpr double kSlope = 3.0 * M_PI / 180.0;                // rad, the workpiece's tilt about x
constexpr double kPadStiffness = 1.0e4 * 0.03 * 0.03 / 4.0;  // N*m/rad: K r^2 / 4, K = 10^4 N/m, r = 3 cm
constexpr double kFrom = 2.5;                                // s: the steady press, to the end (3 s)

// each case run once, in memory
const TraceColumns& trace(const std::string& name) {
  static std::map<std::string, test::CaseRun> runs;
  auto it = runs.find(name);
  if (it == runs.end()) it = runs.emplace(name, test::run_scenario_case(kScenario, name)).first;
  return it->second.trace;
}

struct Steady {
  double turn = 0.0;    // rad: the tool axis turned about the world x axis from its level start
  double moment = 0.0;  // N*m: f_ext.rx, the contact moment about the tool point
};

Steady steady(const std::string& name) {
  const TraceColumns& columns = trace(name);
  const auto t = columns.column("t"), w = columns.column("orientation.w"), x = columns.column("orientation.x"),
             y = columns.column("orientation.y"), z = columns.column("orientation.z"), rx = columns.column("f_ext.rx");
  Steady s;
  int n = 0;
  for (std::size_t k = 0; k < t.size(); ++k) {
    if (t[k] < kFrom) continue;
    s.turn += std::asin(2.0 * (y[k] * z[k] - w[k] * x[k]));  // the tool axis's world y component
    s.moment += rx[k];
    ++n;
  }
  EXPECT_GT(n, 400) << name;
  s.turn /= n;
  s.moment /= n;
  return s;
}

TEST(PandaPad, TheOrientationHoldBalancesThePadsMoment) {
  for (const auto& [name, hold] : {std::pair<std::string, double>{"held", 60.0}, {"compliant", 2.0}}) {
    const Steady s = steady(name);
    std::printf("%s: turn %.4f deg, contact moment %.5f N*m, K_o * turn %.5f N*m\n", name.c_str(),
                s.turn * 180.0 / M_PI, s.moment, hold * s.turn);
    EXPECT_GT(s.turn, 0.0) << name;  // towards the slope
    // measured: held 0.0989 against 0.0990 (0.1 %), compliant 0.0563 against 0.0547 (3 %: the
    // null-space posture term and the joint friction hold a little too)
    EXPECT_NEAR(s.moment, hold * s.turn, 0.05 * s.moment) << name;
  }
}

TEST(PandaPad, ASoftHoldLetsThePadTurnAsTwoRotationalSpringsPredict) {
  const Steady s = steady("compliant");
  const double predicted = kSlope * kPadStiffness / (2.0 + kPadStiffness);  // rad: 1.588 deg
  // measured 1.566 deg (1.4 % short: the same posture and friction)
  EXPECT_NEAR(s.turn, predicted, 0.04 * predicted);
  // the stiff hold keeps the pad nearly level, riding on its uphill rim
  EXPECT_LT(steady("held").turn, 0.1 * kSlope);
}

}  // namespace
}  // namespace mvdc::sim
