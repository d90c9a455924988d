// Bumpless retuning (docs/tasks.md): the gains of virtual_dynamics and impedance are run-time
// inputs kept in the node's state. Changing them moves neither the virtual objects (e is the
// state) nor the torque beyond the gain change itself; a ramp makes the torque change per step
// small; after a ramp the gains are exactly the new ones; values out of bounds are refused and
// counted. And the impedance's acceleration feed-forward F += Lambda x_ref''.
#include <cmath>
#include <cstdio>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/msd_integrator.h"
#include "layers/impedance.h"
#include "layers/virtual_dynamics.h"
#include "tests/support/controller_fixtures.h"
#include "tests/support/point_mass_press.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::vec;

// The paper's graph (graphs/mvdfc.yaml), the admittance's integrator chosen.
std::string mvdfc(const char* integrator = "semi_implicit_euler") {
  return fmt::format(R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  force_control:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
        desired_force: [0, 10]
        enable_above: 1
        disable_below: 0.5
  admittance:
    type: virtual_dynamics
    reference: force_control
    mass: 1
    stiffness: 500
    damping_ratio: 3
    integrator: {}
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
)",
                     integrator);
}

/// Input `input` of node `name` as the node holds it now (read_input).
AxisVector read(const Controller& c, std::string_view name, int input) {
  const GraphNode& node = c.graph().nodes()[static_cast<std::size_t>(test::node_index(c.graph(), name))];
  AxisVector out(c.graph().axes());
  node.impl->read_input(input, test::node_state(c, name), std::span<double>(out.data(), out.size()));
  return out;
}

bool set(Controller& c, std::string_view name, std::initializer_list<double> values, double ramp = 0.0) {
  const std::vector<double> v(values);
  return c.set_input(c.input_id(name), v, ramp);
}

// indices of the inputs as declared
constexpr int kMass = 0, kStiffness = 1, kDamping = 2, kRatio = 3;  // virtual_dynamics
constexpr int kImpStiffness = 0, kImpDamping = 1, kImpRatio = 2;    // impedance

TEST(Retune, DiagonalLayersDeclareTheirGainInputs) {
  auto graph = graph_from(mvdfc());
  std::vector<std::string> names;
  for (const GraphInput& input : graph->inputs()) names.push_back(input.name);
  for (const char* expected :
       {"admittance.mass", "admittance.stiffness", "admittance.damping", "admittance.damping_ratio",
        "impedance.stiffness", "impedance.damping", "impedance.damping_ratio"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  }
  EXPECT_EQ(std::find(names.begin(), names.end(), "impedance.mass"), names.end());
  const GraphInput& k = graph->inputs()[static_cast<std::size_t>(graph->find_input("admittance.stiffness"))];
  EXPECT_EQ(k.decl.size, 2);
  EXPECT_EQ(k.decl.unit, "N/m");
  EXPECT_TRUE(k.decl.rampable);
}

// A full matrix has no per-axis meaning for a diagonal input: such a node declares none.
TEST(Retune, FullMatrixNodesDeclareNoGainInputs) {
  auto graph = graph_from(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0, 0]
  vd:
    type: virtual_dynamics
    reference: target
    mass: [[1, 0.2], [0.2, 1]]
    stiffness: 500
    damping: 40
    virtual_forces:
      - type: delayed_external_force
  imp:
    type: impedance
    reference: vd
    stiffness: [[5000, 100], [100, 5000]]
    damping: 100
)");
  ASSERT_EQ(graph->inputs().size(), 1u);  // the target's position only
  EXPECT_EQ(graph->inputs()[0].name, "target.position");
  Controller c(graph, 2);
  try {
    (void)c.input_id("vd.stiffness");
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(), "the graph has no input 'vd.stiffness' (its inputs: target.position)");
  }
}

