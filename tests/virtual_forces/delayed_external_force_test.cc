// `delayed_external_force` (paper eq 1: F_ext(t - T)): an exact shift by the dead time, the discrete
// first-order low-pass, the per-axis gain, and the dead-time check. Driven through the Controller;
// the value is read from GraphState::force_value (what the node integrated).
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

std::string graph_with(const std::string& force_keys) {
  return fmt::format(R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0, 0]
  admittance:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    virtual_forces:
      - type: delayed_external_force
{}
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
)",
                     force_keys);
}

// An input sequence with values of very different magnitudes and signs (so that any arithmetic on
// the samples, e.g. y + 1 * (u - y), would show up as a rounding difference).
std::vector<AxisVector> input_sequence(int n) {
  std::vector<AxisVector> in;
  for (int k = 0; k < n; ++k) {
    const double t = k * 0.001;
    in.push_back(vec({1e-3 * std::sin(37.0 * t) + (k % 7 == 0 ? 123.456 : 0.0), 10.0 * std::cos(5.0 * t) - 0.1 * k}));
  }
  return in;
}

struct ShiftCase {
  const char* name;
  const char* dead_time;
  int samples;
};

class DelayedExternalForceShift : public ::testing::TestWithParam<ShiftCase> {};

struct ShiftResult {
  int mismatches = 0;      // steps not bitwise equal to the input n steps earlier
  double worst_abs = 0.0;  // N
  double worst_ulps = 0.0;
  double largest_input = 0.0;
};

ShiftResult run_shift(const ShiftCase& c) {
  auto graph = graph_from(graph_with(fmt::format("        dead_time: {}", c.dead_time)));
  Controller controller(graph, 2);
  const RobotState robot = fake_robot(vec({0, 0}));
  controller.reset(robot);
  const auto in = input_sequence(300);
  ShiftResult r;
  for (int k = 0; k < static_cast<int>(in.size()); ++k) {
    controller.step(robot, test::sensors_with_force(in[static_cast<std::size_t>(k)]), 0.001);
    r.largest_input = std::max(r.largest_input, in[static_cast<std::size_t>(k)].cwiseAbs().maxCoeff());
    const AxisVector& f = test::force_value(controller, "admittance");
    const AxisVector expected = k >= c.samples ? in[static_cast<std::size_t>(k - c.samples)] : vec({0, 0});
    if (!test::bitwise_equal(f, expected)) {
      ++r.mismatches;
      for (int a = 0; a < 2; ++a) {
        const double ulp = std::abs(std::nextafter(expected[a], INFINITY) - expected[a]);
        r.worst_abs = std::max(r.worst_abs, std::abs(f[a] - expected[a]));
        r.worst_ulps = std::max(r.worst_ulps, std::abs(f[a] - expected[a]) / ulp);
      }
    }
  }
  return r;
}

// The timing: the force of step k is the sample of step k - n (0 before n samples have arrived), to
// within the rounding of the pass-through filter y + 1 * (u - y): a few eps of the largest sample.
TEST_P(DelayedExternalForceShift, ShiftsByTheDeadTime) {
  const ShiftResult r = run_shift(GetParam());
  EXPECT_LE(r.worst_abs, 4.0 * 2.220446049250313e-16 * r.largest_input);
}

// With no filter and gain 1 the delayed force must be the sample of step k - n bit for bit.
TEST_P(DelayedExternalForceShift, IsABitwiseExactShift) {
  const ShiftResult r = run_shift(GetParam());
  EXPECT_EQ(r.mismatches, 0) << "worst " << r.worst_ulps << " ulp";
}

INSTANTIATE_TEST_SUITE_P(DeadTimes, DelayedExternalForceShift,
                         ::testing::Values(ShiftCase{"none", "0", 0}, ShiftCase{"one_period", "0.001", 1},
                                           ShiftCase{"ten_ms", "0.01", 10}),
                         [](const ::testing::TestParamInfo<ShiftCase>& param_info) {
                           return std::string(param_info.param.name);
                         });

