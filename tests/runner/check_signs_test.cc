// mvdc check-signs (tools/check_signs.h): a log of pushing the tool by hand along x, then y,
// then z (1 cm each, the hand's force 300 N/m times the displacement, read by a wrist sensor
// aligned with the tool frame) replayed through a graph whose sensor: section is right, has the
// wrong sign, or the wrong frame (turned 90 deg about z).
#include "tools/check_signs.h"

#include <cmath>
#include <fstream>
#include <string>

#include <fmt/format.h>
#include <gtest/gtest.h>

#include "framework/graph_builder.h"
#include "layers/builtins.h"
#include "run_cli.h"
#include "test_paths.h"

namespace test = mvdc::test;

namespace mvdc::sim {
namespace {

constexpr double kDt = 0.001;              // s
constexpr double kHand = 300.0;            // N/m: the hand's force per metre of push
const double kStart[3] = {0.4, 0.0, 0.3};  // m

// A 3-joint arm whose joints are the tool's x, y, z (J = I), the tool frame the world's; the wrist
// sensor reads the hand's force on the tool (sensor frame = tool frame). Rest 0.2 s, then a push of
// 0.01 sin(pi s) m over 1 s along x, y and z in turn, with a small ripple on the force.
void write_push_log(const std::string& path) {
  std::ofstream out(path);
  out << "t,q.1,q.2,q.3,dq.1,dq.2,dq.3,ee.x,ee.y,ee.z,ee_velocity.x,ee_velocity.y,ee_velocity.z";
  for (const char* a : {"x", "y", "z"})
    for (int j = 1; j <= 3; ++j) out << ",J." << a << "." << j;
  out << ",orientation.w,orientation.x,orientation.y,orientation.z,angular_velocity.x,angular_velocity.y,"
         "angular_velocity.z";
  for (const char* a : {"x", "y", "z"})
    for (int j = 1; j <= 3; ++j) out << ",J_angular." << a << "." << j;
  out << ",wrench.fx,wrench.fy,wrench.fz,wrench.tx,wrench.ty,wrench.tz\n";
  const int rows = 200 + 3 * 1000;
  for (int k = 0; k < rows; ++k) {
    double d[3] = {0, 0, 0}, v[3] = {0, 0, 0};
    if (k >= 200) {
      const int axis = (k - 200) / 1000;
      const double s = static_cast<double>((k - 200) % 1000) * kDt;
      d[axis] = 0.01 * std::sin(M_PI * s);
      v[axis] = 0.01 * M_PI * std::cos(M_PI * s);
    }
    std::string row = fmt::format("{}", static_cast<double>(k) * kDt);
    for (int i = 0; i < 3; ++i) row += fmt::format(",{}", kStart[i] + d[i]);
    for (int i = 0; i < 3; ++i) row += fmt::format(",{}", v[i]);
    for (int i = 0; i < 3; ++i) row += fmt::format(",{}", kStart[i] + d[i]);
    for (int i = 0; i < 3; ++i) row += fmt::format(",{}", v[i]);
    for (int a = 0; a < 3; ++a)
      for (int j = 0; j < 3; ++j) row += a == j ? ",1" : ",0";
    row += ",1,0,0,0,0,0,0";
    for (int i = 0; i < 9; ++i) row += ",0";
    const double ripple = 0.05 * std::sin(0.37 * k);
    for (int i = 0; i < 3; ++i) row += fmt::format(",{}", kHand * d[i] + ripple);
    row += ",0,0,0\n";
    out << row;
  }
}

std::shared_ptr<const Graph> graph_with_sensor(const std::string& sensor) {
  return load_graph_string(fmt::format(R"(
axes: [x, y, z]
control_period: 0.001
safety: {{max_force_age: 10}}
sensor: {}
nodes:
  target: {{type: target, position: [0.4, 0.0, 0.3]}}
  admittance:
    type: virtual_dynamics
    reference: target
    mass: 1
    stiffness: 500
    damping_ratio: 1
    virtual_forces: [{{type: delayed_external_force}}]
  impedance: {{type: impedance, reference: admittance, stiffness: 2000, damping_ratio: 1}}
)",
                                       sensor),
                           builtin_registry(), "check_signs_graph.yaml", ".");
}

SignCheck check(const std::string& sensor) {
  test::TempDir dir;
  const std::string path = dir / "push.csv";
  write_push_log(path);
  const auto graph = graph_with_sensor(sensor);
  return check_signs(ReplayLog::read(path, *graph), graph);
}

using Verdict = AxisSignCheck::Verdict;

TEST(CheckSigns, TheRightSignFollowsThePushOnEveryAxis) {
  const SignCheck c = check("{sign: environment_on_tool}");
  ASSERT_EQ(c.axes.size(), 3U);
  EXPECT_EQ(c.rows, 3200U);
  for (const auto& a : c.axes) {
    EXPECT_EQ(a.verdict, Verdict::kRight) << a.axis;
    EXPECT_NEAR(a.push, 0.01, 1e-6) << a.axis;
    EXPECT_NEAR(a.largest_force, 3.0, 0.06) << a.axis;
    EXPECT_GT(a.correlation, 0.99) << a.axis;  // the ripple is 0.05 N against 3 N
  }
  EXPECT_TRUE(c.right());
}

TEST(CheckSigns, TheWrongSignIsNamedOnEveryAxis) {
  const SignCheck c = check("{sign: tool_on_environment}");
  for (const auto& a : c.axes) {
    EXPECT_EQ(a.verdict, Verdict::kWrongSign) << a.axis;
    EXPECT_LT(a.correlation, -0.99) << a.axis;
  }
  EXPECT_FALSE(c.right());
  EXPECT_NE(sign_check_report("push.csv", c).find("likely mistake: the sign, on every axis: sensor.sign"),
            std::string::npos)
      << sign_check_report("push.csv", c);
}

TEST(CheckSigns, AFrameTurnedAboutZIsNamedWithTheAxesItSwaps) {
  // The graph turns the reading by Rz(90 deg): f.x = -f_true.y, f.y = f_true.x; z is untouched.
  const SignCheck c = check("{sign: environment_on_tool, frame: {rpy: [0, 0, 90]}}");
  EXPECT_EQ(c.axes[0].verdict, Verdict::kOtherAxis);
  EXPECT_EQ(c.axes[0].follows, 1);
  EXPECT_LT(c.axes[0].follows_correlation, -0.99);
  EXPECT_EQ(c.axes[1].verdict, Verdict::kOtherAxis);
  EXPECT_EQ(c.axes[1].follows, 0);
  EXPECT_GT(c.axes[1].follows_correlation, 0.99);
  EXPECT_EQ(c.axes[2].verdict, Verdict::kRight);
  EXPECT_NE(sign_check_report("push.csv", c).find("likely mistake: a frame rotation (x <- -y, y <- +x)"),
            std::string::npos)
      << sign_check_report("push.csv", c);
}

TEST(CheckSignsCli, PrintsOneLinePerAxisAndExitsOneOnAMistake) {
  test::TempDir dir;
  const std::string log = dir / "push.csv", graph = dir / "graph.yaml";
  write_push_log(log);
  std::ofstream(graph) << "axes: [x, y, z]\ncontrol_period: 0.001\nsafety: {max_force_age: 10}\n"
                          "sensor: {sign: tool_on_environment}\nnodes:\n"
                          "  target: {type: target, position: [0.4, 0.0, 0.3]}\n"
                          "  impedance: {type: impedance, reference: target, stiffness: 2000, damping_ratio: 1}\n";
  test::CliResult r = test::run_cli("check-signs " + log + " --graph " + graph);
  EXPECT_EQ(r.status, 1) << r.output;
  EXPECT_NE(r.output.find(log + ": 3200 rows after the tare; the force the controller used against the push\n"),
            std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("  x: push 10.0 mm, largest |f| 3.0"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("WRONG SIGN: the force points against the push"), std::string::npos) << r.output;
  r = test::run_cli("check-signs " + log + " --graph " + graph + " --set sensor.sign=environment_on_tool");
  EXPECT_EQ(r.status, 0) << r.output;
  EXPECT_NE(r.output.find("signs and frame right on every pushed axis\n"), std::string::npos) << r.output;
}

}  // namespace
}  // namespace mvdc::sim
