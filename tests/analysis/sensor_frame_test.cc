// The analysis on a rotated task frame (the model is the world model rotated; graphs/tasks/
// inclined.yaml against its simulated boundary) and with the wrist sensor's chain (its dead time
// and low-pass, the tool's inertial force, the conditioning's low_pass and deadband;
// graphs/paper/panda_wrist_sensor.yaml against its simulated boundary).
#include <sys/wait.h>

#include <cmath>
#include <complex>
#include <cstdlib>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/LU>

#include "analysis/analyze.h"
#include "analysis/stability_map.h"
#include "scenario/scenario.h"
#include "tests/runner/load_case.h"
#include "tests/runner/test_paths.h"

namespace mvdc::analysis {
namespace {

using test::source_path;
using cd = std::complex<double>;

bool has_note(const LinearizedCase& l, const std::string& text) {
  for (const auto& n : l.notes)
    if (n.find(text) != std::string::npos) return true;
  return false;
}

// inclined.yaml's plane and arm with a graph that is the same on every axis (no integral: its
// gain is per axis), once on the world axes and once on the task frame aligned with the plane.
std::string isotropic_scenario(const std::string& frame, double x, double z) {
  return fmt::format(R"(duration: 3.0
robot:
  type: planar_2link
  link_lengths: [0.5, 0.5]
  link_masses: [1.0, 1.0]
  tip_radius: 0.005
  gravity_compensation: true
  initial_tool_position: [0.517101, -0.453015]
environment:
  objects:
    incline:
      type: plane
      normal: [0.3420201433256687, 0.0, 0.9396926207859084]
      offset: -0.2988362387301199
      stiffness: 50000
      damping: 20
sensors:
  force:
    dead_time: 0.01
controller:
  axes: [x, z]
  control_period: 0.001
{}  nodes:
    target:
      type: target
      position: [{:.17g}, {:.17g}]
    admittance:
      type: virtual_dynamics
      reference: target
      mass: 1
      stiffness: 500
      damping_ratio: 1.5
      virtual_forces:
        - type: delayed_external_force
    impedance:
      type: impedance
      reference: admittance
      stiffness: 5000
      damping_ratio: 1
)",
                     frame, x, z);
}

// Every state of this graph is a block of the two axes (tool, sensor, each layer's e and de), so
// the task-frame model is T (world model) T^T with T = diag(S^T, S^T, ...).
TEST(TaskFrameAnalysis, TheModelOnARotatedFrameIsTheWorldModelRotated) {
  test::TempDir dir;
  const std::string rotated = dir / "rotated.yaml", world = dir / "world.yaml";
  // the target 5 mm inside the plane along its normal, on the task frame
  std::ofstream(rotated) << isotropic_scenario("  task_frame: {rotation_axis: [0, 1, 0], rotation_angle: 20}\n",
                                               0.640856, -0.303836);
  const sim::ScenarioCase rc = test::load_case(rotated);
  const TaskFrame& frame = rc.graph->task_frame();
  ASSERT_TRUE(frame.rotated);
  const Eigen::MatrixXd S = frame.on_axes;
  const AxisVector x0 = frame.to_world(AxisVector(Eigen::Vector2d(0.640856, -0.303836)));
  std::ofstream(world) << isotropic_scenario("", x0[0], x0[1]);
  const AnalysisReport r = analyze_case(rc);
  const AnalysisReport w = analyze_case(test::load_case(world));

  // the operating point: the same place and force, on the task axes
  EXPECT_EQ(r.lin.op.object, "incline");
  EXPECT_LT((r.lin.op.tool_position - S.transpose() * w.lin.op.tool_position).norm(), 1e-12);
  EXPECT_LT((r.lin.op.contact_force - S.transpose() * w.lin.op.contact_force).norm(), 1e-9);
  EXPECT_LT((r.lin.op.normal - Eigen::Vector2d(0.0, 1.0)).norm(), 1e-12);  // task z is the plane's normal
  EXPECT_NEAR(r.lin.op.penetration, w.lin.op.penetration, 1e-15);
  EXPECT_LT((r.lin.op.joint_positions - w.lin.op.joint_positions).norm(), 1e-12);
  // the arm's inverse inertia S^T (J M^-1 J^T) S
  const Eigen::MatrixXd& Lr = r.lin.op.inverse_task_inertia;
  EXPECT_LT((Lr - S.transpose() * w.lin.op.inverse_task_inertia * S).cwiseAbs().maxCoeff(), 1e-12 * Lr.norm());
  // the loop's matrices, continuous and sampled
  const LinearLoop& a = r.lin.loop;
  const LinearLoop& b = w.lin.loop;
  ASSERT_EQ(a.Phi.rows(), b.Phi.rows());
  ASSERT_EQ(a.A.rows(), b.A.rows());
  auto blocks = [&](Eigen::Index size) {
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(size, size);
    for (Eigen::Index k = 0; k < size; k += 2) T.block(k, k, 2, 2) = S.transpose();
    return T;
  };
  const Eigen::MatrixXd Tc = blocks(a.A.rows()), Td = blocks(a.Phi.rows());
  auto close = [](const Eigen::MatrixXd& x, const Eigen::MatrixXd& y) {
    return (x - y).cwiseAbs().maxCoeff() / std::max(1.0, y.cwiseAbs().maxCoeff());
  };
  EXPECT_LT(close(a.A, Tc * b.A * Tc.transpose()), 1e-12);
  EXPECT_LT(close(a.B, Tc * b.B * S), 1e-12);
  EXPECT_LT(close(a.C, S.transpose() * b.C * Tc.transpose()), 1e-12);
  EXPECT_LT(close(a.Phi, Td * b.Phi * Td.transpose()), 1e-12);
  EXPECT_LT(close(a.Gamma, Td * b.Gamma * S), 1e-12);
  EXPECT_LT(close(a.Cd, S.transpose() * b.Cd * Td.transpose()), 1e-12);
  // hence the same margins (found by bisection on the same loop)
  ASSERT_EQ(r.sampled.kind, DelayMargin::Kind::kFinite);
  EXPECT_NEAR(r.sampled.margin, w.sampled.margin, 1e-9);
  EXPECT_NEAR(r.continuous.margin, w.continuous.margin, 1e-9);
  // on the task axes only the normal carries the force back
  EXPECT_FALSE(r.axes[0].force_loop);
  EXPECT_TRUE(r.axes[1].force_loop);
}

// graphs/tasks/inclined.yaml (it was refused before): the predicted margin against its simulated
// boundary, 21..22 ms (the first oscillating delay on a 1 ms grid is the one above the margin).
TEST(TaskFrameAnalysis, InclinedScenarioMatchesItsSimulatedBoundary) {
  const std::string file = source_path("graphs/tasks/inclined.yaml");
  const AnalysisReport r = analyze_case(test::load_case(file));
  EXPECT_NEAR(r.lin.op.tool_position[0], 0.640856, 1e-9);  // the target's task x: held along the plane
  EXPECT_NEAR(r.lin.op.contact_force[1], 10.0, 1e-9);      // the integral holds F_d along the normal
  EXPECT_NEAR(r.lin.op.contact_force[0], 0.0, 1e-9);
  EXPECT_NEAR(r.lin.op.penetration, 10.0 / 50000.0, 1e-12);
  ASSERT_EQ(r.sampled.kind, DelayMargin::Kind::kFinite);
  EXPECT_GT(r.sampled.margin, 0.021);  // 21.68 ms
  EXPECT_LT(r.sampled.margin, 0.022);
  EXPECT_TRUE(r.configured_stable);  // 10 ms, as the scenario claims
  const SimulatedVerdict below = simulate_and_judge(test::load_case(file, {"sensors.force.dead_time=0.021"}));
  const SimulatedVerdict above = simulate_and_judge(test::load_case(file, {"sensors.force.dead_time=0.022"}));
  EXPECT_EQ(below.kind, SimulatedVerdict::Kind::kStable) << below.reason;
  EXPECT_EQ(above.kind, SimulatedVerdict::Kind::kUnstable) << above.reason;
}

// A trajectory without `start` starts at the tool at the reset, which its node sees on the task
// axes: --at time:0 holds it there, S^T p0 (p0 the world start, 5 cm above the plane: free space).
TEST(TaskFrameAnalysis, ATrajectoryStartsAtTheToolOnTheTaskAxes) {
  test::TempDir dir;
  std::string text = test::read_text(source_path("graphs/tasks/inclined.yaml"));
  const std::string fixed = "      type: target\n      position: [0.640856, -0.303836]";
  ASSERT_NE(text.find(fixed), std::string::npos);
  text.replace(text.find(fixed), fixed.size(),
               "      type: trajectory\n      interpolation: linear\n      waypoints:\n"
               "        - {position: [0.640856, -0.303836], time: 1.0}");
  const std::string file = dir / "inclined_path.yaml";
  std::ofstream(file) << text;
  const sim::ScenarioCase c = test::load_case(file);
  const AnalysisReport r = analyze_case(c, parse_analysis_point("time:0"));
  EXPECT_TRUE(r.lin.op.object.empty());  // in free space
  const AxisVector start = c.graph->task_frame().to_task(AxisVector(Eigen::Vector2d(0.517101, -0.453015)));
  EXPECT_LT((r.lin.op.tool_position - start).norm(), 1e-9) << r.lin.op.tool_position.transpose();
  EXPECT_NEAR(start[1], -0.303836 + 0.05 + 0.005, 1e-5);  // 5 cm above the plane, the target 5 mm inside
}

const char* kWrist = "graphs/paper/panda_wrist_sensor.yaml";

// The loop's dead time is the wrist's (the controller reads it through `sensor:`; sensors.force is
// not in the loop): the margin is the loop's and does not move with it, the headroom shrinks by
// exactly the added dead time, and the configured check turns at the margin.
TEST(WristSensorAnalysis, TheLoopDeadTimeIsTheWristsAndTheMarginIsTheLoops) {
  const std::string file = source_path(kWrist);
  const AnalysisReport r5 = analyze_case(test::load_case(file, {}, "conditioned"));
  EXPECT_DOUBLE_EQ(r5.lin.dead_time, 0.005);
  EXPECT_DOUBLE_EQ(r5.lin.sensor_time_constant, 0.005);
  EXPECT_TRUE(has_note(r5.lin, "the controller reads the wrist sensor (sensors.wrist)"));
  EXPECT_TRUE(has_note(r5.lin, "the wrist reads the tool's inertial force -m a with the contact force (m = 0.5 kg"));
  ASSERT_EQ(r5.sampled.kind, DelayMargin::Kind::kFinite);
  const double margin = r5.sampled.margin;
  EXPECT_GT(margin, 0.069);  // 69.58 ms (the arm in joint space)
  EXPECT_LT(margin, 0.070);
  const AnalysisReport r15 = analyze_case(test::load_case(file, {"sensors.wrist.dead_time=0.015"}, "conditioned"));
  EXPECT_DOUBLE_EQ(r15.lin.dead_time, 0.015);
  EXPECT_NEAR(r15.sampled.margin, margin, 1e-12);
  EXPECT_NEAR((margin - r5.lin.dead_time) - (r15.sampled.margin - r15.lin.dead_time), 0.010, 1e-12);
  EXPECT_TRUE(analyze_case(test::load_case(file, {"sensors.wrist.dead_time=0.069"}, "conditioned")).configured_stable);
  EXPECT_FALSE(analyze_case(test::load_case(file, {"sensors.wrist.dead_time=0.070"}, "conditioned")).configured_stable);
  // the force sensor's dead time is not in this loop
  const AnalysisReport other = analyze_case(test::load_case(file, {"sensors.force.dead_time=0.05"}, "conditioned"));
  EXPECT_DOUBLE_EQ(other.lin.dead_time, 0.005);
  EXPECT_NEAR(other.sampled.margin, margin, 1e-12);
}

// H(jw) on the z axis of a loop (continuous) and H(e^jwdt) (sampled), force in -> force out.
cd continuous_h(const LinearLoop& l, double w, int axis) {
  const Eigen::Index n = l.A.rows();
  const Eigen::MatrixXcd M = cd(0.0, w) * Eigen::MatrixXcd::Identity(n, n) - l.A.cast<cd>();
  return (l.C.cast<cd>() * M.partialPivLu().solve(l.B.cast<cd>()))(axis, axis);
}
cd sampled_h(const LinearLoop& l, cd z, int axis) {
  const Eigen::Index n = l.Phi.rows();
  const Eigen::MatrixXcd M = z * Eigen::MatrixXcd::Identity(n, n) - l.Phi.cast<cd>();
  return (l.Cd.cast<cd>() * M.partialPivLu().solve(l.Gamma.cast<cd>()))(axis, axis);
}

// Two first-order stages in the chain: the wrist's low-pass (tau1 = 5 ms) and the conditioning's
// (20 Hz, tau2 = 7.96 ms). Against the same loop without either, the open loop's response is that
// without them times 1/((1 + jw tau1)(1 + jw tau2)) (continuous) and times
// a1 a2 z^2 / ((z - 1 + a1)(z - 1 + a2)) (sampled: the chain without filters is one sample, 1/z;
// the wrist's stage is a1/(z - 1 + a1), the conditioner's filters this period's reading,
// a2 z/(z - 1 + a2)).
TEST(WristSensorAnalysis, TwoLowPassStagesAreTwoFirstOrderFactors) {
  const std::string file = source_path(kWrist);
  const AnalysisReport both =
      analyze_case(test::load_case(file, {"controller.sensor.low_pass={cutoff_frequency: 20}"}, "conditioned"));
  const AnalysisReport none = analyze_case(test::load_case(file, {"sensors.wrist.time_constant=0"}, "conditioned"));
  EXPECT_TRUE(has_note(both.lin, "the conditioning's low_pass (20 Hz, tau = 7.958 ms) is a second first-order stage"));
  const double tau1 = 0.005, tau2 = 1.0 / (2.0 * M_PI * 20.0), dt = 0.001;
  const double a1 = -std::expm1(-dt / tau1), a2 = -std::expm1(-dt / tau2);
  for (double w : {1.0, 10.0, 22.6, 100.0, 1000.0}) {
    const cd c = continuous_h(none.lin.loop, w, 2) / ((1.0 + cd(0.0, w * tau1)) * (1.0 + cd(0.0, w * tau2)));
    EXPECT_LT(std::abs(continuous_h(both.lin.loop, w, 2) - c), 1e-10 * std::abs(c)) << w;
    const cd z = std::exp(cd(0.0, w * dt));
    const cd d = sampled_h(none.lin.loop, z, 2) * a1 * a2 * z * z / ((z - 1.0 + a1) * (z - 1.0 + a2));
    EXPECT_LT(std::abs(sampled_h(both.lin.loop, z, 2) - d), 1e-9 * std::abs(d)) << w;
  }
  // the filter costs margin: 69.58 -> 65.17 ms
  EXPECT_LT(both.sampled.margin, analyze_case(test::load_case(file, {}, "conditioned")).sampled.margin - 0.004);
}

// The deadband at the operating force: the sensor's z (the tool axis, world -z) is beyond the band
// (slope 1), its x and y read 0 there (inside, slope 0): only the world z force feeds back.
TEST(WristSensorAnalysis, TheDeadbandIsItsSlopeAtTheOperatingForce) {
  const std::string file = source_path(kWrist);
  const AnalysisReport r =
      analyze_case(test::load_case(file, {"controller.sensor.deadband={force: 0.5, moment: 0.01}"}, "conditioned"));
  EXPECT_TRUE(has_note(r.lin, "slope 1 outside the band (sensor frame fz), 0 inside (fx, fy)")) << r.lin.notes.back();
  // what the virtual forces read from the sensor state: G = diag(0, 0, 1) on x, y, z
  const AnalysisReport plain = analyze_case(test::load_case(file, {}, "conditioned"));
  for (int axis = 0; axis < 2; ++axis) EXPECT_LT(std::abs(continuous_h(r.lin.loop, 10.0, axis)), 1e-12) << axis;
  EXPECT_LT(std::abs(continuous_h(r.lin.loop, 10.0, 2) - continuous_h(plain.lin.loop, 10.0, 2)),
            1e-3 * std::abs(continuous_h(plain.lin.loop, 10.0, 2)));
  EXPECT_FALSE(r.axes[0].force_loop);
  EXPECT_TRUE(r.axes[2].force_loop);
}

// The prediction against the simulation (12 s runs, noise off): on a 2 ms grid the loop decays at
// 68 ms and oscillates at 70 and 72 ms (by hand: 69 ms still decays, 70 ms grows), the margin is
// 69.58 ms (the arm in joint space). Without the tool's inertial force the task-space model said 21.77 ms.
TEST(WristSensorAnalysis, PredictedMarginAgreesWithTheSimulatedBoundary) {
  const std::string file = source_path(kWrist);
  const std::vector<std::string> quiet = {"duration=12", "sensors.wrist.noise_std=0",
                                          "sensors.wrist.moment_noise_std=0"};
  auto at = [&](double T) {
    std::vector<std::string> sets = quiet;
    sets.push_back(fmt::format("sensors.wrist.dead_time={}", T));
    return simulate_and_judge(test::load_case(file, sets, "conditioned"));
  };
  const double margin = analyze_case(test::load_case(file, quiet, "conditioned")).sampled.margin;
  const SimulatedVerdict below = at(0.068), above = at(0.072);
  EXPECT_EQ(below.kind, SimulatedVerdict::Kind::kStable) << below.reason;
  EXPECT_EQ(above.kind, SimulatedVerdict::Kind::kUnstable) << above.reason;
  EXPECT_GT(margin, 0.068);
  EXPECT_LT(margin, 0.072);
}

// stability-map --simulate sets the dead time of the sensor the controller reads: the wrist's here
// (sensors.force.dead_time would leave both runs at the wrist's 5 ms, both stable).
TEST(WristSensorAnalysis, StabilityMapSimulatesTheWristsDeadTime) {
  test::TempDir dir;
  const std::string cmd = std::string(MVDC_CLI) + " stability-map " + source_path(kWrist) +
                          " --param case=conditioned --delay 0.068:0.072:0.004 --simulate --set duration=12"
                          " --set sensors.wrist.noise_std=0 --set sensors.wrist.moment_noise_std=0 --out " +
                          (dir / "map") + " >" + (dir / "out.txt") + " 2>&1";
  const int status = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << test::read_text(dir / "out.txt");
  const std::string csv = test::read_text(dir / "map/stability_map.csv");
  EXPECT_NE(csv.find("\nconditioned,0.068,0.06958"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",1,1,envelope_growth,stable,"), std::string::npos)
      << csv;  // 68 ms: predicted and simulated stable
  EXPECT_NE(csv.find(",0,1,envelope_growth,unstable,"), std::string::npos) << csv;  // 72 ms: both unstable
}

}  // namespace
}  // namespace mvdc::analysis
