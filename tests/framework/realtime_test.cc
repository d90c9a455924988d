// Real-time: Controller::step performs no heap allocation. This executable links the counting
// allocator (tests/support/counting_allocator.h: every operator new and, on glibc, the malloc
// family); the counts are taken around the step loop. It is its own executable so that the
// override touches no other test.
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "layers/builtins.h"
#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

const void* volatile g_sink = nullptr;

using test::fake_robot;
using test::graph_from;
using test::vec;

// Proximity, full matrices with the exact integrator, a filtered dead time, posture null space.
const char* kRich = R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  approach:
    type: virtual_dynamics
    reference: target
    mass: [[1, 0.2], [0.2, 1.5]]
    stiffness: [[500, 50], [50, 400]]
    damping: [[40, 5], [5, 30]]
    integrator: exact
    virtual_forces:
      - type: proximity
        direction: [0, -1]
        range: 0.05
        damping: 400
      - type: proximity
        name: side
        channel: 1
        direction: [1, 0]
        range: 0.02
        damping: 100
        exponent: 1
  force_control:
    type: virtual_dynamics
    reference: approach
    stiffness: 500
    damping_ratio: [3, 1]
    integrator: exact
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
        desired_force: [0, 10]
        clamp: 50
  admittance:
    type: virtual_dynamics
    reference: force_control
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
        dead_time: 0.01
        cutoff_frequency: 30
  impedance:
    type: impedance
    reference: admittance
    stiffness: [[5000, 100], [100, 4000]]
    damping: 140
    posture_stiffness: 5
    posture_damping: 0.5
)";

const char* kOrientation = R"(
axes: [x, y, z]
nodes:
  target:
    type: target
    position: [0.4, 0, 0.3]
  admittance:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    integrator: exact
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: admittance
    stiffness: 3000
    orientation_stiffness: 50
    orientation_damping: 2
    posture_stiffness: 1
)";

struct Input {
  RobotState robot;
  SensorSignals sensors;
  double dt;
};

// 10 000 steps: force ramps, contact on and off (the integral switches), proximity readings coming
// and going, now and then a missed cycle (dt = 2 periods) and a few bad inputs (faults).
std::vector<Input> make_inputs(int axes, int joints) {
  std::vector<Input> in;
  in.reserve(10000);
  for (int k = 0; k < 10000; ++k) {
    Input i{fake_robot(AxisVector::Zero(axes), joints), SensorSignals(axes), 0.001};
    for (int a = 0; a < axes; ++a) {
      i.robot.x[a] = 0.3 + 0.01 * std::sin(0.003 * k + a);
      i.robot.dx[a] = 0.03 * std::cos(0.003 * k + a);
    }
    for (int j = 0; j < joints; ++j) {
      i.robot.q[j] = 0.2 * j + 0.1 * std::sin(0.001 * k);
      i.robot.dq[j] = 0.1 * std::cos(0.001 * k);
      for (int a = 0; a < axes; ++a) i.robot.J(a, j) += 0.1 * std::sin(a + j + 0.001 * k);
    }
    i.robot.has_orientation = true;
    i.robot.J_angular.setZero(3, joints);
    for (int j = 0; j < joints; ++j) i.robot.J_angular(j % 3, j) = 1.0;
    i.robot.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.01 * std::sin(0.002 * k), Eigen::Vector3d::UnitZ()));
    const int phase = (k / 700) % 3;  // free, pressing, lost contact
    const double fz = phase == 1 ? 0.02 * (k % 700) : (phase == 2 ? 0.1 : 0.0);
    i.sensors.force.setZero(axes);
    i.sensors.force[axes - 1] = fz;
    i.sensors.force[0] = 0.5 * std::sin(0.01 * k);
    i.sensors.proximity[0] = (k % 500) < 250 ? 0.06 - 0.0002 * (k % 250) : std::numeric_limits<double>::infinity();
    i.sensors.proximity[1] = 0.001 * (k % 40);
    if (k % 113 == 0) i.dt = 0.002;
    if (k % 997 == 0) i.dt = 0.0015;                       // bad period
    if (k % 1999 == 0) i.sensors.force[0] = std::nan("");  // bad force
    in.push_back(std::move(i));
  }
  return in;
}

struct Counts {
  std::uint64_t news, mallocs;
  std::uint32_t faults_seen;
  bool active_seen;
};

Counts run_counting(const std::shared_ptr<const Graph>& graph, int joints, const char* observable) {
  Controller controller(graph, joints);
  const auto inputs = make_inputs(graph->axes(), joints);
  controller.reset(inputs[1].robot);
  const std::size_t obs = observable ? test::observable_index(*graph, observable) : 0;
  std::uint32_t faults = 0;
  bool active = false;
  const test::AllocationCount count;
  for (const Input& in : inputs) {
    const ControlOutput& out = controller.step(in.robot, in.sensors, in.dt);
    faults |= out.faults;
    if (observable && controller.state().observables[obs] != 0.0) active = true;
  }
  return {count.news(), count.mallocs(), faults, active};
}

TEST(Realtime, CountingAllocatorSeesAllocationsOutsideTheLoop) {
  const test::AllocationCount count;
  auto* p = new std::vector<double>(100);
  g_sink = p;  // escapes, so that the optimizer keeps each allocation (it may elide unused ones)
  g_sink = p->data();
  void* q = std::malloc(64);
  g_sink = q;
  const std::uint64_t news = count.news(), mallocs = count.mallocs();
  delete p;
  std::free(q);
  EXPECT_GE(news, 2u);
#if defined(__GLIBC__)
  EXPECT_GE(mallocs, 3u);
#endif
}

