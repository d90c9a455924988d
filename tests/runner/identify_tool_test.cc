// mvdc identify-tool (tools/identify_tool.h, static_poses.h) on the simulated wrist sensor
// (sim/wrist_sensor.h) with graphs/paper/panda_wrist_sensor.yaml's sensor: a 0.5 kg tool with its
// centre of mass 4 cm along the sensor axis, its bias and its noise, the sensor turned 45 deg in
// the tool frame; held at static orientations with moves between them.
#include "tools/identify_tool.h"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <regex>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <Eigen/Geometry>

#include "framework/graph_builder.h"
#include "layers/builtins.h"
#include "run_cli.h"
#include "sim/wrist_sensor.h"
#include "test_paths.h"
#include "tools/replay_log.h"

namespace test = mvdc::test;

namespace mvdc::sim {
namespace {

constexpr double kDt = 0.001;  // s
const Eigen::Vector3d kGravity{0.0, 0.0, -9.81};
const Eigen::Vector3d kCom{0.0, 0.0, 0.04};  // m, sensor frame

// graphs/paper/panda_wrist_sensor.yaml's sensors.wrist without its drift.
WristSensorParams wrist_params() {
  WristSensorParams p;
  p.rotation = Eigen::AngleAxisd(M_PI / 4.0, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  p.position = Eigen::Vector3d(0.0, 0.0, -0.03);
  p.tool_mass = 0.5;
  p.tool_center_of_mass = kCom;
  p.bias << 2.0, -1.0, 3.0, 0.05, -0.03, 0.02;
  p.noise_std = 0.05;
  p.moment_noise_std = 0.002;
  p.seed = 1;
  p.dead_time = 0.005;
  p.time_constant = 0.005;
  return p;
}

Eigen::Quaterniond pointing_down(const Eigen::Vector3d& tilt_axis, double tilt_degrees) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(tilt_degrees * M_PI / 180.0, tilt_axis)) *
         Eigen::Quaterniond(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()));  // the tool axis down, then tilted
}

// A log in trace.csv's columns: each orientation held for `hold` s, a slerp of 0.5 s between them.
void write_log(const std::string& path, const std::vector<Eigen::Quaterniond>& poses, double hold = 1.0) {
  WristSensor sensor(wrist_params(), kDt, kGravity);
  std::ofstream out(path);
  out << "t,orientation.w,orientation.x,orientation.y,orientation.z,angular_velocity.x,angular_velocity.y,"
         "angular_velocity.z,wrench.fx,wrench.fy,wrench.fz,wrench.tx,wrench.ty,wrench.tz\n";
  WristKinematics k;
  k.tool_rotation = poses.front().toRotationMatrix();
  sensor.reset(k);
  long step = 0;
  auto row = [&](const Eigen::Quaterniond& q, const Eigen::Vector3d& omega) {
    k.tool_rotation = q.toRotationMatrix();
    const Wrench& w = sensor.update(k);
    out << fmt::format("{},{},{},{},{},{},{},{},{},{},{},{},{},{}\n", static_cast<double>(++step) * kDt, q.w(), q.x(),
                       q.y(), q.z(), omega.x(), omega.y(), omega.z(), w[0], w[1], w[2], w[3], w[4], w[5]);
  };
  const int hold_rows = static_cast<int>(std::lround(hold / kDt)), move_rows = 500;
  for (std::size_t i = 0; i < poses.size(); ++i) {
    for (int r = 0; r < hold_rows; ++r) row(poses[i], Eigen::Vector3d::Zero());
    if (i + 1 == poses.size()) break;
    const Eigen::AngleAxisd turn(poses[i + 1] * poses[i].inverse());
    const Eigen::Vector3d omega = turn.axis() * turn.angle() / (move_rows * kDt);
    for (int r = 1; r <= move_rows; ++r) row(poses[i].slerp(static_cast<double>(r) / move_rows, poses[i + 1]), omega);
  }
}

std::vector<Eigen::Quaterniond> four_tilts() {
  return {pointing_down(Eigen::Vector3d::UnitX(), 0.0), pointing_down(Eigen::Vector3d::UnitX(), 60.0),
          pointing_down(Eigen::Vector3d::UnitY(), 60.0), pointing_down(Eigen::Vector3d::UnitY(), -60.0)};
}

TEST(IdentifyTool, RecoversTheSimulatedHalfKilogramToolWithinOnePercentAndTwoMillimetres) {
  test::TempDir dir;
  const std::string log = dir / "wrist.csv";
  write_log(log, four_tilts());
  // The sensor frame of graphs/paper/panda_wrist_sensor.yaml's graph.
  const auto graph = load_graph_file("tests/runner/identify_tool_graph.yaml", builtin_registry());
  const ToolIdentificationResult r = identify_tool_from_log(log, graph.get());
  ASSERT_EQ(r.poses.size(), 4U);
  EXPECT_EQ(r.poses[0].first_line, 2);
  EXPECT_EQ(r.poses[0].last_line, 1001);
  EXPECT_EQ(r.poses[0].averaged, 500U);
  EXPECT_EQ(r.poses[1].first_line, 1502);  // the move's rows (1002..1501) are not static
  const ToolEstimate& e = r.estimate;
  EXPECT_NEAR(e.mass, 0.5, 0.005);                                    // 1 %
  EXPECT_LT((e.center_of_mass - kCom).norm(), 0.002);                 // 2 mm
  EXPECT_LT((e.bias - wrist_params().bias).head<3>().norm(), 0.02);   // N
  EXPECT_LT((e.bias - wrist_params().bias).tail<3>().norm(), 0.001);  // N*m
  // The mean of 500 readings: the noise left is 0.05 N / sqrt(500) = 0.0022 N per component.
  EXPECT_LT(e.force_residual, 0.01);
  EXPECT_LT(e.moment_residual, 0.0005);
  EXPECT_LT(std::max(e.force_condition, e.moment_condition), 10.0);
  std::fprintf(stderr, "mass %.5f kg, com error %.3g m, residual %.3g N %.3g N*m, condition %.3g %.3g\n", e.mass,
               (e.center_of_mass - kCom).norm(), e.force_residual, e.moment_residual, e.force_condition,
               e.moment_condition);
}

