// Controller: faults and their safe behaviour (framework/control_output.h), missed cycles, and
// bitwise determinism.
#include <cmath>
#include <cstring>
#include <limits>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::bitwise_equal;
using test::graph_from;
using test::vec;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Everything a step leaves behind, to compare two runs bit for bit.
struct Snapshot {
  std::vector<double> values;
  std::uint32_t faults = 0;
  std::uint64_t steps = 0;
};
Snapshot snapshot(const Controller& c) {
  Snapshot s;
  const GraphState& st = c.state();
  for (const NodeMotion& m : st.motion) {
    for (const auto* v : {&m.x, &m.dx, &m.ddx}) s.values.insert(s.values.end(), v->data(), v->data() + v->size());
  }
  s.values.insert(s.values.end(), st.pool.begin(), st.pool.end());
  s.values.insert(s.values.end(), st.observables.begin(), st.observables.end());
  for (const AxisVector& f : st.force_value) s.values.insert(s.values.end(), f.data(), f.data() + f.size());
  s.values.insert(s.values.end(), st.output.torque.data(), st.output.torque.data() + st.output.torque.size());
  s.values.insert(s.values.end(), st.output.task_force.data(),
                  st.output.task_force.data() + st.output.task_force.size());
  s.faults = st.output.faults;
  s.steps = st.steps;
  return s;
}
bool same_bits(const Snapshot& a, const Snapshot& b) {
  return a.faults == b.faults && a.steps == b.steps && a.values.size() == b.values.size() &&
         std::memcmp(a.values.data(), b.values.data(), a.values.size() * sizeof(double)) == 0;
}

// Brings the controller into contact, so that every state is nonzero.
void warm_up(Controller& c, const RobotState& robot) {
  for (int k = 0; k < 100; ++k) c.step(robot, test::sensors_with_force(vec({0.5, 0.2 * k})), 0.001);
}

TEST(Controller, DtNotAMultipleOfThePeriodHoldsTheVirtualObjects) {
  Controller c(graph_from(test::kMvdfcGraph), 2);
  RobotState robot = test::mvdfc_start_robot();
  c.reset(robot);
  warm_up(c, robot);
  for (double dt : {0.0015, 0.0, -0.001, 0.0004, kNaN, std::numeric_limits<double>::infinity()}) {
    const Snapshot before = snapshot(c);
    robot.x = vec({0.51, -0.46});
    const ControlOutput& out = c.step(robot, test::sensors_with_force(vec({1, 12})), dt);
    EXPECT_EQ(out.faults, kFaultBadPeriod) << "dt " << dt;
    EXPECT_EQ(c.state().steps, before.steps) << "dt " << dt;
    // motion and every virtual force's state are held
    for (std::size_t i = 0; i < c.state().motion.size(); ++i) {
      const std::size_t per = 6;  // 2 axes x (x, dx, ddx)
      EXPECT_EQ(std::memcmp(&before.values[i * per], c.state().motion[i].x.data(), 2 * sizeof(double)), 0);
    }
    EXPECT_TRUE(std::equal(c.state().pool.begin(), c.state().pool.end(), before.values.begin() + 24)) << "dt " << dt;
    // the impedance keeps following the held reference: finite, nonzero torque
    EXPECT_TRUE(out.torque.allFinite());
    EXPECT_GT(out.torque.norm(), 0.0);
  }
  // a good step afterwards advances again
  EXPECT_TRUE(c.step(robot, test::sensors_with_force(vec({1, 12})), 0.001).ok());
}

TEST(Controller, NonFiniteForceHoldsTheVirtualObjectsWithFiniteTorque) {
  Controller c(graph_from(test::kMvdfcGraph), 2);
  RobotState robot = test::mvdfc_start_robot();
  c.reset(robot);
  warm_up(c, robot);
  for (const AxisVector& bad :
       {vec({kNaN, 10}), vec({0, std::numeric_limits<double>::infinity()}), vec({1, 2, 3}), vec({1})}) {
    const std::vector<double> pool_before = c.state().pool;
    const AxisVector x_before = c.motion(2).x;
    SensorSignals sensors(2);
    sensors.force = bad;
    const ControlOutput& out = c.step(robot, sensors, 0.001);
    EXPECT_EQ(out.faults, kFaultBadForceSignal);
    EXPECT_EQ(c.state().pool, pool_before);
    EXPECT_TRUE(bitwise_equal(c.motion(2).x, x_before));
    EXPECT_TRUE(out.torque.allFinite());
    EXPECT_TRUE(out.task_force.allFinite());
    // the impedance keeps acting (toward the held admittance object): tau = J^T F with J = I
    EXPECT_GT(out.task_force.norm(), 0.0);
    EXPECT_TRUE(bitwise_equal(out.torque, out.task_force));
  }
}

