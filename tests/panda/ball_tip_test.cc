// A ball tip (`robot.tool: {shape: sphere, radius}`) on the simulated Panda-like arm, pressing
// 10 N with graphs/panda_mvdfc.yaml onto a flat frictionless workpiece: its centre meets the
// workpiece grown by its radius, so the run is the point tool's against the workpiece raised by r
// (the same forces and the same motion, to rounding: the ball's normal force has no moment about
// its centre), and so is the stability analysis (the operating point and the delay margin).
// graphs/tasks/panda_pad.yaml is the base, its workpiece levelled.
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "analysis/analyze.h"
#include "tests/support/scenario_run.h"

namespace mvdc::sim {
namespace {

const std::string kScenario = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/panda_pad.yaml";
constexpr double kRadius = 0.01;   // m, the ball's
constexpr double kSurface = 0.42;  // m, the level workpiece's top under the ball

// The "held" case with the tool `tool` on a level workpiece whose top is at z = `top`.
std::vector<std::string> level(const std::string& tool, double top) {
  // the pad's claims (they read its moment columns) are not this test's
  return {"robot.tool=" + tool,
          "environment.objects.workpiece.normal=[0, 0, 1]",
          "environment.objects.workpiece.offset=" + test::number_text(top),
          "sensors.force.noise_std=0",
          "expect=[finite == 1]",
          "cases.held.expect=[finite == 1]"};
}

ScenarioCase load(const std::vector<std::string>& sets) {
  ScenarioOptions options;
  options.cases = {"held"};
  options.sets = mvdc::parse_set_arguments(sets);
  return load_scenario(kScenario, options).front();
}

const std::vector<std::string> kBall = level("{shape: sphere, radius: 0.01}", kSurface);
// the point tool against the workpiece grown by r (ShapeType::grow of a plane: offset + r)
const std::vector<std::string> kPoint = level("{shape: point}", kSurface + kRadius);

TEST(BallTip, PressesAsThePointToolOnTheWorkpieceRaisedByItsRadius) {
  test::CaseRun ball, point;
  test::run_loaded_case(load(kBall), ball);
  test::run_loaded_case(load(kPoint), point);
  double worst_force = 0.0, worst_position = 0.0;
  for (const char* axis : {"x", "y", "z"}) {
    const auto fb = ball.trace.column(std::string("f_ext.") + axis),
               fp = point.trace.column(std::string("f_ext.") + axis);
    const auto xb = ball.trace.column(std::string("ee.") + axis), xp = point.trace.column(std::string("ee.") + axis);
    ASSERT_EQ(fb.size(), fp.size());
    for (std::size_t k = 0; k < fb.size(); ++k) {
      worst_force = std::max(worst_force, std::abs(fb[k] - fp[k]));
      worst_position = std::max(worst_position, std::abs(xb[k] - xp[k]));
    }
  }
  EXPECT_LT(worst_force, 1e-9);      // N
  EXPECT_LT(worst_position, 1e-12);  // m
  // it pressed 10 N: the ball's centre r - F/K above the surface, nothing of the moment columns
  const auto fz = ball.trace.column("f_ext.z"), z = ball.trace.column("ee.z");
  EXPECT_NEAR(fz.back(), 10.0, 0.05);
  EXPECT_NEAR(z.back(), kSurface + kRadius - fz.back() / 1.0e4, 1e-6);
  double largest_moment = 0.0;
  for (const char* axis : {"rx", "ry", "rz"})
    for (double m : ball.trace.column(std::string("f_ext.") + axis))
      largest_moment = std::max(largest_moment, std::abs(m));
  EXPECT_LT(largest_moment, 1e-12);  // N*m: frictionless, the normal force through the centre
}

TEST(BallTip, TheAnalysisSeesTheGrownWorkpiece) {
  const analysis::AnalysisReport ball = analysis::analyze_case(load(kBall));
  const analysis::AnalysisReport point = analysis::analyze_case(load(kPoint));
  ASSERT_EQ(ball.sampled.kind, analysis::DelayMargin::Kind::kFinite);
  EXPECT_EQ(ball.lin.op.object, "workpiece");
  EXPECT_NEAR(ball.lin.op.penetration, point.lin.op.penetration, 1e-15);
  EXPECT_LT((ball.lin.op.tool_position - point.lin.op.tool_position).norm(), 1e-15);
  EXPECT_NEAR(ball.sampled.margin, point.sampled.margin, 1e-12 * point.sampled.margin);
  EXPECT_NEAR(ball.lin.op.penetration, 10.0 / 1.0e4, 1e-6);  // m: F / K
}

}  // namespace
}  // namespace mvdc::sim
