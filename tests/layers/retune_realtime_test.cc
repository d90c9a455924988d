// Real-time: retuning allocates nothing. Gains set at once and ramped (every period writes the
// interpolated value to its node, which recomputes its damping and, for the exact integrator, its
// per-axis discretization), counted by the counting allocator (its own executable).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "tests/support/controller_fixtures.h"
#include "tests/support/counting_allocator.h"
#include "tests/support/point_mass_press.h"

namespace mvdc {
namespace {

using test::graph_from;
using test::vec;

std::string graph_yaml(const char* integrator) {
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
    stiffness: 500
    damping_ratio: 3
    integrator: {0}
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
        desired_force: [0, 10]
        enable_above: 1
  admittance:
    type: virtual_dynamics
    reference: force_control
    stiffness: 500
    damping_ratio: 3
    integrator: {0}
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    acceleration_feedforward: true
)",
                     integrator);
}

class RetuneRealtime : public ::testing::TestWithParam<const char*> {};

TEST_P(RetuneRealtime, RetuningAndRampingAllocateNothing) {
  auto graph = graph_from(graph_yaml(GetParam()));
  Controller c(graph, 2);
  test::PointMassOnFloor arm(vec({0.5, -0.45}), 1.0 / 3.0, -0.5, 50000.0, 0.0, 10);
  c.reset(arm.robot());
  const InputId ids[] = {c.input_id("admittance.stiffness"), c.input_id("admittance.damping_ratio"),
                         c.input_id("admittance.mass"),      c.input_id("admittance.damping"),
                         c.input_id("impedance.stiffness"),  c.input_id("impedance.damping_ratio")};
  const double values[][2] = {{1000, 1000}, {1.5, 1.5}, {2, 2}, {80, 80}, {6000, 6000}, {0.8, 0.8}};
  const double bad[] = {-1, 1};
  const test::AllocationCount count;
  int set_ok = 0;
  for (int step = 1; step <= 1500; ++step) {
    if (step == 200) set_ok += c.set_input(ids[0], values[0]) && c.set_input(ids[1], values[1]);
    if (step == 400) set_ok += c.set_input(ids[2], values[2], 0.2) && c.set_input(ids[4], values[4], 0.2);
    if (step == 700) set_ok += c.set_input(ids[3], values[3], 0.1) && c.set_input(ids[5], values[5], 0.3);
    if (step == 1000) set_ok += !c.set_input(ids[0], bad, 0.05);  // refused by set_input (its bound), counted
    const ControlOutput& out = c.step(arm.robot(), arm.sensors(), 0.001);
    if (!out.ok()) ADD_FAILURE() << "fault at step " << step;
    arm.advance(out.torque, 0.001);
  }
  EXPECT_EQ(count.news(), 0u);
  EXPECT_EQ(count.mallocs(), 0u);
  EXPECT_EQ(set_ok, 4);
  EXPECT_EQ(c.rejected_inputs(), 1u);
}

INSTANTIATE_TEST_SUITE_P(Integrators, RetuneRealtime, ::testing::Values("semi_implicit_euler", "exact"));

}  // namespace
}  // namespace mvdc