// damping_ratio in the YAML: the damping follows 2 zeta sqrt(K M) when M or K change; `damping`
// fixes it; `damping_ratio` makes it follow again. Exact: the same formula as at build time.
TEST(Retune, DampingFollowsTheRatioUntilFixed) {
  auto graph = graph_from(mvdfc());
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.5, -0.5}));
  c.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({0, 0}));
  EXPECT_EQ(read(c, "admittance", kDamping)[1], 2.0 * 3.0 * std::sqrt(500.0 * 1.0));
  EXPECT_EQ(read(c, "admittance", kRatio)[1], 3.0);

  ASSERT_TRUE(set(c, "admittance.stiffness", {1000, 1000}));
  c.step(robot, sensors, 0.001);
  EXPECT_EQ(read(c, "admittance", kStiffness)[1], 1000.0);
  EXPECT_EQ(read(c, "admittance", kDamping)[1], 2.0 * 3.0 * std::sqrt(1000.0 * 1.0));

  ASSERT_TRUE(set(c, "admittance.mass", {4, 4}));
  c.step(robot, sensors, 0.001);
  EXPECT_EQ(read(c, "admittance", kDamping)[0], 2.0 * 3.0 * std::sqrt(1000.0 * 4.0));

  ASSERT_TRUE(set(c, "admittance.damping", {50, 80}));
  c.step(robot, sensors, 0.001);
  ASSERT_TRUE(set(c, "admittance.stiffness", {2000, 2000}));
  c.step(robot, sensors, 0.001);
  EXPECT_EQ(read(c, "admittance", kDamping)[1], 80.0);  // fixed: K changed, D did not
  EXPECT_DOUBLE_EQ(read(c, "admittance", kRatio)[1], 80.0 / (2.0 * std::sqrt(2000.0 * 4.0)));  // effective

  ASSERT_TRUE(set(c, "admittance.damping_ratio", {1.5, 1.5}));
  c.step(robot, sensors, 0.001);
  EXPECT_EQ(read(c, "admittance", kDamping)[1], 2.0 * 1.5 * std::sqrt(2000.0 * 4.0));

  // the impedance: same rules with its nominal mass (1 kg)
  ASSERT_TRUE(set(c, "impedance.stiffness", {8000, 8000}));
  c.step(robot, sensors, 0.001);
  EXPECT_EQ(read(c, "impedance", kImpDamping)[0], 2.0 * 1.0 * std::sqrt(8000.0 * 1.0));
  ASSERT_TRUE(set(c, "impedance.damping", {100, 100}));
  c.step(robot, sensors, 0.001);
  EXPECT_DOUBLE_EQ(read(c, "impedance", kImpRatio)[0], 100.0 / (2.0 * std::sqrt(8000.0)));

  // reset returns to the YAML values
  c.reset(robot);
  EXPECT_EQ(read(c, "admittance", kStiffness)[1], 500.0);
  EXPECT_EQ(read(c, "admittance", kMass)[1], 1.0);
  EXPECT_EQ(read(c, "admittance", kDamping)[1], 2.0 * 3.0 * std::sqrt(500.0));
  EXPECT_EQ(read(c, "impedance", kImpStiffness)[1], 5000.0);
}

// One step after a retune, with the sensed force f constant: the relative state is integrated
// from the same (e, e') with the new gains (semi-implicit Euler, written out here), so e does not
// jump, and x = x_ref + e.
TEST(Retune, RelativeStateCarriesOverAGainChange) {
  auto graph = graph_from(mvdfc());
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.5, -0.5}));
  c.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({0, 10}));
  for (int k = 0; k < 300; ++k) c.step(robot, sensors, 0.001);
  const auto before = test::node_state(c, "admittance");
  const double e = before[1], de = before[3];
  ASSERT_GT(std::abs(de), 1e-6);  // still moving
  ASSERT_TRUE(set(c, "admittance.stiffness", {1000, 1000}));
  ASSERT_TRUE(set(c, "admittance.damping_ratio", {1.5, 1.5}));
  c.step(robot, sensors, 0.001);
  const double d2 = 2.0 * 1.5 * std::sqrt(1000.0);
  const double de_next = de + 0.001 * (10.0 - d2 * de - 1000.0 * e);
  const double e_next = e + 0.001 * de_next;
  const auto after = test::node_state(c, "admittance");
  EXPECT_NEAR(after[3], de_next, 1e-15);
  EXPECT_NEAR(after[1], e_next, 1e-15);
  const int admittance = test::node_index(*graph, "admittance"),
            force_control = test::node_index(*graph, "force_control");
  EXPECT_EQ(c.motion(admittance).x[1], c.motion(force_control).x[1] + after[1]);
}

