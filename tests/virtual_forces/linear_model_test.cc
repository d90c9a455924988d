// The capabilities the built-in types declare (framework/linear_model.h): each node's and force's
// linear model at an operating point, with the values the analysis builds its loop from, the
// force a force_error_integral regulates, and how `mvdc graph` prints them.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/graph_printer.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::graph_from;

const char* kGraph = R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  approach:
    type: virtual_dynamics
    reference: target
    mass: 2
    stiffness: 800
    damping_ratio: [1, 0.5]
    virtual_forces:
      - type: proximity
        direction: [0, -1]
        range: 0.05
        damping: 400
  force_control:
    type: virtual_dynamics
    reference: approach
    stiffness: 500
    virtual_forces:
      - type: force_error_integral
        gain: [0, 20]
        desired_force: [0, 10]
        enable_above: 1
        disable_below: 0.5
  admittance:
    type: virtual_dynamics
    reference: force_control
    stiffness: 500
    virtual_forces:
      - type: delayed_external_force
        dead_time: 0.002
        cutoff_frequency: 50
        gain: [1, 2]
  impedance:
    type: impedance
    reference: admittance
    stiffness: 5000
    damping_ratio: 1
    posture_stiffness: 10
)";

const GraphNode& node(const Graph& g, const std::string& name) {
  for (const GraphNode& n : g.nodes())
    if (n.name == name) return n;
  throw std::runtime_error("no node " + name);
}

ForceOperatingPoint at(const AxisVector& force, const std::vector<double>& proximity,
                       const ForceLinearModel* previous = nullptr) {
  return ForceOperatingPoint{force, proximity, 0.001, previous};
}

const std::vector<double> kNoReading(kMaxProximityChannels, std::numeric_limits<double>::infinity());

TEST(LinearModel, NodesDeclareTheirResolvedDynamics) {
  auto graph = graph_from(kGraph);
  const auto target = node(*graph, "target").impl->linear_model();
  ASSERT_TRUE(target);
  EXPECT_EQ(target->kind, NodeLinearModel::Kind::kFixedPoint);
  EXPECT_DOUBLE_EQ(target->position[1], -0.505);
  const auto approach = node(*graph, "approach").impl->linear_model();
  ASSERT_TRUE(approach);
  EXPECT_EQ(approach->kind, NodeLinearModel::Kind::kMassSpringDamper);
  EXPECT_DOUBLE_EQ(approach->mass(0, 0), 2.0);
  EXPECT_DOUBLE_EQ(approach->stiffness(1, 1), 800.0);
  // D = 2 zeta sqrt(K M): 2 * 1 * 40 = 80 and 2 * 0.5 * 40 = 40, from the node's own resolution
  EXPECT_DOUBLE_EQ(approach->damping(0, 0), 80.0);
  EXPECT_DOUBLE_EQ(approach->damping(1, 1), 40.0);
  const auto impedance = node(*graph, "impedance").impl->linear_model();
  ASSERT_TRUE(impedance);
  EXPECT_EQ(impedance->kind, NodeLinearModel::Kind::kTaskImpedance);
  EXPECT_DOUBLE_EQ(impedance->stiffness(1, 1), 5000.0);
  EXPECT_NEAR(impedance->damping(1, 1), 2.0 * std::sqrt(5000.0), 1e-12);
  // the joint-space terms are declared (the joint-space arm model uses them)
  EXPECT_DOUBLE_EQ(impedance->posture_stiffness, 10.0);
  EXPECT_DOUBLE_EQ(impedance->posture_damping, 0.0);
  EXPECT_DOUBLE_EQ(impedance->orientation_stiffness, 0.0);
  EXPECT_TRUE(impedance->notes.empty());
}

