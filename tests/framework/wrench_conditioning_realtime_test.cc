// Real-time with a full `sensor:` section (sign, frame, bias, tare, tool, tool_point, low-pass,
// deadband) and a task frame: the conditioning, a tare started by Controller::tare() mid-run and the
// steps around it allocate nothing. Its own executable: it links the counting allocator (suite
// Realtime, which the sanitizer run leaves out: scripts/sanitize.sh).
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"

namespace mvdc {
namespace {

const char* kConditioned = R"(
axes: [x, y, z, rx, ry, rz]
task_frame:
  rpy: [0, 0, 30]
sensor:
  sign: tool_on_environment
  frame: {rpy: [180, 0, 0]}
  bias: [0.5, -0.2, 1, 0.01, 0, 0]
  tare: {samples: 100}
  tool: {mass: 0.5, center_of_mass: [0, 0, 0.05]}
  gravity: [0, 0, -9.81]
  tool_point: [0, 0, 0.1]
  low_pass: {cutoff_frequency: 50}
  deadband: {force: 0.2, moment: 0.02}
nodes:
  target:
    type: target
    position: [0.3, 0.3, 0.25, 0, 0, 0]
  force_control:
    type: virtual_dynamics
    reference: target
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: force_error_integral
        gain: [0, 0, 20, 0, 0, 0]
        desired_force: [0, 0, 10, 0, 0, 0]
  admittance:
    type: virtual_dynamics
    reference: force_control
    stiffness: 500
    damping_ratio: 3
    virtual_forces:
      - type: delayed_external_force
        dead_time: 0.01
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
)";

TEST(Realtime, WrenchConditioningWithAFullSensorSectionAllocatesNothing) {
  auto graph = test::graph_from(kConditioned);
  ASSERT_TRUE(graph->has_sensor());
  const int joints = 7;
  std::vector<RobotState> robots;
  std::vector<SensorSignals> sensors;
  for (int k = 0; k < 5000; ++k) {
    RobotState r = test::fake_robot(test::vec({0.3, 0.3, 0.3, 0, 0, 0}), joints);
    for (int a = 0; a < 3; ++a) r.x[a] = 0.3 + 0.01 * std::sin(0.003 * k + a);
    r.has_orientation = true;
    r.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.2 * std::sin(0.002 * k), Eigen::Vector3d(1, 2, 3).normalized()));
    robots.push_back(r);
    SensorSignals s(6);
    s.wrench << 0.5 * std::sin(0.01 * k), 0.3, -4.9 - ((k / 500) % 2 ? 0.02 * (k % 500) : 0.0), 0.01,
        0.02 * std::cos(0.01 * k), -0.01;
    sensors.push_back(s);
  }
  Controller controller(graph, joints);
  controller.reset(robots.front());
  std::uint32_t faults = 0;
  bool tared_again = false;
  const test::AllocationCount count;
  for (std::size_t k = 0; k < robots.size(); ++k) {
    if (k == 2500) controller.tare();
    faults |= controller.step(robots[k], sensors[k], 0.001).faults;
    tared_again |= k > 2500 && controller.taring();
  }
  EXPECT_EQ(count.news(), 0u);
  EXPECT_EQ(count.mallocs(), 0u);
  EXPECT_EQ(faults, kFaultNone);
  EXPECT_TRUE(tared_again);
  EXPECT_FALSE(controller.taring());
}

}  // namespace
}  // namespace mvdc