// The exact integrator recomputes Phi and Gamma per axis when the gains change: its next step is
// the one of an integrator built with the new gains (full-matrix exponential) to rounding.
TEST(Retune, ExactIntegratorRediscretizes) {
  auto graph = graph_from(mvdfc("exact"));
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.5, -0.5}));
  c.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({3, 10}));
  for (int k = 0; k < 100; ++k) c.step(robot, sensors, 0.001);
  const auto s = test::node_state(c, "admittance");
  AxisVector e = vec({s[0], s[1]}), de = vec({s[2], s[3]});
  ASSERT_TRUE(set(c, "admittance.stiffness", {1000, 700}));
  ASSERT_TRUE(set(c, "admittance.mass", {2, 0.5}));
  ASSERT_TRUE(set(c, "admittance.damping_ratio", {1.5, 0.2}));
  c.step(robot, sensors, 0.001);
  AxisMatrix m = vec({2, 0.5}).asDiagonal(), k = vec({1000, 700}).asDiagonal(), d(2, 2);
  d.setZero();
  d(0, 0) = 2.0 * 1.5 * std::sqrt(1000.0 * 2.0);
  d(1, 1) = 2.0 * 0.2 * std::sqrt(700.0 * 0.5);
  MsdIntegrator reference(Integrator::kExact, m, d, k, 0.001);
  reference.step(e, de, vec({3, 10}));
  const auto after = test::node_state(c, "admittance");
  for (int i = 0; i < 2; ++i) {
    EXPECT_NEAR(after[static_cast<std::size_t>(i)], e[i], 1e-15) << "axis " << i;
    EXPECT_NEAR(after[static_cast<std::size_t>(2 + i)], de[i], 1e-13) << "axis " << i;
  }
}

// The impedance's force changes at a retune by exactly the gain change on the current error,
// -(K' - K) e - (D' - D) e': a twin controller without the retune gives the rest, bitwise.
TEST(Retune, ImpedanceForceChangesByTheGainChangeOnly) {
  auto graph = graph_from(mvdfc());
  Controller retuned(graph, 2), plain(graph, 2);
  RobotState robot = fake_robot(vec({0.5, -0.5}));
  retuned.reset(robot);
  plain.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({0, 10}));
  for (int k = 0; k < 200; ++k) {
    retuned.step(robot, sensors, 0.001);
    plain.step(robot, sensors, 0.001);
  }
  robot.dx = vec({0.01, -0.02});
  ASSERT_TRUE(set(retuned, "impedance.stiffness", {8000, 8000}));
  const AxisVector f1 = retuned.step(robot, sensors, 0.001).task_force;
  const AxisVector f0 = plain.step(robot, sensors, 0.001).task_force;
  const NodeMotion& ref = plain.motion(test::node_index(*graph, "admittance"));
  const double dk = 8000.0 - 5000.0, dd = 2.0 * std::sqrt(8000.0) - 2.0 * std::sqrt(5000.0);
  for (int i = 0; i < 2; ++i) {
    const double change = -dk * (robot.x[i] - ref.x[i]) - dd * (robot.dx[i] - ref.dx[i]);
    EXPECT_NEAR(f1[i] - f0[i], change, 1e-9 * std::max(1.0, std::abs(change))) << "axis " << i;
  }
}

// After a ramp the gains are the new ones exactly (the last period writes the target), and on the
// way they pass through the linear interpolation.
TEST(Retune, RampEndsExactlyOnTheNewGains) {
  auto graph = graph_from(mvdfc());
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.5, -0.5}));
  c.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({0, 10}));
  ASSERT_TRUE(set(c, "admittance.stiffness", {1000, 1000}, 0.2));
  ASSERT_TRUE(set(c, "admittance.damping_ratio", {1.5, 1.5}, 0.2));
  for (int k = 1; k <= 200; ++k) {
    c.step(robot, sensors, 0.001);
    if (k == 50) {
      EXPECT_NEAR(read(c, "admittance", kStiffness)[1], 500.0 + 0.25 * 500.0, 1e-9);
      EXPECT_NEAR(read(c, "admittance", kRatio)[1], 3.0 - 0.25 * 1.5, 1e-12);
      EXPECT_NEAR(read(c, "admittance", kDamping)[1], 2.0 * 2.625 * std::sqrt(625.0), 1e-9);
    }
  }
  EXPECT_EQ(read(c, "admittance", kStiffness)[1], 1000.0);
  EXPECT_EQ(read(c, "admittance", kRatio)[1], 1.5);
  EXPECT_EQ(read(c, "admittance", kDamping)[1], 2.0 * 1.5 * std::sqrt(1000.0 * 1.0));
}

