// The position interface in the analysis (docs/analysis.md, "Position-servoed arms"): the
// joint_position_command's declared model, the static equilibrium where the servo's stiffness holds
// the contact force (graphs/tasks/position_interface.yaml's header: the tool 0.2 mm into the
// workpiece, the command 0.844 mm (30 Hz) / 0.304 mm (50 Hz) below it), the free-space poles of
// the servo, the command and the Padé approximant in closed form, and the predicted margins
// against the simulated boundaries (3 s runs without sensor noise, the verdict of
// analysis/stability_map.h).
#include <algorithm>
#include <cmath>
#include <complex>
#include <cstdio>
#include <numbers>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "analysis/analyze.h"
#include "analysis/stability_map.h"
#include "framework/graph_printer.h"
#include "runner/closed_loop.h"
#include "scenario/scenario.h"
#include "tests/analysis/decay_rate.h"

namespace mvdc::analysis {
namespace {

using cd = std::complex<double>;

const std::string kPlanar = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/position_interface.yaml";
const std::string kPanda = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/panda_position_interface.yaml";

// The paper's gains (zeta = 3 in both layers) on the 50 Hz servo.
const std::vector<std::string> kPaperGains = {"controller.nodes.force_control.damping_ratio=3",
                                              "controller.nodes.admittance.damping_ratio=3"};

sim::ScenarioCase load(const std::string& file, const std::string& c, std::vector<std::string> sets = {}) {
  sim::ScenarioOptions o;
  if (!c.empty()) o.cases = {c};
  sets.push_back("sensors.force.noise_std=0");
  o.sets = parse_set_arguments(sets);
  return sim::load_scenario(file, o).front();
}

sim::ScenarioCase with_dead_time(const std::string& c, double dead_time, std::vector<std::string> sets = {}) {
  sets.push_back(fmt::format("sensors.force.dead_time={:.9g}", dead_time));
  return load(kPlanar, c, sets);
}

// Whether every expected root is among `roots` (relative 1e-6).
void expect_roots(const Eigen::VectorXcd& roots, const std::vector<cd>& expected, const char* what) {
  for (const cd& e : expected) {
    double best = 1e300;
    for (Eigen::Index i = 0; i < roots.size(); ++i) best = std::min(best, std::abs(roots[i] - e));
    EXPECT_LT(best, 1e-6 * std::abs(e)) << what << ": no root near " << e;
  }
}

TEST(PositionServoAnalysis, TheCommandDeclaresItsGainAndDamping) {
  const sim::ScenarioCase c = load(kPlanar, "servo_30hz");
  const GraphNode* command = nullptr;
  for (const GraphNode& g : c.graph->nodes())
    if (g.name == "command") command = &g;
  ASSERT_NE(command, nullptr);
  const auto model = command->impl->linear_model();
  ASSERT_TRUE(model.has_value());
  EXPECT_EQ(model->kind, NodeLinearModel::Kind::kJointPositionCommand);
  EXPECT_EQ(model->command_gain, AxisVector::Constant(2, 200.0));
  EXPECT_DOUBLE_EQ(model->dls_damping, 0.01);
  ASSERT_EQ(model->notes.size(), 1u);  // the limits are clamps
  EXPECT_EQ(node_capabilities(*command->impl), "linear model (joint position command)");
}

// The command rests where the admittance is (x_c = x_ref) and the servo's stiffness at the tool,
// K_s = w^2 (J M^-1 J^T)^-1, holds the 10 N: the tool 10 N / 50 000 N/m = 0.2 mm into the
// workpiece, x_c (J M^-1 J^T)_zz 10 N / w^2 below the tool (Lambda_z = 1/3 kg at this pose).
TEST(PositionServoAnalysis, TheServosStiffnessHoldsTheContactForce) {
  struct Case {
    const char* name;
    double bandwidth, deflection_mm;  // Hz; the header's x_c below the tool
  };
  for (const Case& k : {Case{"servo_30hz", 30.0, 0.844}, Case{"servo_50hz", 50.0, 0.304}}) {
    const LinearizedCase l = linearize(load(kPlanar, k.name));
    const OperatingPoint& op = l.op;
    EXPECT_NEAR(op.contact_force[1], 10.0, 1e-9) << k.name;
    EXPECT_NEAR(op.contact_force[0], 0.0, 1e-9) << k.name;
    EXPECT_NEAR(op.penetration, 10.0 / 50000.0, 1e-12) << k.name;
    EXPECT_NEAR(op.tool_position[1], -0.5002, 1e-12) << k.name;
    EXPECT_NEAR(op.inverse_task_inertia(1, 1), 3.0, 2e-3) << k.name;  // 1 / Lambda_z
    const double w = 2.0 * std::numbers::pi * k.bandwidth;
    ASSERT_EQ(op.command_position.size(), 2) << k.name;
    const double below = op.tool_position[1] - op.command_position[1];  // m
    EXPECT_NEAR(below, 10.0 * op.inverse_task_inertia(1, 1) / (w * w), 1e-12) << k.name;
    EXPECT_NEAR(below * 1e3, k.deflection_mm, 5e-4) << k.name;
    EXPECT_NEAR(op.tool_position[0], op.command_position[0], 1e-6) << k.name;
    // K_s along the normal: Lambda_z w^2 (11 840 N/m at 30 Hz, 32 900 N/m at 50 Hz)
    const double normal = 1.0 / op.servo_stiffness.inverse()(1, 1);
    EXPECT_NEAR(normal, w * w / op.inverse_task_inertia(1, 1), 1e-6 * normal) << k.name;
    std::printf("[ servo ] %s: tool %.3f mm into the workpiece, command %.4f mm below it, K_s %.0f N/m\n", k.name,
                op.penetration * 1e3, below * 1e3, normal);
  }
}

// In free space (the target above the workpiece) nothing feeds back, and the continuous loop's
// poles are each part's own: the servo's -zeta w +- j w sqrt(1 - zeta^2) (one pair per joint), the
// command's -k s_i^2 / (s_i^2 + lambda^2) (s_i^2 the eigenvalues of J J^T), the Padé approximant
// of the servo's 3 ms, roots of 1 + a s + b s^2 (a = T/2, b = T^2/12; per axis); the sampled
// loop's command is 1 - dt k s_i^2 / (s_i^2 + lambda^2) and its servo the simulator's step.
TEST(PositionServoAnalysis, FreeSpacePolesAreTheServosTheCommandsAndThePades) {
  const sim::ScenarioCase c = load(kPlanar, "servo_30hz", {"controller.nodes.target.position=[0.5, -0.45]"});
  const LinearizedCase l = linearize(c);
  ASSERT_TRUE(l.op.object.empty());
  const double w = 2.0 * std::numbers::pi * 30.0, zeta = 0.7, k = 200.0, lambda = 0.01, T = 0.003;
  const Eigen::MatrixXd J = l.loop.task_rows.block(0, 0, 2, 2);  // dx = J dq at the pose
  const Eigen::VectorXd s2 = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(J * J.transpose()).eigenvalues();
  const cd servo(-zeta * w, w * std::sqrt(1.0 - zeta * zeta));
  const double a = T / 2.0, b = T * T / 12.0;
  const cd pade = (cd(-a, 0.0) + std::sqrt(cd(a * a - 4.0 * b, 0.0))) / (2.0 * b);
  std::vector<cd> expected = {servo, std::conj(servo), pade, std::conj(pade)};
  for (Eigen::Index i = 0; i < 2; ++i) expected.push_back(-k * s2[i] / (s2[i] + lambda * lambda));
  const Eigen::VectorXcd poles = Eigen::EigenSolver<Eigen::MatrixXd>(l.loop.A).eigenvalues();
  expect_roots(poles, expected, "continuous");
  // each pair twice (two joints, two axes)
  int servo_poles = 0, pade_poles = 0;
  for (Eigen::Index i = 0; i < poles.size(); ++i) {
    servo_poles += std::abs(poles[i] - servo) < 1e-6 * w;
    pade_poles += std::abs(poles[i] - pade) < 1e-6 * std::abs(pade);
  }
  EXPECT_EQ(servo_poles, 2);
  EXPECT_EQ(pade_poles, 2);
  const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(l.loop.Phi).eigenvalues();
  expect_roots(z,
               {1.0 - c.control_period * k * s2[0] / (s2[0] + lambda * lambda),
                1.0 - c.control_period * k * s2[1] / (s2[1] + lambda * lambda)},
               "sampled");
  // the servo as the simulator steps it (torque held, semi-implicit Euler, M cancelling): per joint
  // dq+ = dq + dt (-w^2 q - 2 zeta w dq), q+ = q + dt dq+
  const double h = c.control_period;
  Eigen::Matrix2d servo_step;
  servo_step << 1.0 - h * h * w * w, h * (1.0 - 2.0 * zeta * w * h), -h * w * w, 1.0 - 2.0 * zeta * w * h;
  const Eigen::Vector2cd servo_z = Eigen::EigenSolver<Eigen::Matrix2d>(servo_step).eigenvalues();
  expect_roots(z, {servo_z[0], servo_z[1]}, "sampled servo");
  // without a servo dead time there is no Padé
  const LinearizedCase none = linearize(load(
      kPlanar, "servo_30hz", {"controller.nodes.target.position=[0.5, -0.45]", "robot.position_servo.dead_time=0"}));
  EXPECT_EQ(none.loop.A.rows(), l.loop.A.rows() - 4);
  expect_roots(Eigen::EigenSolver<Eigen::MatrixXd>(none.loop.A).eigenvalues(), {servo, std::conj(servo)}, "no delay");
}

bool unstable_at(const std::string& c, double dead_time, const std::vector<std::string>& sets = {}) {
  return simulate_and_judge(with_dead_time(c, dead_time, sets)).unstable();
}

// The predicted margins of the sampled loop against the simulated boundaries on the 1 ms grid
// (mvdc stability-map --param case=servo_30hz,servo_50hz --delay 0:0.03:0.001 --simulate): each
// prediction inside its bracket; the verdict at the configured 10 ms as the file's header says
// (the 30 Hz servo holds, the 50 Hz one with the paper's gains rings).
TEST(PositionServoAnalysis, PredictedMarginsAgreeWithTheSimulatedBoundary) {
  struct Bracket {
    const char* name;
    bool paper_gains;
    double stable, unstable;  // s
    bool holds_at_10ms;
  };
  for (const Bracket& b :
       {Bracket{"servo_30hz", false, 0.013, 0.014, true}, Bracket{"servo_50hz", false, 0.014, 0.015, true},
        Bracket{"servo_50hz", true, 0.005, 0.006, false}}) {
    const std::vector<std::string> sets = b.paper_gains ? kPaperGains : std::vector<std::string>{};
    const std::string label = std::string(b.name) + (b.paper_gains ? " (paper gains)" : "");
    const AnalysisReport r = analyze_case(with_dead_time(b.name, 0.01, sets));
    ASSERT_EQ(r.sampled.kind, DelayMargin::Kind::kFinite) << label;
    EXPECT_GT(r.sampled.margin, b.stable) << label;
    EXPECT_LT(r.sampled.margin, b.unstable) << label;
    EXPECT_EQ(r.configured_stable, b.holds_at_10ms) << label;
    EXPECT_FALSE(unstable_at(b.name, b.stable, sets)) << label << ": oscillates at " << b.stable;
    EXPECT_TRUE(unstable_at(b.name, b.unstable, sets)) << label << ": still stable at " << b.unstable;
    EXPECT_EQ(unstable_at(b.name, 0.01, sets), !b.holds_at_10ms) << label << " at 10 ms";
    std::printf("[ servo ] %s: predicted %.2f ms (continuous %.2f ms), simulated boundary %.0f..%.0f ms\n",
                label.c_str(), r.sampled.margin * 1e3, r.continuous.margin * 1e3, b.stable * 1e3, b.unstable * 1e3);
  }
}

// Just below the boundary the loop is linear: at 13 ms on the 30 Hz servo the simulated envelope
// decays from the middle to the last third of the window by the factor the sampled model's spectral
// radius gives over that time (x0.642 per second simulated, x0.644 predicted: the servo's dead time,
// ZOH torque and the command's step as the code runs them).
TEST(PositionServoAnalysis, DecayRateBelowTheBoundaryIsTheModels) {
  const sim::ScenarioCase c = with_dead_time("servo_30hz", 0.013);
  SimulatedVerdict v;
  const auto [simulated, predicted] = decay_rates(c, v);
  ASSERT_FALSE(v.unstable());
  std::printf("[ servo ] servo_30hz at 13 ms: envelope x%.3f per second simulated, x%.3f predicted\n", simulated,
              predicted);
  EXPECT_NEAR(simulated, predicted, 0.01);
}

// The Panda through its servo: the same statics in joint space (a redundant J: K_s =
// w^2 (J M^-1 J^T)^-1 on x, y, z), 10 N held with the tool 1 mm into the 10 kN/m workpiece.
TEST(PositionServoAnalysis, PandaStaticsInJointSpace) {
  const LinearizedCase l = linearize(load(kPanda, ""));
  const OperatingPoint& op = l.op;
  EXPECT_NEAR(op.contact_force[2], 10.0, 1e-9);
  EXPECT_NEAR(op.penetration, 1e-3, 1e-12);
  const double w = 2.0 * std::numbers::pi * 30.0;
  const AxisVector deflection = op.servo_stiffness.inverse() * op.contact_force;
  EXPECT_NEAR((op.tool_position - op.command_position - deflection).cwiseAbs().maxCoeff(), 0.0, 1e-12);
  EXPECT_NEAR(deflection[2], 10.0 * op.inverse_task_inertia(2, 2) / (w * w), 1e-12);
  // the pose is the one the command's differential IK takes the arm to: the simulated one after
  // the 3 s run (the start-orientation pose of an impedance is 0.1 rad away)
  const sim::ScenarioCase c = load(kPanda, "");
  sim::ClosedLoop loop(c);
  loop.run();
  const JointVector& q = loop.robot().q;
  ASSERT_EQ(q.size(), op.joint_positions.size());
  const double off = (q - op.joint_positions).cwiseAbs().maxCoeff();
  std::printf("[ servo ] panda: the analysed pose is %.2e rad from the simulated one\n", off);
  EXPECT_LT(off, 2e-4);
}

// Its margin (the sensor's 5 ms low-pass, Gaz et al.'s friction as joint damping) against 12 s
// runs on the 1 ms grid (docs/analysis.md's agreement table): 10.63 ms predicted, 10..11 ms simulated.
TEST(PositionServoAnalysis, PandaMarginAgreesWithTheSimulatedBoundary) {
  auto at = [](double dead_time) {
    return load(kPanda, "", {fmt::format("sensors.force.dead_time={:.9g}", dead_time), "duration=12"});
  };
  const AnalysisReport r = analyze_case(at(0.005));
  ASSERT_EQ(r.sampled.kind, DelayMargin::Kind::kFinite);
  EXPECT_GT(r.sampled.margin, 0.010);
  EXPECT_LT(r.sampled.margin, 0.011);
  EXPECT_TRUE(r.configured_stable);
  EXPECT_FALSE(simulate_and_judge(at(0.010)).unstable());
  EXPECT_TRUE(simulate_and_judge(at(0.011)).unstable());
  std::printf("[ servo ] panda: predicted %.2f ms (continuous %.2f ms), simulated boundary 10..11 ms\n",
              r.sampled.margin * 1e3, r.continuous.margin * 1e3);
}

}  // namespace
}  // namespace mvdc::analysis
