// `virtual_dynamics` against closed-form mass-spring-damper responses, driven through the real path:
// a graph from inline YAML, a Controller, a fake robot and fake sensors. The constant force comes in
// through a `delayed_external_force` (no dead time, no filter, gain 1), so the node sees exactly the
// zero-order-hold force F on every period.
#include <cmath>
#include <complex>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "framework/graph_printer.h"
#include "tests/support/controller_fixtures.h"

namespace mvdc {
namespace {

using test::fake_robot;
using test::graph_from;
using test::vec;

// Closed-form response of M e'' + D e' + K e = F (scalar, F constant from t = 0) from e(0) = e0,
// e'(0) = v0. y = e - F/K obeys the free equation.
struct Exact {
  double e, de;
};
Exact msd_closed_form(double m, double d, double k, double f, double e0, double v0, double t) {
  const double wn = std::sqrt(k / m);
  const double zeta = d / (2.0 * std::sqrt(k * m));
  const double ess = f / k;
  const double y0 = e0 - ess;
  if (std::abs(zeta - 1.0) < 1e-9) {  // critically damped
    const double c = v0 + wn * y0;
    const double ex = std::exp(-wn * t);
    return {ess + ex * (y0 + c * t), ex * (c - wn * (y0 + c * t))};
  }
  if (zeta < 1.0) {  // underdamped
    const double wd = wn * std::sqrt(1.0 - zeta * zeta);
    const double s = zeta * wn;
    const double b = (v0 + s * y0) / wd;
    const double ex = std::exp(-s * t);
    const double y = ex * (y0 * std::cos(wd * t) + b * std::sin(wd * t));
    const double dy = ex * ((b * wd - s * y0) * std::cos(wd * t) - (y0 * wd + s * b) * std::sin(wd * t));
    return {ess + y, dy};
  }
  // overdamped
  const double root = std::sqrt(zeta * zeta - 1.0);
  const double r1 = -wn * (zeta - root), r2 = -wn * (zeta + root);
  const double a = (v0 - r2 * y0) / (r1 - r2), b = y0 - a;
  return {ess + a * std::exp(r1 * t) + b * std::exp(r2 * t), a * r1 * std::exp(r1 * t) + b * r2 * std::exp(r2 * t)};
}

constexpr double kX0 = 0.25;  // target position, m

std::string scalar_graph(double m, double d, double k, const char* integrator, double period) {
  return fmt::format(R"(
axes: [x]
control_period: {4:.17g}
nodes:
  target:
    type: target
    position: [{5:.17g}]
  vd:
    type: virtual_dynamics
    reference: target
    mass: {0:.17g}
    damping: {1:.17g}
    stiffness: {2:.17g}
    integrator: {3}
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: vd
    stiffness: 1000
)",
                     m, d, k, integrator, period, kX0);
}

struct Case {
  const char* name;
  double zeta;
  double force;  // N
  double e0;     // initial offset of the tool from the target, m
};

// Largest |e_k - e(k dt)| and |e'_k - e'(k dt)| over `seconds`, relative to the response's scale.
struct Errors {
  double e = 0.0, de = 0.0;
};
Errors run_against_closed_form(const Case& c, const char* integrator, double period, double seconds) {
  const double m = 2.0, k = 800.0;  // wn = 20 rad/s
  const double d = 2.0 * c.zeta * std::sqrt(k * m);
  auto graph = graph_from(scalar_graph(m, d, k, integrator, period));
  Controller controller(graph, 1);
  const RobotState robot = fake_robot(vec({kX0 + c.e0}));
  controller.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({c.force}));
  const int vd = test::node_index(*graph, "vd");
  const int target = test::node_index(*graph, "target");
  const double scale = std::max(std::abs(c.force / k), std::abs(c.e0));
  const double vscale = scale * std::sqrt(k / m);
  Errors err;
  const long steps = std::lround(seconds / period);
  for (long s = 1; s <= steps; ++s) {
    const ControlOutput& out = controller.step(robot, sensors, period);
    EXPECT_TRUE(out.ok());
    const Exact x = msd_closed_form(m, d, k, c.force, c.e0, 0.0, static_cast<double>(s) * period);
    const NodeMotion& motion = controller.motion(vd);
    const auto state = test::node_state(controller, "vd");
    // absolute x = x_ref + e, bitwise, with e the node's own state
    EXPECT_EQ(motion.x[0], controller.motion(target).x[0] + state[0]);
    err.e = std::max(err.e, std::abs(state[0] - x.e) / scale);
    err.de = std::max(err.de, std::abs(state[1] - x.de) / vscale);
  }
  return err;
}