// set_input knows each gain's bound (InputDecl::bound): it refuses a negative stiffness or
// damping, or a mass <= 0, with false; nothing changes, the refusal is counted and the next step
// (only that one) reports kLimitInputRejected; the step is not faulted.
TEST(Retune, ValuesOutOfBoundsAreRefusedCountedAndReported) {
  auto graph = graph_from(mvdfc());
  Controller c(graph, 2);
  const RobotState robot = fake_robot(vec({0.5, -0.5}));
  c.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({0, 0}));
  const auto& admittance = dynamic_cast<const VirtualDynamics&>(*graph->nodes()[2].impl);
  ASSERT_EQ(graph->nodes()[2].name, "admittance");
  EXPECT_FALSE(set(c, "admittance.stiffness", {1000, -5}));
  EXPECT_EQ(c.rejected_inputs(), 1u);
  const ControlOutput& out = c.step(robot, sensors, 0.001);
  EXPECT_TRUE(out.ok());
  EXPECT_EQ(out.limits, static_cast<std::uint32_t>(kLimitInputRejected));
  EXPECT_EQ(read(c, "admittance", kStiffness)[0], 500.0);                                   // whole write refused
  EXPECT_EQ(c.step(robot, sensors, 0.001).limits, static_cast<std::uint32_t>(kLimitNone));  // once
  EXPECT_FALSE(set(c, "admittance.mass", {0, 1}));
  EXPECT_FALSE(set(c, "admittance.damping", {-1, 1}));
  EXPECT_FALSE(set(c, "impedance.damping_ratio", {-0.5, 1}));
  EXPECT_FALSE(set(c, "force_control.force_error_integral.gain", {0, -20}));
  EXPECT_TRUE(set(c, "admittance.mass", {2, 1}));  // in bounds: taken
  EXPECT_EQ(c.rejected_inputs(), 5u);
  EXPECT_EQ(c.step(robot, sensors, 0.001).limits, static_cast<std::uint32_t>(kLimitInputRejected));
  EXPECT_EQ(read(c, "admittance", kMass)[0], 2.0);
  EXPECT_EQ(read(c, "admittance", kDamping)[0], 2.0 * 3.0 * std::sqrt(500.0 * 2.0));
  EXPECT_EQ(read(c, "impedance", kImpRatio)[0], 1.0);
  // the node never saw a bad value
  EXPECT_EQ(admittance.rejected_writes(test::node_state(c, "admittance")), 0.0);
  // a ramp toward a bad value is refused as a whole
  EXPECT_FALSE(set(c, "admittance.stiffness", {500, -500}, 0.01));
  for (int k = 0; k < 10; ++k) c.step(robot, sensors, 0.001);
  EXPECT_EQ(read(c, "admittance", kStiffness)[1], 500.0);
  EXPECT_EQ(c.rejected_inputs(), 6u);
  c.reset(robot);
  EXPECT_EQ(c.rejected_inputs(), 0u);
}

// The paper's press on a synthetic point mass: 1/3 kg per axis (the 2-link arm's task inertia
// along z at the contact point, `mvdc analyze graphs/paper/paper_scenario.yaml`), starting 5 cm
// above a 50 kN/m floor, the sensor 10 ms late. At t = 2 s the admittance goes zeta 3 -> 1.5,
// K 500 -> 1000 N/m (delay margin 12.2 ms then), at once or over 0.2 s. Measured: largest torque
// step after the retune 0.982 N*m at once, 0.0736 N*m ramped (13.3 times less).
struct PressRun {
  double largest_torque_step = 0.0;                 ///< N*m, max over t > 2 s of |tau_k - tau_k-1| (inf norm)
  double force_at_retune = 0.0, final_force = 0.0;  ///< true contact force z, N
  double largest_position_step = 0.0;               ///< m, of the admittance node, t > 2 s
};

