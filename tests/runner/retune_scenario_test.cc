// graphs/tasks/retune.yaml: the admittance retuned at t = 2 s by a `set` event (zeta 3 -> 1.5,
// K 500 -> 1000 N/m), at once or ramped over 0.2 s. The claim that the expect language
// cannot state (it compares two cases): the ramped case's largest per-step torque change after the
// retune is at most a fifth of the instant case's.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "sim/runner/closed_loop.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

// Largest |tau_k - tau_k-1| over the joints and the steps at t >= 2 s (N*m).
struct TorqueSteps : StepObserver {
  void on_step(const ClosedLoop& loop) override {
    const JointVector& tau = loop.output().torque;
    if (loop.time() >= 2.0 - 1e-9 && last.size() == tau.size()) {
      largest = std::max(largest, (tau - last).cwiseAbs().maxCoeff());
    }
    last = tau;
  }
  JointVector last;
  double largest = 0.0;
};

double largest_torque_step(const char* name, double* final_force) {
  ScenarioOptions o;
  o.cases = {name};
  const ScenarioCase c = load_scenario(test::source_path("graphs/tasks/retune.yaml"), o).front();
  ClosedLoop loop(c);
  TorqueSteps seen;
  EXPECT_TRUE(loop.run(nullptr, &seen));
  EXPECT_EQ(loop.fault_steps(), 0);
  *final_force = loop.series().force.back();
  return seen.largest;
}

TEST(RetuneScenario, RampedRetuneChangesTheTorqueAFifthAsMuchPerStep) {
  double f_instant = 0.0, f_ramped = 0.0;
  const double instant = largest_torque_step("instant", &f_instant);
  const double ramped = largest_torque_step("ramped", &f_ramped);
  std::printf("retune.yaml: largest torque change per step after t = 2 s: instant %.6g N*m, ramped %.6g N*m "
              "(ratio %.3g); final force %.4f / %.4f N\n",
              instant, ramped, instant / ramped, f_instant, f_ramped);
  RecordProperty("instant_torque_step", std::to_string(instant));
  RecordProperty("ramped_torque_step", std::to_string(ramped));
  EXPECT_GT(instant, 0.0);
  EXPECT_LE(ramped, instant / 5.0);
  EXPECT_NEAR(f_instant, 10.0, 0.1);
  EXPECT_NEAR(f_ramped, 10.0, 0.1);
}

}  // namespace
}  // namespace mvdc::sim