const Case kCases[] = {
    {"underdamped_step", 0.2, 10.0, 0.0},
    {"critical_step", 1.0, 10.0, 0.0},
    {"overdamped_step", 3.0, 10.0, 0.0},
    {"underdamped_free", 0.2, 0.0, 0.01},
    {"critical_free", 1.0, 0.0, 0.01},
    {"overdamped_free", 3.0, 0.0, 0.01},
    {"underdamped_step_from_offset", 0.2, -4.0, 0.01},
};

class VirtualDynamicsClosedForm : public ::testing::TestWithParam<Case> {};

// Exact integrator: Phi = exp(A dt) and Gamma come from one Pade matrix exponential (relative error
// a few eps), and the recursion z(k+1) = Phi z(k) + Gamma F is stable, so the error at the sample
// instants of a ZOH constant force only accumulates rounding: about k * eps * scale after k steps.
// Over 2000 steps that is ~1e-13; measured 4e-15 .. 9e-14 (worst: overdamped step). Bound: 1e-12
// relative (position and velocity).
TEST_P(VirtualDynamicsClosedForm, ExactIntegratorMatchesAtSampleInstants) {
  const Errors err = run_against_closed_form(GetParam(), "exact", 0.001, 2.0);
  EXPECT_LT(err.e, 1e-12) << GetParam().name;
  EXPECT_LT(err.de, 1e-12) << GetParam().name;
  RecordProperty("relative_error_e", fmt::format("{:.3g}", err.e));
}

// Semi-implicit Euler is first-order: the global error is O(wn dt) of the response's scale. With
// wn = 20 rad/s, dt = 1 ms (wn dt = 0.02) the measured maximum over 1 s is 0.3-1.4 % of the scale
// (zeta 3 .. 0.2); bound 3 %. Measured ratio coarse/fine: 10.0 in every case. At dt = 0.1 ms the error must shrink about tenfold (first order): ratio in [7, 13].
TEST_P(VirtualDynamicsClosedForm, SemiImplicitEulerIsFirstOrder) {
  const Errors coarse = run_against_closed_form(GetParam(), "semi_implicit_euler", 0.001, 1.0);
  const Errors fine = run_against_closed_form(GetParam(), "semi_implicit_euler", 0.0001, 1.0);
  EXPECT_LT(coarse.e, 0.03) << GetParam().name;
  EXPECT_LT(coarse.de, 0.03) << GetParam().name;
  EXPECT_GT(coarse.e, 1e-4) << "suspiciously exact for a first-order method";
  const double ratio = coarse.e / fine.e;
  EXPECT_GT(ratio, 7.0) << GetParam().name << ": coarse " << coarse.e << ", fine " << fine.e;
  EXPECT_LT(ratio, 13.0) << GetParam().name << ": coarse " << coarse.e << ", fine " << fine.e;
  RecordProperty("relative_error_1ms", fmt::format("{:.3g}", coarse.e));
  RecordProperty("relative_error_0.1ms", fmt::format("{:.3g}", fine.e));
}

INSTANTIATE_TEST_SUITE_P(Responses, VirtualDynamicsClosedForm, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& param_info) {
                           return std::string(param_info.param.name);
                         });

