// Safety limits from YAML: torque saturation, torque rate, virtual-object speed and offset.
#include <gtest/gtest.h>

#include "layers/builtins.h"
#include "reliability_fixture.h"

namespace mvdc::test {
namespace {

TEST(SafetyLimits, TorqueSaturation) {
  Loop loop(graph_yaml("", "safety: {max_torque: [3, 1]}"));
  loop.robot.x << 0.5, -0.45;  // 5 cm above the virtual objects' start: a large impedance force
  bool limited = false;
  for (int k = 0; k < 100; ++k) {
    const ControlOutput& out = loop.step(0.0);
    EXPECT_LE(std::abs(out.torque[0]), 3.0);
    EXPECT_LE(std::abs(out.torque[1]), 1.0);
    limited = limited || (out.limits & kLimitTorque);
  }
  EXPECT_TRUE(limited);
}

TEST(SafetyLimits, TorqueRate) {
  // the Panda's 1000 N*m/s: at most 1 N*m of change per 1 ms step
  Loop loop(graph_yaml("", "safety: {max_torque_rate: 1000}"));
  loop.robot.x << 0.5, -0.45;
  JointVector last = JointVector::Zero(2);
  bool limited = false;
  for (int k = 0; k < 200; ++k) {
    const ControlOutput& out = loop.step(0.0);
    EXPECT_LE((out.torque - last).cwiseAbs().maxCoeff(), 1.0 + 1e-12);
    limited = limited || (out.limits & kLimitTorqueRate);
    last = out.torque;
  }
  EXPECT_TRUE(limited);
}

TEST(SafetyLimits, VirtualObjectSpeedAndOffset) {
  Loop loop(graph_yaml("", "safety: {max_virtual_speed: 0.05, max_offset: 0.004}"));
  bool speed = false, offset = false;
  for (int k = 0; k < 500; ++k) {
    const ControlOutput& out = loop.step(40.0);  // a hard push drives the admittance away
    for (const char* name : {"force_control", "admittance"}) {
      const NodeMotion& m = loop.controller.motion(loop.graph->find(name));
      EXPECT_LE(m.dx.norm(), 0.05 + 1e-12) << name;
      EXPECT_LE((m.x - loop.robot.x).norm(), 0.004 + 1e-12) << name;
    }
    speed = speed || (out.limits & kLimitVirtualSpeed);
    offset = offset || (out.limits & kLimitVirtualOffset);
  }
  EXPECT_TRUE(speed);
  EXPECT_TRUE(offset);
}

TEST(SafetyLimits, IntegralClamp) {
  Loop loop(graph_yaml("", "").replace(graph_yaml().find("desired_force: [0, 10]}"), 23,
                                       "desired_force: [0, 10], clamp: 2}"));
  for (int k = 0; k < 3000; ++k) loop.step(1.5);  // on, and 8.5 N short: the integral winds up
  const auto& names = loop.graph->observable_names();
  const auto it = std::find(names.begin(), names.end(), "force_control.force_error_integral.integral.z");
  ASSERT_NE(it, names.end());
  EXPECT_DOUBLE_EQ(loop.controller.state().observables[static_cast<std::size_t>(it - names.begin())], -2.0);
}

TEST(SafetyLimits, TorqueListMustMatchTheJoints) {
  auto graph = load_graph_string(graph_yaml("", "safety:\n  max_torque: [87, 87, 87]"), builtin_registry(), "g.yaml");
  try {
    Controller controller(graph, 2);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_STREQ(
        e.what(),
        "g.yaml:5:15: error: safety.max_torque: 3 values for a robot with 2 joints (give one per joint, or one for all)");
  }
}

TEST(SafetyLimits, BadValuesAreConfigErrors) {
  try {
    load_graph_string(graph_yaml("", "safety: {max_torque: -1, max_offset: 0, max_force_age: 0.5, torque_limit: 3}"),
                      builtin_registry(), "g.yaml");
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_EQ(
        std::string(e.what()),
        "g.yaml:4:22: error: safety.max_torque: must be positive, found -1\n"
        "g.yaml:4:38: error: safety.max_offset: must be positive, found 0\n"
        "g.yaml:4:56: error: safety.max_force_age: expected an integer, found '0.5'\n"
        "g.yaml:4:61: error: safety.torque_limit: unknown key 'torque_limit'; valid keys: max_contact_force, max_force, "
        "max_force_age, max_offset, max_torque, max_torque_rate, max_virtual_speed, min_manipulability, wrong_sign_window");
  }
}

}  // namespace
}  // namespace mvdc::test