TEST(IdentifyTool, AWrongSensorFrameShowsAsAResidualFarAboveTheNoise) {
  // The tool frame taken for the sensor frame (no --graph): gravity's x, y in the sensor frame are
  // 45 deg off, the readings fit no tool, and the residual is the model error, not the noise.
  test::TempDir dir;
  const std::string log = dir / "wrist.csv";
  write_log(log, four_tilts());
  const ToolEstimate e = identify_tool_from_log(log, nullptr).estimate;
  std::fprintf(stderr, "without the frame: mass %.4f kg, residual %.3g N %.3g N*m\n", e.mass, e.force_residual,
               e.moment_residual);
  EXPECT_GT(e.force_residual, 0.5);  // against 0.0026 N with the frame
  EXPECT_GT(std::abs(e.mass - 0.5), 0.1);
}

TEST(IdentifyToolCli, PrintsTheSensorSectionToPaste) {
  test::TempDir dir;
  const std::string log = dir / "wrist.csv";
  write_log(log, four_tilts());
  const test::CliResult r = test::run_cli("identify-tool " + log + " --graph tests/runner/identify_tool_graph.yaml");
  ASSERT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find(log + ": 4 static poses, gravity (0, 0, -9.81) m/s^2 (world)\n"), std::string::npos)
      << r.output;
  std::smatch m;
  const std::string& out = r.output;
  ASSERT_TRUE(std::regex_search(
      out, m, std::regex(R"(  tool: \{mass: ([0-9.]+), center_of_mass: \[([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\]\}\n)")))
      << out;
  EXPECT_NEAR(std::stod(m[1]), 0.5, 0.005);
  EXPECT_NEAR(std::stod(m[2]), 0.0, 0.002);
  EXPECT_NEAR(std::stod(m[3]), 0.0, 0.002);
  EXPECT_NEAR(std::stod(m[4]), 0.04, 0.002);
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(  bias: \[([-0-9.]+), ([-0-9.]+), ([-0-9.]+), )"))) << out;
  EXPECT_NEAR(std::stod(m[1]), 2.0, 0.02);
  EXPECT_NEAR(std::stod(m[2]), -1.0, 0.02);
  EXPECT_NEAR(std::stod(m[3]), 3.0, 0.02);
}

TEST(IdentifyToolCli, RefusesPosesThatOnlyTurnAboutTheVertical) {
  test::TempDir dir;
  const std::string log = dir / "wrist.csv";
  const Eigen::Vector3d z = Eigen::Vector3d::UnitZ();
  write_log(log, {pointing_down(z, 0.0), pointing_down(z, 90.0), pointing_down(z, 180.0)});
  const test::CliResult r = test::run_cli("identify-tool " + log);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(
      r.output.rfind(log + ": error: the 3 poses do not turn gravity enough in the sensor frame (condition number ", 0),
      0U)
      << r.output;
}

TEST(IdentifyToolCli, RefusesALogWithTooFewStaticPoses) {
  test::TempDir dir;
  const std::string log = dir / "wrist.csv";
  write_log(log, {pointing_down(Eigen::Vector3d::UnitX(), 0.0), pointing_down(Eigen::Vector3d::UnitX(), 60.0)});
  const test::CliResult r = test::run_cli("identify-tool " + log);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(
      r.output,
      log + ": error: 2 static poses found; identify-tool needs at least 3 orientations of the tool, held still\n");
}

TEST(IdentifyToolCli, NamesAMissingColumn) {
  test::TempDir dir;
  const std::string log = dir / "wrist.csv";
  std::ofstream(log) << "t,orientation.w,orientation.x,orientation.y,orientation.z\n0.001,1,0,0,0\n";
  const test::CliResult r = test::run_cli("identify-tool " + log);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output, log +
                          ":1: error: missing column 'wrench.fx'; identify-tool needs wrench.fx .. wrench.tz and "
                          "orientation.w .x .y .z\n");
}

TEST(IdentifyToolCli, NamesANonUnitQuaternion) {
  test::TempDir dir;
  const std::string log = dir / "wrist.csv";
  std::ofstream(log) << "orientation.w,orientation.x,orientation.y,orientation.z,wrench.fx,wrench.fy,wrench.fz,"
                        "wrench.tx,wrench.ty,wrench.tz\n1,0,0,0,0,0,0,0,0,0\n0.5,0,0,0,0,0,0,0,0,0\n";
  const test::CliResult r = test::run_cli("identify-tool " + log);
  EXPECT_EQ(r.status, 2) << r.output;
  EXPECT_EQ(r.output, log + ":3: error: orientation.w .x .y .z is not a unit quaternion (norm 0.5)\n");
}

}  // namespace
}  // namespace mvdc::sim