// A chain target -> upper -> lower, each driven by its own gain of the sensed force. The lower node
// integrates its relative coordinate e = x_lower - x_upper on its own, so e does not depend on how the
// upper one moves; and x_lower = x_upper + e, bitwise.
TEST(VirtualDynamics, LowerNodeOfAChainMovesRelativeToItsReference) {
  auto make = [](double upper_gain) {
    return graph_from(fmt::format(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0.5, -0.5]
  upper:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 0.5
    integrator: exact
    virtual_forces:
      - type: delayed_external_force
        gain: {0}
  lower:
    type: virtual_dynamics
    reference: upper
    mass: 2
    stiffness: 300
    damping_ratio: 2
    integrator: exact
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: lower
    stiffness: 5000
)",
                                  upper_gain));
  };
  Controller still(make(0.0), 2), moving(make(3.0), 2);
  const RobotState robot = fake_robot(vec({0.5, -0.5}));
  still.reset(robot);
  moving.reset(robot);
  const int upper = test::node_index(still.graph(), "upper");
  const int lower = test::node_index(still.graph(), "lower");
  double upper_travel = 0.0;
  for (int s = 0; s < 1500; ++s) {
    const double t = s * 0.001;
    const SensorSignals sensors =
        test::sensors_with_force(vec({2.0 * std::sin(7.0 * t), 5.0 + 3.0 * std::cos(3.0 * t)}));
    still.step(robot, sensors, 0.001);
    moving.step(robot, sensors, 0.001);
    // the relative state is identical whatever the upper node does
    const auto es = test::node_state(still, "lower"), em = test::node_state(moving, "lower");
    ASSERT_EQ(std::memcmp(es.data(), em.data(), es.size() * sizeof(double)), 0) << "step " << s;
    // absolute = reference + relative, bitwise, position, velocity and acceleration
    const NodeMotion& up = moving.motion(upper);
    const NodeMotion& lo = moving.motion(lower);
    for (int a = 0; a < 2; ++a) {
      EXPECT_EQ(lo.x[a], up.x[a] + em[static_cast<std::size_t>(a)]);
      EXPECT_EQ(lo.dx[a], up.dx[a] + em[static_cast<std::size_t>(2 + a)]);
    }
    EXPECT_NEAR((lo.ddx - up.ddx - (still.motion(lower).ddx - still.motion(upper).ddx)).norm(), 0.0, 1e-9);
    upper_travel = std::max(upper_travel, (up.x - still.motion(upper).x).norm());
  }
  EXPECT_GT(upper_travel, 0.01) << "the upper node of the moving chain should move (m)";
}

// Full (non-diagonal) symmetric positive definite mass, damping and stiffness with the exact
// integrator, against an independent modal solution of z' = A z + B F (eigen-decomposition of the
// 4x4 state matrix, complex modes, no matrix exponential): z(t) = z_ss + V exp(L t) V^-1 (z0 - z_ss).
// The modal solution's own error is ~cond(V) eps; bound 1e-10 relative (measured 6e-15).
TEST(VirtualDynamics, FullMatricesWithExactIntegratorMatchModalSolution) {
  auto graph = graph_from(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0, 0]
  vd:
    type: virtual_dynamics
    reference: target
    mass: [[2, 0.3], [0.3, 1]]
    damping: [[20, 3], [3, 15]]
    stiffness: [[600, 100], [100, 400]]
    integrator: exact
    virtual_forces:
      - type: delayed_external_force
  impedance:
    type: impedance
    reference: vd
    stiffness: 5000
)");
  Eigen::Matrix2d m, d, k;
  m << 2, 0.3, 0.3, 1;
  d << 20, 3, 3, 15;
  k << 600, 100, 100, 400;
  const Eigen::Vector2d f(3.0, -7.0), e0(0.01, -0.02);
  Eigen::Matrix4d a = Eigen::Matrix4d::Zero();
  a.topRightCorner<2, 2>().setIdentity();
  a.bottomLeftCorner<2, 2>() = -m.inverse() * k;
  a.bottomRightCorner<2, 2>() = -m.inverse() * d;
  Eigen::EigenSolver<Eigen::Matrix4d> eig(a);
  const Eigen::Matrix4cd v = eig.eigenvectors();
  const Eigen::Vector4cd lambda = eig.eigenvalues();
  Eigen::Vector4d zss = Eigen::Vector4d::Zero();
  zss.head<2>() = k.inverse() * f;
  Eigen::Vector4d z0 = Eigen::Vector4d::Zero();
  z0.head<2>() = e0;
  const Eigen::Vector4cd c = v.inverse() * (z0 - zss).cast<std::complex<double>>();

  Controller controller(graph, 2);
  const RobotState robot = fake_robot(e0);
  controller.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({f[0], f[1]}));
  const double scale = std::max(zss.head<2>().norm(), e0.norm());
  double worst = 0.0;
  for (int s = 1; s <= 1000; ++s) {
    controller.step(robot, sensors, 0.001);
    const double t = s * 0.001;
    Eigen::Vector4cd modes = c;
    for (int i = 0; i < 4; ++i) modes[i] *= std::exp(lambda[i] * t);
    const Eigen::Vector4d z = zss + (v * modes).real();
    const auto state = test::node_state(controller, "vd");
    const Eigen::Vector2d e(state[0], state[1]);
    worst = std::max(worst, (e - z.head<2>()).norm() / scale);
  }
  EXPECT_LT(worst, 1e-10);
  RecordProperty("relative_error", fmt::format("{:.3g}", worst));
}