TEST(Controller, WrongRobotSizesGiveZeroTorque) {
  Controller c(graph_from(test::kMvdfcGraph), 2);
  const RobotState good = test::mvdfc_start_robot();
  c.reset(good);
  warm_up(c, good);
  const SensorSignals sensors = test::sensors_with_force(vec({0, 5}));
  std::vector<RobotState> bad(6, good);
  bad[0].q.setZero(3);
  bad[1].dq.setZero(1);
  bad[2].x.setZero(3);
  bad[3].dx.setZero(1);
  bad[4].J.setZero(2, 3);
  bad[5].q[0] = kNaN;
  for (std::size_t i = 0; i < bad.size(); ++i) {
    const std::vector<double> pool_before = c.state().pool;
    const ControlOutput& out = c.step(bad[i], sensors, 0.001);
    EXPECT_EQ(out.faults, kFaultBadRobotState) << "case " << i;
    ASSERT_EQ(out.torque.size(), 2) << "case " << i;
    EXPECT_EQ(out.torque.norm(), 0.0) << "case " << i;
    EXPECT_EQ(out.task_force.norm(), 0.0) << "case " << i;
    EXPECT_EQ(c.state().pool, pool_before) << "case " << i;
  }
  EXPECT_THROW(c.reset(bad[0]), std::invalid_argument);
  EXPECT_THROW(Controller(graph_from(test::kMvdfcGraph), 0), std::invalid_argument);
  EXPECT_THROW(Controller(graph_from(test::kMvdfcGraph), kMaxJoints + 1), std::invalid_argument);
  EXPECT_THROW(Controller(nullptr, 2), std::invalid_argument);
}

// A missed cycle: dt = 2 periods advances twice with the same inputs, bitwise equal to two 1-period
// steps; also 3 periods.
TEST(Controller, MultiplePeriodsAdvanceThatManyTimes) {
  Controller once(graph_from(test::kMvdfcGraph), 2), twice(graph_from(test::kMvdfcGraph), 2);
  const RobotState robot = test::mvdfc_start_robot();
  once.reset(robot);
  twice.reset(robot);
  warm_up(once, robot);
  warm_up(twice, robot);
  for (int k = 0; k < 50; ++k) {
    const SensorSignals sensors = test::sensors_with_force(vec({0.3 * std::sin(k), 15.0 + std::cos(k)}));
    const int n = 2 + k % 2;
    const ControlOutput& out = once.step(robot, sensors, n * 0.001);
    EXPECT_TRUE(out.ok());
    for (int s = 0; s < n; ++s) twice.step(robot, sensors, 0.001);
    ASSERT_TRUE(same_bits(snapshot(once), snapshot(twice))) << "step " << k;
  }
  EXPECT_EQ(once.state().steps, 100u + 25u * 2u + 25u * 3u);
}

std::vector<SensorSignals> input_sequence() {
  std::vector<SensorSignals> in;
  for (int k = 0; k < 2000; ++k) {
    const double contact = (k / 300) % 2 == 0 ? 0.0 : 12.0 + 3.0 * std::sin(0.05 * k);
    in.push_back(test::sensors_with_force(vec({0.2 * std::cos(0.01 * k), contact})));
  }
  return in;
}

// The tool at step k (m, m/s): a slow sideways oscillation while it moves down at 0.03 m/s.
void move_tool(RobotState& robot, std::size_t k) {
  const double t = static_cast<double>(k);
  robot.x = vec({0.5 + 0.001 * std::sin(0.02 * t), -0.45 - 0.00003 * t});
  robot.dx = vec({0.02 * std::cos(0.02 * t), -0.03});
}

