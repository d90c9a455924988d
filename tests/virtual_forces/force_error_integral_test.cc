// `force_error_integral` (paper eq 3 and sec IV-A): F = integral k_i (F_sensed - F_d) dt, switched on
// when the contact force first rises above enable_above, reset to 0 and switched off when it falls
// below disable_below. Driven through the Controller on a scripted force profile; checked through
// the observables "node.force_error_integral.integral.z" / ".active.z" and the node's force value.
#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::vec;

constexpr double kDt = 0.001;

std::string graph_with(const std::string& force_keys) {
  return fmt::format(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0, 0]
  force_control:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    virtual_forces:
      - type: force_error_integral
{}
  impedance:
    type: impedance
    reference: force_control
    stiffness: 5000
)",
                     force_keys);
}

const std::string kPaperKeys =
    "        gain: [3, 20]\n        desired_force: [0, 10]\n        enable_above: 1\n        disable_below: 0.5";

// F_z: ramp 0 -> 15 N over 100 steps, hold 15 N for 200 steps, drop to 0.2 N (contact loss) for
// 50 steps, 0.8 N (between the thresholds) for 50 steps, then 5 N for 100 steps. F_x = 0.
std::vector<double> scripted_profile() {
  std::vector<double> f;
  for (int k = 1; k <= 100; ++k) f.push_back(0.15 * k);
  for (int k = 0; k < 200; ++k) f.push_back(15.0);
  for (int k = 0; k < 50; ++k) f.push_back(0.2);
  for (int k = 0; k < 50; ++k) f.push_back(0.8);
  for (int k = 0; k < 100; ++k) f.push_back(5.0);
  return f;
}

struct Trace {
  std::vector<double> integral, active, force, integral_x, active_x;
};

Trace run(const std::string& keys, const std::vector<double>& fz, double fx = 0.0) {
  Controller controller(graph_from(graph_with(keys)), 2);
  const RobotState robot = fake_robot(vec({0, 0}));
  controller.reset(robot);
  Trace t;
  for (double f : fz) {
    const ControlOutput& out = controller.step(robot, test::sensors_with_force(vec({fx, f})), kDt);
    EXPECT_TRUE(out.ok());
    t.integral.push_back(test::observable(controller, "force_control.force_error_integral.integral.z"));
    t.active.push_back(test::observable(controller, "force_control.force_error_integral.active.z"));
    t.integral_x.push_back(test::observable(controller, "force_control.force_error_integral.integral.x"));
    t.active_x.push_back(test::observable(controller, "force_control.force_error_integral.active.x"));
    t.force.push_back(test::force_value(controller, "force_control")[1]);
  }
  return t;
}

TEST(ForceErrorIntegral, ObservableNames) {
  auto graph = graph_from(graph_with(kPaperKeys));
  const std::vector<std::string> expected = {
      "force_control.force_error_integral.integral.x", "force_control.force_error_integral.integral.z",
      "force_control.force_error_integral.active.x",   "force_control.force_error_integral.active.z",
      "force_control.force_error_integral.desired.x",  "force_control.force_error_integral.desired.z"};
  EXPECT_EQ(graph->observable_names(), expected);
}

