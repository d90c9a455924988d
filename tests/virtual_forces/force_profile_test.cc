// Force profiles of `force_error_integral` (docs/tasks.md, "Force profiles"): the desired force
// constant, ramped from the sensed force at switch-on, or scheduled piecewise linearly in time;
// the observable "desired.AXIS"; the inputs `desired_force` and `gain` (read/write round trip,
// at once and ramped through Controller::set_input); a profile through 0; the new keys' errors.
//
// The control period is 2^-10 s, so that the profile's clock (periods * period) and the chosen
// interpolation points are exact binary fractions: the values are compared exactly.
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/graph_printer.h"
#include "tests/support/controller_fixtures.h"
#include "virtual_forces/force_error_integral.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::vec;

constexpr double kPeriod = 1.0 / 1024.0;  // s
const char* const kDesired = "force_control.force_error_integral.desired.z";
const char* const kIntegral = "force_control.force_error_integral.integral.z";
const char* const kActive = "force_control.force_error_integral.active.z";

std::string graph_with(const std::string& force_keys) {
  return fmt::format(R"(
axes: [x, z]
control_period: 0.0009765625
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

// `steps` periods with the sensed force F_z = fz(k); the observables after each.
struct Steps {
  std::vector<double> desired, integral, active;
};

template <typename F>
Steps steps(Controller& controller, int steps, F fz) {
  const RobotState robot = fake_robot(vec({0, 0}));
  Steps r;
  for (int k = 0; k < steps; ++k) {
    EXPECT_TRUE(controller.step(robot, test::sensors_with_force(vec({0, fz(k)})), kPeriod).ok());
    r.desired.push_back(test::observable(controller, kDesired));
    r.integral.push_back(test::observable(controller, kIntegral));
    r.active.push_back(test::observable(controller, kActive));
  }
  return r;
}

Controller make(const std::string& keys) {
  Controller c(graph_from(graph_with(keys)), 2);
  c.reset(fake_robot(vec({0, 0})));
  return c;
}

// The force's own view of an input, as Controller::set_input reads it.
std::vector<double> read_input(const Controller& c, int index) {
  const GraphNode& node = c.graph().nodes()[static_cast<std::size_t>(test::node_index(c.graph(), "force_control"))];
  const GraphForce& force = node.forces[0];
  std::vector<double> out(2);
  force.impl->read_input(index, {c.state().pool.data() + force.state_offset, force.state_size}, out);
  return out;
}

// the integral as the force sums it: k (F - F_d) dt over the active periods, in order
double integral_of(const Steps& r, int last, double k, double sensed) {
  double sum = 0.0;
  for (int i = 0; i <= last; ++i) {
    if (r.active[static_cast<std::size_t>(i)] != 0.0)
      sum += k * (sensed - r.desired[static_cast<std::size_t>(i)]) * kPeriod;
  }
  return sum;
}

TEST(ForceProfile, ObservablesIncludeTheDesiredForce) {
  auto graph = graph_from(graph_with("        gain: [0, 20]\n        desired_force: [0, 10]"));
  const std::vector<std::string> expected = {
      "force_control.force_error_integral.integral.x", "force_control.force_error_integral.integral.z",
      "force_control.force_error_integral.active.x",   "force_control.force_error_integral.active.z",
      "force_control.force_error_integral.desired.x",  "force_control.force_error_integral.desired.z"};
  EXPECT_EQ(graph->observable_names(), expected);
}

TEST(ForceProfile, ConstantIsDesiredForceFromReset) {
  Controller c = make("        gain: [0, 20]\n        desired_force: [0, 10]");
  EXPECT_EQ(test::observable(c, kDesired), 10.0) << "after reset, before any step";
  const Steps r = steps(c, 100, [](int k) { return k < 50 ? 0.0 : 12.0; });
  for (double d : r.desired) EXPECT_EQ(d, 10.0);
  EXPECT_EQ(r.integral.back(), integral_of(r, 99, 20.0, 12.0));
}

// rows at 0.25 s (2 N), 0.5 s (10 N), 1 s (20 N): the first held before 0.25 s, the last after 1 s
const std::string kSchedule =
    "        gain: [0, 20]\n        desired_force: [0, 20]\n"
    "        desired_force_schedule: [[0.25, 0, 2], [0.5, 0, 10], [1.0, 0, 20]]";

TEST(ForceProfile, ScheduleInterpolatesAndHolds) {
  Controller c = make(kSchedule);
  EXPECT_EQ(test::observable(c, kDesired), 2.0);
  const Steps r = steps(c, 1500, [](int) { return 12.0; });
  // step k acts at t = k * period
  auto at = [&](double t) { return r.desired[static_cast<std::size_t>(t * 1024)]; };
  EXPECT_EQ(at(0.0), 2.0);
  EXPECT_EQ(at(0.125), 2.0);
  EXPECT_EQ(at(0.25), 2.0);
  EXPECT_EQ(at(0.3125), 4.0);  // a quarter of the way from 2 to 10
  EXPECT_EQ(at(0.375), 6.0);
  EXPECT_EQ(at(0.5), 10.0);
  EXPECT_EQ(at(0.75), 15.0);
  EXPECT_EQ(at(1.0), 20.0);
  EXPECT_EQ(at(1.4), 20.0);
  EXPECT_EQ(r.desired[1499], 20.0);
  EXPECT_EQ(test::observable(c, "force_control.force_error_integral.desired.x"), 0.0);
  // the integral uses the scheduled value of each period
  EXPECT_EQ(r.integral.back(), integral_of(r, 1499, 20.0, 12.0));
}

TEST(ForceProfile, RampStartsAtTheSensedForceAtSwitchOn) {
  // 0.25 s = 256 periods; in contact from step 10 at 3 N
  Controller c = make("        gain: [0, 20]\n        desired_force: [0, 20]\n        desired_force_ramp: 0.25");
  const Steps r = steps(c, 600, [](int k) { return k < 10 ? 0.0 : 3.0; });
  for (int k = 0; k < 10; ++k) {
    EXPECT_EQ(r.active[static_cast<std::size_t>(k)], 0.0);
    EXPECT_EQ(r.desired[static_cast<std::size_t>(k)], 20.0) << "off: the value the ramp goes to";
  }
  EXPECT_EQ(r.active[10], 1.0);
  EXPECT_EQ(r.desired[10], 3.0) << "switch-on: the sensed force";
  EXPECT_EQ(r.integral[10], 0.0) << "no force error at switch-on";
  EXPECT_EQ(r.desired[10 + 64], 3.0 + 0.25 * 17.0);
  EXPECT_EQ(r.desired[10 + 128], 11.5);
  EXPECT_EQ(r.desired[10 + 255], 3.0 + 255.0 / 256.0 * 17.0);
  EXPECT_EQ(r.desired[10 + 256], 20.0);
  EXPECT_EQ(r.desired[599], 20.0);
  EXPECT_EQ(r.integral.back(), integral_of(r, 599, 20.0, 3.0));
}

TEST(ForceProfile, RampRestartsAfterContactLoss) {
  Controller c = make("        gain: [0, 20]\n        desired_force: [0, 20]\n        desired_force_ramp: 0.25");
  const Steps r = steps(c, 400, [](int k) { return k < 100 ? 3.0 : (k < 200 ? 0.2 : 5.0); });
  EXPECT_EQ(r.desired[99], 3.0 + 99.0 / 256.0 * 17.0);
  EXPECT_EQ(r.active[100], 0.0) << "contact loss";
  EXPECT_EQ(r.integral[100], 0.0);
  EXPECT_EQ(r.desired[150], 20.0);
  EXPECT_EQ(r.desired[200], 5.0) << "the new switch-on's sensed force";
  EXPECT_EQ(r.desired[200 + 128], 12.5);
}

TEST(ForceProfile, DesiredForceInputReplacesTheProfile) {
  Controller c = make(kSchedule);
  const InputId id = c.input_id("force_control.force_error_integral.desired_force");
  const Steps before = steps(c, 384, [](int) { return 12.0; });  // t = 0 .. 0.375 - period
  // the value read for the coming period (t = 0.375 s): the schedule's 6 N
  EXPECT_EQ(read_input(c, 0), (std::vector<double>{0.0, 6.0}));
  const std::vector<double> seven = {0.0, 7.0};
  ASSERT_TRUE(c.set_input(id, seven));
  const Steps after = steps(c, 1000, [](int) { return 12.0; });
  for (double d : after.desired) EXPECT_EQ(d, 7.0) << "held past every row of the schedule";
  EXPECT_EQ(read_input(c, 0), seven) << "read back";
  // reset: the YAML profile again
  c.reset(fake_robot(vec({0, 0})));
  EXPECT_EQ(test::observable(c, kDesired), 2.0);
  EXPECT_EQ(read_input(c, 0), (std::vector<double>{0.0, 2.0}));
}

TEST(ForceProfile, DesiredForceInputRampsFromTheProfileValue) {
  Controller c = make("        gain: [0, 20]\n        desired_force: [0, 10]");
  const InputId id = c.input_id("force_control.force_error_integral.desired_force");
  steps(c, 20, [](int) { return 12.0; });
  const std::vector<double> target = {0.0, 7.0};
  ASSERT_TRUE(c.set_input(id, target, 0.25));  // 256 periods
  const Steps r = steps(c, 300, [](int) { return 12.0; });
  EXPECT_EQ(r.desired[0], 10.0 - 3.0 / 256.0);
  EXPECT_EQ(r.desired[127], 8.5);
  EXPECT_EQ(r.desired[255], 7.0);
  EXPECT_EQ(r.desired[299], 7.0);
  const std::vector<double> bad_size = {7.0};
  EXPECT_FALSE(c.set_input(id, bad_size));
}

TEST(ForceProfile, GainInput) {
  Controller c = make("        gain: [0, 20]\n        desired_force: [0, 10]");
  const InputId id = c.input_id("force_control.force_error_integral.gain");
  EXPECT_EQ(read_input(c, 1), (std::vector<double>{0.0, 20.0}));
  steps(c, 10, [](int) { return 12.0; });
  const double i0 = test::observable(c, kIntegral);
  const std::vector<double> gain = {0.0, 40.0};
  ASSERT_TRUE(c.set_input(id, gain));
  steps(c, 1, [](int) { return 12.0; });
  EXPECT_EQ(test::observable(c, kIntegral), i0 + 40.0 * 2.0 * kPeriod);
  EXPECT_EQ(read_input(c, 1), gain);
  // ramped: k moves linearly over 4 periods, 40 -> 0
  ASSERT_TRUE(c.set_input(id, std::vector<double>{0.0, 0.0}, 4 * kPeriod));
  const double i1 = test::observable(c, kIntegral);
  steps(c, 1, [](int) { return 12.0; });
  EXPECT_EQ(test::observable(c, kIntegral), i1 + 30.0 * 2.0 * kPeriod);
  const Steps r = steps(c, 10, [](int) { return 12.0; });
  EXPECT_EQ(r.integral[9], r.integral[2]) << "k = 0 from the ramp's end";
  c.reset(fake_robot(vec({0, 0})));
  EXPECT_EQ(read_input(c, 1), (std::vector<double>{0.0, 20.0}));
  EXPECT_GE(c.graph().find_input("force_control.force_error_integral.desired_force"), 0);
  EXPECT_GE(c.graph().find_input("force_control.force_error_integral.gain"), 0);
}

// The switching uses the sign of the desired force in force now: at 0 the sign is +1 (the axis
// stays on while pressed); once it turns negative the pressing contact reads as contact loss, so
// the axis resets and stays off (a unilateral contact cannot pull). No wind-up, no NaN.
TEST(ForceProfile, ProfileThroughZeroSwitchesTheAxisOffCleanly) {
  Controller c = make(
      "        gain: [0, 20]\n        desired_force: [0, -10]\n"
      "        desired_force_schedule: [[0, 0, 10], [0.5, 0, -10]]");
  const Steps r = steps(c, 600, [](int) { return 10.0; });
  EXPECT_EQ(r.active[0], 1.0);
  EXPECT_EQ(r.desired[256], 0.0);
  EXPECT_EQ(r.active[256], 1.0) << "F_d = 0 counts as +1";
  EXPECT_GT(r.integral[256], 0.0);
  EXPECT_LT(r.desired[257], 0.0);
  EXPECT_EQ(r.active[257], 0.0) << "the pressing contact is contact loss for a pulling F_d";
  for (std::size_t k = 257; k < r.active.size(); ++k) {
    EXPECT_EQ(r.active[k], 0.0);
    EXPECT_EQ(r.integral[k], 0.0);
  }
}

TEST(ForceProfile, GraphPrintsTheSchedule) {
  const std::string text = graph_to_text(*graph_from(graph_with(kSchedule)));
  EXPECT_NE(text.find("       desired_force_schedule: [[0.25, 0, 2], [0.5, 0, 10], [1, 0, 20]] s, N\n"),
            std::string::npos)
      << text;
  const std::string plain = graph_to_text(*graph_from(graph_with("        gain: 1\n        desired_force: 10")));
  EXPECT_EQ(plain.find("desired_force_schedule"), std::string::npos) << plain;
}

std::string error_of(const std::string& keys) {
  try {
    graph_from(graph_with(keys));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(ForceProfile, BadKeysAreLocatedErrors) {
  const std::string base = "        gain: [0, 20]\n        desired_force: [0, 20]\n";
  const std::string at = "<test>:16:";
  const std::string path = "nodes.force_control.virtual_forces[0].desired_force_schedule";
  EXPECT_EQ(
      error_of(base + "        desired_force_schedule: []"),
      at + "33: error: " + path + ": expected a non-empty list of rows [t, F_x, F_z] (s, N), found an empty list");
  EXPECT_EQ(error_of(base + "        desired_force_schedule: 3"),
            at + "33: error: " + path + ": expected a non-empty list of rows [t, F_x, F_z] (s, N), found '3'");
  EXPECT_EQ(error_of(base + "        desired_force_schedule: [[0, 0, 10], [1, 20]]"),
            at + "46: error: " + path + "[1]: expected a row of 3 numbers [t, F_x, F_z], found 2 numbers");
  EXPECT_EQ(error_of(base + "        desired_force_schedule: [[0, 0, 10], [1, 0, 15], [1, 0, 20]]"),
            at + "59: error: " + path + "[2][0]: the times must increase: 1 s follows 1 s");
  EXPECT_EQ(error_of(base + "        desired_force_schedule: [[-1, 0, 10], [1, 0, 20]]"),
            at + "35: error: " + path + "[0][0]: the time must be non-negative, found -1 s");
  EXPECT_EQ(error_of(base + "        desired_force_schedule: [[0, 0, 10], [1, 0, 15]]"),
            at + "46: error: " + path +
                "[1]: the last row holds [0, 15] N but desired_force is [0, 20] N: they must agree (desired_force is "
                "the force the schedule ends at, which the metrics and the analysis regulate)");
  EXPECT_EQ(error_of(base + "        desired_force_ramp: 0.5\n        desired_force_schedule: [[0, 0, 20]]"),
            at + "29: error: nodes.force_control.virtual_forces[0].desired_force_ramp: desired_force_ramp and "
                 "desired_force_schedule are exclusive (a schedule ramps between its rows)");
  EXPECT_EQ(error_of(base + "        desired_force_ramp: 0"),
            at + "29: error: nodes.force_control.virtual_forces[0].desired_force_ramp: must be positive, found 0");
  EXPECT_EQ(
      error_of(base + "        desired_force_schedul: [[0, 0, 20]]"),
      at +
          "9: error: nodes.force_control.virtual_forces[0].desired_force_schedul: unknown key "
          "'desired_force_schedul' (did you mean 'desired_force_schedule'?); valid keys: clamp, desired_force, desired_force_ramp, "
          "desired_force_schedule, disable_below, enable_above, gain, name, reenable_after, reset_on_contact_loss, type");
}

}  // namespace
}  // namespace mvdc