// First-order low-pass with step gain alpha = 1 - exp(-2 pi f_c dt): the response to a unit step
// from step 1 is y_k = 1 - (1 - alpha)^k after k steps (the recursion evaluated in closed form; bound
// 1e-14 absolute, rounding of k updates). That equals the continuous 1 - exp(-t/tau),
// tau = 1 / (2 pi f_c), at t = k dt (ZOH discretization: exact at the sample instants, bound 1e-12),
// and within alpha (the largest change over one period) of it anywhere in [(k - 1) dt, k dt].
TEST(DelayedExternalForce, LowPassMatchesTheDiscreteFirstOrderResponse) {
  const double fc = 20.0, dt = 0.001;
  auto graph = graph_from(graph_with("        cutoff_frequency: 20"));
  Controller controller(graph, 2);
  const RobotState robot = fake_robot(vec({0, 0}));
  controller.reset(robot);
  const double alpha = 1.0 - std::exp(-2.0 * M_PI * fc * dt);
  const double tau = 1.0 / (2.0 * M_PI * fc);
  for (int k = 1; k <= 200; ++k) {
    controller.step(robot, test::sensors_with_force(vec({1.0, -2.0})), dt);
    const AxisVector& y = test::force_value(controller, "admittance");
    const double discrete = 1.0 - std::pow(1.0 - alpha, k);
    EXPECT_NEAR(y[0], discrete, 1e-14) << "step " << k;
    EXPECT_NEAR(y[1], -2.0 * discrete, 2e-14) << "step " << k;
    const double t = k * dt;
    EXPECT_NEAR(y[0], 1.0 - std::exp(-t / tau), 1e-12) << "step " << k;
    for (double s : {t - dt, t - 0.5 * dt, t}) EXPECT_LE(std::abs(y[0] - (1.0 - std::exp(-s / tau))), alpha + 1e-15);
  }
}

// Dead time and filter together: the filter sees the delayed samples.
TEST(DelayedExternalForce, FilterActsOnTheDelayedSignal) {
  auto graph = graph_from(graph_with("        dead_time: 0.005\n        cutoff_frequency: 50"));
  Controller controller(graph, 2);
  const RobotState robot = fake_robot(vec({0, 0}));
  controller.reset(robot);
  const double alpha = 1.0 - std::exp(-2.0 * M_PI * 50.0 * 0.001);
  for (int k = 0; k < 60; ++k) {
    controller.step(robot, test::sensors_with_force(vec({4.0, 0.0})), 0.001);
    const double expected = k < 5 ? 0.0 : 4.0 * (1.0 - std::pow(1.0 - alpha, k - 4));
    EXPECT_NEAR(test::force_value(controller, "admittance")[0], expected, 1e-13) << "step " << k;
  }
}

// The gain multiplies each axis (0 deselects an axis); powers of two keep it exact.
TEST(DelayedExternalForce, GainPerAxis) {
  auto graph = graph_from(graph_with("        gain: [2, -0.5]"));
  Controller controller(graph, 2);
  const RobotState robot = fake_robot(vec({0, 0}));
  controller.reset(robot);
  controller.step(robot, test::sensors_with_force(vec({3.25, 7.0})), 0.001);
  EXPECT_EQ(test::force_value(controller, "admittance")[0], 6.5);
  EXPECT_EQ(test::force_value(controller, "admittance")[1], -3.5);

  auto deselected = graph_from(graph_with("        gain: [0, 1]"));
  Controller c2(deselected, 2);
  c2.reset(robot);
  c2.step(robot, test::sensors_with_force(vec({3.25, 7.0})), 0.001);
  EXPECT_EQ(test::force_value(c2, "admittance")[0], 0.0);
  EXPECT_EQ(test::force_value(c2, "admittance")[1], 7.0);
}

TEST(DelayedExternalForce, DeadTimeNotAMultipleOfThePeriodIsRejected) {
  try {
    graph_from(graph_with("        dead_time: 0.0015"));
    FAIL() << "expected a ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(e.what(),
                 "<test>:14:20: error: nodes.admittance.virtual_forces[0].dead_time: 0.0015 s is not a multiple of "
                 "the control period 0.001 s");
  }
}

// The ring buffer state has n + 1 slots per axis plus the filter and the index.
TEST(DelayedExternalForce, StateSizeFollowsTheDeadTime) {
  auto graph = graph_from(graph_with("        dead_time: 0.01"));
  const GraphNode& node = graph->nodes()[static_cast<std::size_t>(test::node_index(*graph, "admittance"))];
  ASSERT_EQ(node.forces.size(), 1u);
  EXPECT_EQ(node.forces[0].state_size, static_cast<std::size_t>(11 * 2 + 2 + 1));
}

}  // namespace
}  // namespace mvdc