TEST(Realtime, MvdfcGraphStepAllocatesNothing) {
  auto graph = load_graph_file(std::string(MVDC_SOURCE_DIR) + "/graphs/mvdfc.yaml", builtin_registry());
  const Counts c = run_counting(graph, 2, "force_control.force_error_integral.active.z");
  EXPECT_EQ(c.news, 0u);
  EXPECT_EQ(c.mallocs, 0u);
  EXPECT_TRUE(c.active_seen) << "the integral should have switched on";
  EXPECT_EQ(c.faults_seen, kFaultBadPeriod | kFaultBadForceSignal) << "the bad inputs were exercised";
}

TEST(Realtime, ProximityFullMatrixExactGraphStepAllocatesNothing) {
  const Counts c = run_counting(graph_from(kRich), 3, "force_control.force_error_integral.active.z");
  EXPECT_EQ(c.news, 0u);
  EXPECT_EQ(c.mallocs, 0u);
  EXPECT_TRUE(c.active_seen);
}

TEST(Realtime, OrientationHoldGraphStepAllocatesNothing) {
  const Counts c = run_counting(graph_from(kOrientation), 4, nullptr);
  EXPECT_EQ(c.news, 0u);
  EXPECT_EQ(c.mallocs, 0u);
}

TEST(Realtime, SingularPoseGuardAndItsPhaseSignalAllocateNothing) {
  // the MVDFC graph with safety.min_manipulability and a phase on the manipulability signal; the
  // Jacobian's second row shrinks until w < 0.2 trips the guard, which then ramps the torque down
  auto graph = graph_from(std::string(test::kMvdfcGraph) + R"(
safety: {min_manipulability: 0.2, max_torque_rate: 1000, max_torque: 50}
phases:
  - name: work
    until: manipulability < 0.5
  - name: near
)");
  std::vector<RobotState> robots;
  for (int k = 0; k < 3000; ++k) {
    RobotState r = test::mvdfc_start_robot();
    r.x[1] = -0.45 - 0.05 * std::sin(0.002 * k);
    r.J(1, 1) = 1.0 - 0.0003 * k;  // w = |J(1, 1)|: 0.5 at k = 1667, 0.2 at k = 2667
    robots.push_back(r);
  }
  const SensorSignals sensors = test::sensors_with_force(vec({0.0, 3.0}));
  Controller controller(graph, 2);
  controller.reset(robots.front());
  std::uint32_t faults = 0;
  const test::AllocationCount count;
  for (const RobotState& r : robots) faults |= controller.step(r, sensors, 0.001).faults;
  EXPECT_EQ(count.news(), 0u);
  EXPECT_EQ(count.mallocs(), 0u);
  EXPECT_EQ(faults, static_cast<std::uint32_t>(kFaultSingularPose));
  EXPECT_EQ(controller.phase(), 1);
  EXPECT_EQ(controller.state().output.torque.norm(), 0.0);
}

}  // namespace
}  // namespace mvdc

namespace mvdc {
namespace {

// The same inputs, the MVDFC graph with a 10 N contact force cap that retracts: the ramp to 14 N
// trips it (and every step after keeps its reaction), allocation-free and bitwise repeatable.
TEST(Realtime, ContactForceCapTripAndRetractAllocateNothingAndRepeat) {
  const auto graph =
      graph_from(std::string(test::kMvdfcGraph) +
                 "safety: {max_contact_force: {norm: 10, reaction: retract, distance: 0.01, speed: 0.05}}\n");
  const auto inputs = make_inputs(graph->axes(), 2);
  std::vector<double> torques[2];
  for (auto& torque : torques) {
    Controller controller(graph, 2);
    controller.reset(inputs[1].robot);
    torque.reserve(inputs.size());
    std::uint32_t faults = 0;
    const test::AllocationCount count;
    for (const Input& in : inputs) {
      const ControlOutput& out = controller.step(in.robot, in.sensors, in.dt);
      faults |= out.faults;
      torque.push_back(out.torque[0]);
    }
    EXPECT_EQ(count.news(), 0u);
    EXPECT_EQ(count.mallocs(), 0u);
    EXPECT_TRUE(faults & kFaultContactForceCap);
  }
  EXPECT_EQ(torques[0], torques[1]);
}

// A force along the tool's motion growing 5 % a period from 20 N: the wrong-sign check's ring
// buffers are filled and read, it trips, allocation-free.
TEST(Realtime, WrongForceSignTripAllocatesNothing) {
  const auto graph = graph_from(test::kMvdfcGraph);
  Controller controller(graph, 2);
  RobotState robot = test::mvdfc_start_robot();
  SensorSignals sensors = test::sensors_with_force(vec({0, 0}));
  controller.reset(robot);
  std::uint32_t faults = 0;
  int trip = -1;
  const test::AllocationCount count;
  for (int k = 1; k <= 300; ++k) {
    robot.x[1] -= 1e-5;  // down at 1 cm/s
    sensors.force[1] = -20.0 * std::pow(1.05, k / 3);
    ++sensors.force_sample;
    faults |= controller.step(robot, sensors, 0.001).faults;
    if (trip < 0 && (faults & kFaultWrongForceSign)) trip = k;
  }
  EXPECT_EQ(count.news(), 0u);
  EXPECT_EQ(count.mallocs(), 0u);
  EXPECT_EQ(trip, 101);  // the window of 100 periods after the first judged step
}

}  // namespace
}  // namespace mvdc
