// Scenario `set:` events (sim/runner/scenario.cc, closed_loop.cc): read and checked at load, handed
// to Controller::set_input at the first control step at or after their time, ramped when asked.
#include <cmath>
#include <cstring>
#include <vector>

#include <gtest/gtest.h>

#include "sim/runner/closed_loop.h"
#include "sim/runner/runner.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

// the target's position (x, z) after every control step
struct TargetObserver : StepObserver {
  explicit TargetObserver(int node) : target(node) {}
  void on_step(const ClosedLoop& loop) override {
    const NodeMotion& m = loop.controller().motion(target);
    x.push_back(m.x[0]);
    z.push_back(m.x[1]);
    dx_zero = dx_zero && m.dx.isZero(0.0) && m.ddx.isZero(0.0);
  }
  int target;
  std::vector<double> x, z;
  bool dx_zero = true;
};

TEST(InputEvents, ReadSortedWithTheirValuesBroadcast) {
  const auto cases = load_scenario(test::source_path("tests/runner/input_scenarios/move_target.yaml"), {});
  ASSERT_EQ(cases.size(), 1u);
  const auto& events = cases[0].events;
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].action, EventSpec::Action::kSet);
  EXPECT_DOUBLE_EQ(events[0].time, 0.5005);  // sorted by time
  EXPECT_DOUBLE_EQ(events[0].ramp, 0.0);
  ASSERT_EQ(events[0].inputs.size(), 1u);
  EXPECT_EQ(events[0].inputs[0].name, "target.position");
  EXPECT_EQ(events[0].inputs[0].input, cases[0].graph->find_input("target.position"));
  EXPECT_EQ(events[0].inputs[0].values, (std::vector<double>{-0.46, -0.46}));  // one number: every entry
  EXPECT_DOUBLE_EQ(events[1].ramp, 0.1);
  EXPECT_EQ(events[1].inputs[0].values, (std::vector<double>{0.5, -0.45}));
}

TEST(InputEvents, ApplyAtTheFirstStepAtOrAfterTheirTimeAndRamp) {
  const auto cases = load_scenario(test::source_path("tests/runner/input_scenarios/move_target.yaml"), {});
  const ScenarioCase& c = cases[0];
  ClosedLoop loop(c);
  TargetObserver seen(c.graph->find("target"));
  ASSERT_TRUE(loop.run(nullptr, &seen));
  ASSERT_EQ(seen.x.size(), 1500u);
  // the YAML value up to the step at 0.500 s; the step at 0.501 s (the first at or after 0.5005 s) has the new one
  EXPECT_EQ(seen.x[500], 0.5);
  EXPECT_EQ(seen.z[500], -0.505);
  EXPECT_EQ(seen.x[501], -0.46);
  EXPECT_EQ(seen.z[501], -0.46);
  // the ramp from (-0.46, -0.46) to (0.5, -0.45) over 100 periods: step 1000 + k holds (k + 1) / 100 of it
  EXPECT_EQ(seen.x[999], -0.46);
  for (int k = 0; k < 100; ++k) {
    const double s = (k + 1) / 100.0;
    EXPECT_NEAR(seen.x[static_cast<std::size_t>(1000 + k)], -0.46 + s * 0.96, 1e-15) << k;
    EXPECT_NEAR(seen.z[static_cast<std::size_t>(1000 + k)], -0.46 + s * 0.01, 1e-15) << k;
  }
  EXPECT_EQ(seen.x[1099], 0.5);  // exact at the end
  EXPECT_EQ(seen.z[1099], -0.45);
  EXPECT_EQ(seen.x[1499], 0.5);
  EXPECT_TRUE(seen.dx_zero);  // a target is at rest between its values
}

// The trace of a run with events is the same, bit for bit, every time (the input schedule is data).
TEST(InputEvents, RunsWithEventsAreDeterministic) {
  const auto cases = load_scenario(test::source_path("tests/runner/input_scenarios/move_target.yaml"), {});
  auto torques = [&] {
    ClosedLoop loop(cases[0]);
    std::vector<double> out;
    while (!loop.finished()) {
      loop.step();
      for (int j = 0; j < loop.joints(); ++j) out.push_back(loop.output().torque[j]);
    }
    return out;
  };
  const std::vector<double> a = torques(), b = torques();
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(0, std::memcmp(a.data(), b.data(), a.size() * sizeof(double)));
}

}  // namespace
}  // namespace mvdc::sim