TEST(ForceErrorIntegral, ScriptedContactProfile) {
  const std::vector<double> fz = scripted_profile();
  const Trace t = run(kPaperKeys, fz);
  // first step above 1 N: 0.15 * 7 = 1.05 N at index 6
  const std::size_t on = 6;
  for (std::size_t k = 0; k < on; ++k) {
    EXPECT_EQ(t.active[k], 0.0) << "off before enable, step " << k;
    EXPECT_EQ(t.integral[k], 0.0) << "step " << k;
  }
  // on: the integral is the sum of k_i (F - F_d) dt over the active steps, in the same order (bitwise)
  double sum = 0.0;
  for (std::size_t k = on; k < 300; ++k) {
    sum += 20.0 * (fz[k] - 10.0) * kDt;
    EXPECT_EQ(t.active[k], 1.0) << "step " << k;
    EXPECT_EQ(t.integral[k], sum) << "step " << k;
    EXPECT_EQ(t.force[k], t.integral[k]) << "the node is driven by the integral, step " << k;
  }
  // closed form at the end of the hold: ramp part sum_{j=7}^{100} 20 (0.15 j - 10) dt + 200 * 20 * 5 dt
  double ramp = 0.0;
  for (int j = 7; j <= 100; ++j) ramp += 20.0 * (0.15 * j - 10.0) * kDt;
  EXPECT_NEAR(t.integral[299], ramp + 200.0 * 20.0 * 5.0 * kDt, 1e-12);
  EXPECT_NEAR(t.integral[299], 20.0 * kDt * (0.15 * (5050 - 21) - 10.0 * 94) + 20.0, 1e-12);  // = 16.287
  // contact loss at step 300 (0.2 N < 0.5 N): reset to 0 and off at once
  for (std::size_t k = 300; k < 350; ++k) {
    EXPECT_EQ(t.active[k], 0.0) << "step " << k;
    EXPECT_EQ(t.integral[k], 0.0) << "step " << k;
    EXPECT_EQ(t.force[k], 0.0) << "step " << k;
  }
  // 0.8 N lies between disable_below and enable_above: stays off (hysteresis)
  for (std::size_t k = 350; k < 400; ++k) EXPECT_EQ(t.active[k], 0.0) << "step " << k;
  // back in contact at 5 N: on again from zero
  double again = 0.0;
  for (std::size_t k = 400; k < 500; ++k) {
    again += 20.0 * (5.0 - 10.0) * kDt;
    EXPECT_EQ(t.active[k], 1.0);
    EXPECT_EQ(t.integral[k], again);
  }
  EXPECT_NEAR(t.integral[499], -10.0, 1e-12);  // 100 steps of 20 * (-5) * 1 ms
  // x: F_d,x = 0 and F_x = 0 never exceeds enable_above
  for (std::size_t k = 0; k < fz.size(); ++k) {
    EXPECT_EQ(t.active_x[k], 0.0);
    EXPECT_EQ(t.integral_x[k], 0.0);
  }
}

// reenable_after: 0.005 s debounces the switch-on after a contact loss: 5 ms above enable_above
// and then one more period. The first contact switches on at once; after the loss a 4 ms touch of
// 15 N (a bounce) does not re-arm the integral, a held contact re-arms it at its 6th period.
TEST(ForceErrorIntegral, ReenableAfterDebouncesTheSwitchOnAfterAContactLoss) {
  std::vector<double> fz;
  for (int k = 0; k < 100; ++k) fz.push_back(15.0);  // steps 0..99: on from step 0
  for (int k = 0; k < 20; ++k) fz.push_back(0.0);    // 100..119: contact loss at 100
  for (int k = 0; k < 4; ++k) fz.push_back(15.0);    // 120..123: a 4 ms bounce
  for (int k = 0; k < 20; ++k) fz.push_back(0.0);    // 124..143
  for (int k = 0; k < 50; ++k) fz.push_back(15.0);   // 144..193: contact again
  const Trace t = run(kPaperKeys + "\n        reenable_after: 0.005", fz);
  const Trace at_once = run(kPaperKeys, fz);
  EXPECT_EQ(t.active[0], 1.0);  // no debounce before the first loss
  EXPECT_EQ(t.active[99], 1.0);
  EXPECT_EQ(t.active[100], 0.0);
  for (std::size_t k = 120; k < 124; ++k) {
    EXPECT_EQ(t.active[k], 0.0) << "the bounce does not re-arm it, step " << k;
    EXPECT_EQ(at_once.active[k], 1.0) << "without reenable_after it does, step " << k;
  }
  for (std::size_t k = 144; k < 149; ++k) EXPECT_EQ(t.active[k], 0.0) << "step " << k;
  double sum = 0.0;
  for (std::size_t k = 149; k < fz.size(); ++k) {
    sum += 20.0 * (15.0 - 10.0) * kDt;
    EXPECT_EQ(t.active[k], 1.0) << "step " << k;
    EXPECT_EQ(t.integral[k], sum) << "integrating from 0 again, step " << k;
  }
  // without the key the switch-ons are those of before: bitwise the same trace as reenable_after: 0
  const Trace zero = run(kPaperKeys + "\n        reenable_after: 0", fz);
  EXPECT_EQ(zero.integral, at_once.integral);
  EXPECT_EQ(zero.active, at_once.active);
}

