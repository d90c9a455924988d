// graphs/tasks/retune.yaml: the admittance retuned at t = 2 s by a `set` event (zeta 3 -> 1.5,
// K 500 -> 1000 N/m), at once or ramped over 0.2 s. The claim that the expect language
// cannot state (it compares two cases): the ramped case's largest per-step torque change after the
// retune is at most a fifth of the instant case's.
#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "runner/closed_loop.h"
#include "runner/metric_recorder.h"
#include "test_paths.h"

namespace mvdc::sim {
namespace {

// Largest |tau_k - tau_k-1| over the joints and the steps at t >= 2 s (N*m).
struct TorqueSteps : StepObserver {
  void on_step(const ClosedLoop& loop) override {
    const JointVector& tau = loop.output().torque;
    if (last.size() == tau.size()) {
      const double change = (tau - last).cwiseAbs().maxCoeff();
      if (loop.time() >= 2.0 - 1e-9) largest = std::max(largest, change);
      if (loop.time() >= 1.5 - 1e-9 && loop.time() < 2.0 - 1e-9) quiet = std::max(quiet, change);
    }
    last = tau;
  }
  JointVector last;
  double largest = 0.0;
  double quiet = 0.0;  // 1.5 .. 2 s: the hold before the retune
};

double largest_torque_step(const char* name, double* final_force, double* quiet) {
  ScenarioOptions o;
  o.cases = {name};
  const ScenarioCase c = load_scenario(test::source_path("graphs/tasks/retune.yaml"), o).front();
  ClosedLoop loop(c);
  MetricRecorder metrics(loop);
  TorqueSteps seen;
  loop.add_observer(metrics);
  loop.add_observer(seen);
  EXPECT_TRUE(loop.run());
  EXPECT_EQ(loop.fault_steps(), 0);
  *final_force = metrics.series().force.back();
  *quiet = seen.quiet;
  return seen.largest;
}

TEST(RetuneScenario, RampedRetuneChangesTheTorqueAFifthAsMuchPerStep) {
  double f_instant = 0.0, f_ramped = 0.0, quiet = 0.0, quiet_ramped = 0.0;
  const double instant = largest_torque_step("instant", &f_instant, &quiet);
  const double ramped = largest_torque_step("ramped", &f_ramped, &quiet_ramped);
  std::printf(
      "retune.yaml: largest torque change per step after t = 2 s: instant %.6g N*m, ramped %.6g N*m "
      "(ratio %.3g); final force %.4f / %.4f N; 1.5..2 s: %.3g N*m\n",
      instant, ramped, instant / ramped, f_instant, f_ramped, quiet);
  RecordProperty("instant_torque_step", std::to_string(instant));
  RecordProperty("ramped_torque_step", std::to_string(ramped));
  // the event acts: before it the hold changes the torque by almost nothing per step
  EXPECT_EQ(quiet, quiet_ramped);
  EXPECT_GT(instant, 1000.0 * quiet) << "hold before the retune: " << quiet << " N*m";
  EXPECT_LE(ramped, instant / 5.0);
  EXPECT_NEAR(f_instant, 10.0, 0.1);
  EXPECT_NEAR(f_ramped, 10.0, 0.1);
}

}  // namespace
}  // namespace mvdc::sim