TEST(LinearModel, ForceErrorIntegralSwitchesOnAtContactAndStaysOnWithHysteresis) {
  auto graph = graph_from(kGraph);
  const VirtualForce& f = *node(*graph, "force_control").forces[0].impl;
  const auto off = f.linear_model(at(AxisVector(Eigen::Vector2d(0, 0.8)), kNoReading));
  ASSERT_TRUE(off);
  EXPECT_EQ(off->states(), 0);  // below enable_above: off
  const auto on = f.linear_model(at(AxisVector(Eigen::Vector2d(0, 2.0)), kNoReading));
  ASSERT_TRUE(on);
  ASSERT_EQ(on->states(), 1);  // z only (gain 0 on x)
  EXPECT_EQ(on->state_axis[0], 1);
  EXPECT_DOUBLE_EQ(on->Bs(0, 1), 20.0);  // I' = k_i (s - F_d)
  EXPECT_DOUBLE_EQ(on->c[0], -20.0 * 10.0);
  EXPECT_DOUBLE_EQ(on->Bsd(0, 1), 20.0 * 0.001);  // I += k_i (s - F_d) dt
  EXPECT_DOUBLE_EQ(on->Ad(0, 0), 1.0);
  EXPECT_DOUBLE_EQ(on->C(1, 0), 1.0);
  // 0.8 N is below enable_above but above disable_below: on stays on, off stays off
  EXPECT_EQ(f.linear_model(at(AxisVector(Eigen::Vector2d(0, 0.8)), kNoReading, &*on))->states(), 1);
  EXPECT_EQ(f.linear_model(at(AxisVector(Eigen::Vector2d(0, 0.4)), kNoReading, &*on))->states(), 0);
  const auto regulation = f.regulation();
  ASSERT_TRUE(regulation);
  EXPECT_DOUBLE_EQ(regulation->desired_force[1], 10.0);
  EXPECT_EQ(regulation->parameter, "desired_force");
}

TEST(LinearModel, DelayedExternalForceIsItsDelayFilterAndGain) {
  auto graph = graph_from(kGraph);
  const VirtualForce& f = *node(*graph, "admittance").forces[0].impl;
  const auto m = f.linear_model(at(AxisVector::Zero(2), kNoReading));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->dead_time_samples, 2);
  ASSERT_EQ(m->states(), 2);
  const double tau = 1.0 / (2.0 * M_PI * 50.0);
  EXPECT_NEAR(m->A(0, 0), -1.0 / tau, 1e-9 / tau);
  EXPECT_NEAR(m->Ad(0, 0), std::exp(-0.001 / tau), 1e-12);
  EXPECT_DOUBLE_EQ(m->C(1, 1), 2.0);
  EXPECT_FALSE(f.regulation());
}

TEST(LinearModel, ProximityIsHalfItsDampingAtTheReadingAlongItsDirection) {
  auto graph = graph_from(kGraph);
  const VirtualForce& f = *node(*graph, "approach").forces[0].impl;
  std::vector<double> reading = kNoReading;
  reading[0] = 0.025;  // halfway into the range: c = 400 (1 - 0.5)^2 = 100
  const auto m = f.linear_model(at(AxisVector::Zero(2), reading));
  ASSERT_TRUE(m);
  EXPECT_EQ(m->states(), 0);
  EXPECT_DOUBLE_EQ(m->Dv(1, 1), -50.0);
  EXPECT_DOUBLE_EQ(m->Dv(0, 0), 0.0);
  EXPECT_DOUBLE_EQ(f.linear_model(at(AxisVector::Zero(2), kNoReading))->Dv(1, 1), 0.0);  // no reading: no brake
}

TEST(LinearModel, GraphListingPrintsTheCapabilities) {
  auto graph = graph_from(kGraph);
  const std::string text = graph_to_text(*graph);
  EXPECT_NE(
      text.find(
          "1. target (target, source)\n     position: [0.5, -0.505] m\n     capabilities: linear model (fixed point)"),
      std::string::npos)
      << text;
  EXPECT_NE(text.find("capabilities: linear model (mass-spring-damper)"), std::string::npos) << text;
  EXPECT_NE(text.find("capabilities: linear model (task impedance)"), std::string::npos) << text;
  EXPECT_NE(text.find("       capabilities: linear model; regulates the force on z to 10 N\n"), std::string::npos)
      << text;
  EXPECT_EQ(std::string(node_role_name(NodeRole::kVirtual)), "virtual");
}

}  // namespace
}  // namespace mvdc