TEST(ForceErrorIntegral, ResetOnContactLossFalseKeepsIntegrating) {
  const std::vector<double> fz = scripted_profile();
  const Trace t = run(kPaperKeys + "\n        reset_on_contact_loss: false", fz);
  double sum = 0.0;
  for (std::size_t k = 6; k < fz.size(); ++k) {
    sum += 20.0 * (fz[k] - 10.0) * kDt;
    EXPECT_EQ(t.active[k], 1.0) << "step " << k;
    EXPECT_EQ(t.integral[k], sum) << "step " << k;
  }
  // after the loss the integral runs away at k_i (0.2 - 10) = -196 N/s: the paper's acceleration
  EXPECT_LT(t.integral[349], t.integral[299] - 9.0);
}

TEST(ForceErrorIntegral, ClampBoundsTheIntegral) {
  std::vector<double> fz(100, 15.0);  // +0.1 N per step
  fz.insert(fz.end(), 100, 0.2);      // would be -0.196 per step without the reset
  const Trace t = run(kPaperKeys + "\n        clamp: [1, 0.35]\n        reset_on_contact_loss: false", fz);
  EXPECT_NEAR(t.integral[0], 0.1, 1e-15);
  EXPECT_NEAR(t.integral[2], 0.3, 1e-15);
  for (std::size_t k = 3; k < 100; ++k) EXPECT_EQ(t.integral[k], 0.35) << "step " << k;
  EXPECT_NEAR(t.integral[100], 0.35 - 0.196, 1e-15);
  for (std::size_t k = 104; k < 200; ++k) EXPECT_EQ(t.integral[k], -0.35) << "step " << k;
}

// F_d,z < 0: the contact measure is -F_z (sign of F_d), so the axis switches on when F_z < -1 N and
// off when F_z > -0.5 N; the integral is still k_i (F - F_d).
TEST(ForceErrorIntegral, NegativeDesiredForceUsesItsSign) {
  std::vector<double> fz = scripted_profile();
  for (double& f : fz) f = -f;
  const Trace t = run("        gain: [3, 20]\n        desired_force: [0, -10]", fz);
  for (std::size_t k = 0; k < 6; ++k) EXPECT_EQ(t.active[k], 0.0);
  double sum = 0.0;
  for (std::size_t k = 6; k < 300; ++k) {
    sum += 20.0 * (fz[k] - (-10.0)) * kDt;
    EXPECT_EQ(t.active[k], 1.0);
    EXPECT_EQ(t.integral[k], sum);
  }
  EXPECT_NEAR(t.integral[299], -16.287, 1e-12);  // the mirror image of the positive case
  for (std::size_t k = 300; k < 400; ++k) {
    EXPECT_EQ(t.active[k], 0.0);
    EXPECT_EQ(t.integral[k], 0.0);
  }
  // a positive force never switches a negative-desired axis on
  const Trace pushed = run("        gain: [3, 20]\n        desired_force: [0, -10]", std::vector<double>(50, 15.0));
  for (double a : pushed.active) EXPECT_EQ(a, 0.0);
}

TEST(ForceErrorIntegral, ResetClearsTheState) {
  Controller controller(graph_from(graph_with(kPaperKeys)), 2);
  const RobotState robot = fake_robot(vec({0, 0}));
  controller.reset(robot);
  for (int k = 0; k < 20; ++k) controller.step(robot, test::sensors_with_force(vec({0, 12})), kDt);
  EXPECT_EQ(test::observable(controller, "force_control.force_error_integral.active.z"), 1.0);
  EXPECT_NE(test::observable(controller, "force_control.force_error_integral.integral.z"), 0.0);
  controller.reset(robot);
  EXPECT_EQ(test::observable(controller, "force_control.force_error_integral.active.z"), 0.0);
  EXPECT_EQ(test::observable(controller, "force_control.force_error_integral.integral.z"), 0.0);
}

TEST(ForceErrorIntegral, DisableBelowAboveEnableAboveIsRejected) {
  try {
    graph_from(
        graph_with("        gain: 1\n        desired_force: 10\n        enable_above: 1\n        disable_below: 2"));
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "<test>:16:24: error: nodes.force_control.virtual_forces[0].disable_below: must not exceed "
                 "enable_above (the switch needs hysteresis or none)");
  }
  // equal thresholds are allowed (no hysteresis)
  EXPECT_NO_THROW(graph_from(
      graph_with("        gain: 1\n        desired_force: 10\n        enable_above: 1\n        disable_below: 1")));
}

}  // namespace
}  // namespace mvdc