// The resolved damping D = 2 zeta sqrt(K M) per axis, as `mvdc graph` prints it and as the node
// reports it.
TEST(VirtualDynamics, DampingRatioResolvesToTwoZetaSqrtKM) {
  auto graph = graph_from(R"(
axes: [x, z]
nodes:
  target:
    type: target
    position: [0, 0]
  vd:
    type: virtual_dynamics
    reference: target
    mass: [2, 0.5]
    stiffness: [800, 200]
    damping_ratio: [0.5, 3]
  default_ratio:
    type: virtual_dynamics
    reference: vd
    mass: 4
    stiffness: 100
  impedance:
    type: impedance
    reference: default_ratio
    stiffness: 2500
    mass: 4
    damping_ratio: 2
)");
  const auto& nodes = graph->nodes();
  auto derived = [&](const char* name) {
    return nodes[static_cast<std::size_t>(test::node_index(*graph, name))].impl->derived_values();
  };
  // 2 * 0.5 * sqrt(800 * 2) = 40, 2 * 3 * sqrt(200 * 0.5) = 60
  ASSERT_EQ(derived("vd").size(), 1u);
  EXPECT_EQ(derived("vd")[0].first, "damping");
  EXPECT_EQ(derived("vd")[0].second, "diag(40, 60) N*s/m");
  // no damping given: zeta = 1, 2 * sqrt(100 * 4) = 40
  EXPECT_EQ(derived("default_ratio")[0].second, "diag(40, 40) N*s/m");
  // impedance: 2 * 2 * sqrt(2500 * 4) = 400
  EXPECT_EQ(derived("impedance")[0].second, "diag(400, 400) N*s/m");
  const std::string text = graph_to_text(*graph);
  EXPECT_NE(text.find("damping (resolved): diag(40, 60) N*s/m"), std::string::npos) << text;
  EXPECT_NE(text.find("damping_ratio: [0.5, 3]"), std::string::npos) << text;
}

// The resolved damping drives the dynamics: with zeta = 1 from damping_ratio the free response is
// the critically damped one (no overshoot of the reference; matches the closed form).
TEST(VirtualDynamics, DampingRatioGivesCriticalDampingInTheDynamics) {
  auto graph = graph_from(R"(
axes: [x]
nodes:
  target:
    type: target
    position: [0]
  vd:
    type: virtual_dynamics
    reference: target
    mass: 2
    stiffness: 800
    damping_ratio: 1
    integrator: exact
  impedance:
    type: impedance
    reference: vd
    stiffness: 1000
)");
  Controller controller(graph, 1);
  const RobotState robot = fake_robot(vec({0.02}));
  controller.reset(robot);
  const SensorSignals sensors = test::sensors_with_force(vec({0.0}));
  const double d = 2.0 * std::sqrt(800.0 * 2.0);
  for (int s = 1; s <= 500; ++s) {
    controller.step(robot, sensors, 0.001);
    const double e = test::node_state(controller, "vd")[0];
    EXPECT_GT(e, 0.0) << "critically damped: never crosses the reference";
    EXPECT_NEAR(e, msd_closed_form(2.0, d, 800.0, 0.0, 0.02, 0.0, s * 0.001).e, 1e-12 * 0.02);
  }
}

// `initial: reference` starts the virtual object on its reference, not at the tool.
TEST(VirtualDynamics, InitialReferenceStartsOnTheReference) {
  auto graph = graph_from(R"(
axes: [x]
nodes:
  target:
    type: target
    position: [0.3]
  vd:
    type: virtual_dynamics
    reference: target
    stiffness: 100
    initial: reference
  tool_start:
    type: virtual_dynamics
    reference: target
    stiffness: 100
  impedance:
    type: impedance
    reference: vd
    stiffness: 1000
)");
  Controller controller(graph, 1);
  controller.reset(fake_robot(vec({0.1})));
  EXPECT_EQ(controller.motion(test::node_index(*graph, "vd")).x[0], 0.3);
  EXPECT_EQ(controller.motion(test::node_index(*graph, "tool_start")).x[0], 0.1);
  EXPECT_EQ(test::node_state(controller, "vd")[0], 0.0);
}

}  // namespace
}  // namespace mvdc