PressRun press(double ramp) {
  auto graph = graph_from(mvdfc());
  Controller c(graph, 2);
  test::PointMassOnFloor arm(vec({0.5, -0.45}), 1.0 / 3.0, -0.5, 50000.0, 0.0, 10);
  c.reset(arm.robot());
  const int admittance = test::node_index(*graph, "admittance");
  const InputId k = c.input_id("admittance.stiffness"), zeta = c.input_id("admittance.damping_ratio");
  const double k_new[] = {1000, 1000}, zeta_new[] = {1.5, 1.5};
  PressRun run;
  JointVector last;
  AxisVector last_x;
  for (int step = 1; step <= 4000; ++step) {
    if (step == 2001) {  // the period that starts at t = 2 s
      run.force_at_retune = arm.contact_force()[1];
      EXPECT_TRUE(c.set_input(k, k_new, ramp));
      EXPECT_TRUE(c.set_input(zeta, zeta_new, ramp));
    }
    const ControlOutput& out = c.step(arm.robot(), arm.sensors(), 0.001);
    EXPECT_TRUE(out.ok());
    if (step > 2001) {
      run.largest_torque_step = std::max(run.largest_torque_step, (out.torque - last).cwiseAbs().maxCoeff());
      run.largest_position_step =
          std::max(run.largest_position_step, (c.motion(admittance).x - last_x).cwiseAbs().maxCoeff());
    }
    last = out.torque;
    last_x = c.motion(admittance).x;
    arm.advance(out.torque, 0.001);
  }
  run.final_force = arm.contact_force()[1];
  return run;
}

TEST(Retune, RampedRetuneChangesTheTorqueFarLessPerStep) {
  const PressRun instant = press(0.0), ramped = press(0.2);
  EXPECT_NEAR(instant.force_at_retune, 10.0, 0.05);
  EXPECT_NEAR(instant.final_force, 10.0, 0.1);
  EXPECT_NEAR(ramped.final_force, 10.0, 0.1);
  EXPECT_GT(instant.largest_torque_step, 0.0);
  EXPECT_LE(ramped.largest_torque_step, instant.largest_torque_step / 5.0);
  std::printf("point mass: largest torque step after the retune: instant %.6g N*m, ramped %.6g N*m (ratio %.3g)\n",
              instant.largest_torque_step, ramped.largest_torque_step,
              instant.largest_torque_step / ramped.largest_torque_step);
  std::printf("point mass: largest admittance position step: instant %.3g m, ramped %.3g m\n",
              instant.largest_position_step, ramped.largest_position_step);
  RecordProperty("instant_torque_step", fmt::format("{:.6g}", instant.largest_torque_step));
  RecordProperty("ramped_torque_step", fmt::format("{:.6g}", ramped.largest_torque_step));
}

// acceleration_feedforward: F gains Lambda x_ref'' (the reference is a virtual object driven by
// the sensed force, so x_ref'' is not 0).
TEST(Retune, AccelerationFeedforwardAddsTaskInertiaTimesReferenceAcceleration) {
  auto make = [](bool feedforward) {
    return graph_from(fmt::format(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0, 0]
  vd:
    type: virtual_dynamics
    reference: target
    stiffness: 100
    virtual_forces:
      - type: delayed_external_force
  imp:
    type: impedance
    reference: vd
    stiffness: 3000
    acceleration_feedforward: {}
)",
                                  feedforward));
  };
  auto with = make(true), without = make(false);
  Controller a(with, 2), b(without, 2);
  RobotState robot = fake_robot(vec({0.0, 0.0}));
  robot.has_task_inertia = true;
  robot.task_inertia.resize(2, 2);
  robot.task_inertia << 2.0, 0.5, 0.5, 3.0;
  a.reset(robot);
  b.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({4, -6}));
  for (int k = 0; k < 20; ++k) {
    const AxisVector fa = a.step(robot, sensors, 0.001).task_force;
    const AxisVector fb = b.step(robot, sensors, 0.001).task_force;
    const AxisVector ddx = a.motion(test::node_index(*with, "vd")).ddx;
    ASSERT_GT(ddx.norm(), 1.0);
    const AxisVector expected = robot.task_inertia * ddx;
    for (int i = 0; i < 2; ++i) EXPECT_NEAR(fa[i] - fb[i], expected[i], 1e-12) << "step " << k << " axis " << i;
  }
  robot.has_task_inertia = false;
  try {
    a.reset(robot);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_STREQ(e.what(),
                 "the impedance node has acceleration_feedforward: true, but the robot state offers no task inertia");
  }
}

}  // namespace
}  // namespace mvdc