TEST(Controller, TwoControllersOnTheSameInputsAreBitwiseIdentical) {
  auto graph = graph_from(test::kMvdfcGraph);
  Controller a(graph, 2), b(graph_from(test::kMvdfcGraph), 2);  // same graph object and an independent build
  RobotState robot = test::mvdfc_start_robot();
  a.reset(robot);
  b.reset(robot);
  const auto in = input_sequence();
  int switched_on = 0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    move_tool(robot, k);
    a.step(robot, in[k], k % 97 == 0 ? 0.002 : 0.001);
    b.step(robot, in[k], k % 97 == 0 ? 0.002 : 0.001);
    ASSERT_TRUE(same_bits(snapshot(a), snapshot(b))) << "step " << k;
    switched_on += test::observable(a, "force_control.force_error_integral.active.z") != 0.0;
  }
  EXPECT_GT(switched_on, 100) << "the integral should switch on in contact";
}

// The compiled plan (framework/execution_plan.h) holds offsets into the state, not pointers: a
// copy of a running controller, and a controller moved away, step exactly like the original.
TEST(Controller, ACopyAndAMovedControllerStepLikeTheOriginal) {
  RobotState robot = test::mvdfc_start_robot();
  Controller a(graph_from(test::kMvdfcGraph), 2);
  a.reset(robot);
  warm_up(a, robot);
  Controller b = a;
  Controller moved_from = a;
  Controller c = std::move(moved_from);
  const auto in = input_sequence();
  int switched_on = 0;
  for (std::size_t k = 0; k < in.size(); ++k) {
    move_tool(robot, k);
    a.step(robot, in[k], 0.001);
    b.step(robot, in[k], 0.001);
    c.step(robot, in[k], 0.001);
    ASSERT_TRUE(same_bits(snapshot(a), snapshot(b))) << "copy, step " << k;
    ASSERT_TRUE(same_bits(snapshot(a), snapshot(c))) << "moved, step " << k;
    switched_on += test::observable(a, "force_control.force_error_integral.active.z") != 0.0;
  }
  EXPECT_GT(switched_on, 100) << "the integral should switch on in contact";
}

TEST(Controller, ResetAndRerunReproducesItself) {
  Controller c(graph_from(test::kMvdfcGraph), 2);
  const auto in = input_sequence();
  std::vector<Snapshot> first;
  for (int run = 0; run < 2; ++run) {
    RobotState robot = test::mvdfc_start_robot();
    c.reset(robot);
    for (std::size_t k = 0; k < in.size(); ++k) {
      robot.x = vec({0.5, -0.45 - 0.00003 * static_cast<double>(k)});
      c.step(robot, in[k], 0.001);
      if (run == 0) first.push_back(snapshot(c));
      else ASSERT_TRUE(same_bits(first[k], snapshot(c))) << "step " << k;
    }
  }
}

TEST(Controller, ResetPutsEveryVirtualObjectAtTheToolAtRest) {
  Controller c(graph_from(test::kMvdfcGraph), 2);
  const RobotState robot = test::mvdfc_start_robot();
  c.reset(robot);
  for (int i = 1; i <= 2; ++i) {
    EXPECT_EQ(c.motion(i).x[0], 0.5);
    EXPECT_EQ(c.motion(i).x[1], -0.45);
    EXPECT_EQ(c.motion(i).dx.norm(), 0.0);
  }
  EXPECT_EQ(c.state().steps, 0u);
  EXPECT_TRUE(c.state().output.ok());
}

// docs/realtime-api.md: a command node has no motion of its own; motion(i) of the impedance is the
// tool at the last reset, at rest, and step() never updates it; its reference's motion is the
// last virtual object's.
TEST(Controller, CommandNodeMotionIsTheToolAtReset) {
  Controller c(graph_from(test::kMvdfcGraph), 2);
  RobotState robot = test::mvdfc_start_robot();
  c.reset(robot);
  robot.x = vec({0.52, -0.47});  // the tool moves; the command node's motion does not
  warm_up(c, robot);
  const auto& nodes = c.graph().nodes();
  ASSERT_EQ(nodes[3].name, "impedance");
  const NodeMotion& command = c.motion(3);
  EXPECT_EQ(command.x[0], 0.5);
  EXPECT_EQ(command.x[1], -0.45);
  EXPECT_EQ(command.dx.norm() + command.ddx.norm(), 0.0);
  EXPECT_EQ(nodes[3].reference, 2);
  EXPECT_GT(c.motion(nodes[3].reference).x.norm(), 0.5);  // the admittance, near the tool
  EXPECT_GT(c.state().output.task_force.norm(), 0.0);
}

}  // namespace
}  // namespace mvdc
