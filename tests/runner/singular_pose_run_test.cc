// The planar arm (l1 = l2 = 0.5 m, reach 1 m) on a trajectory through its stretched-out pose: the
// reference runs from the tool's start (0.5, -0.45) radially out to the reach (0.99999 m from the
// base) in 1.5 s (0.218 m/s, linear) and back in 1.5 s, the impedance at 5000 N/m. Without a guard
// the arm goes through q2 = 0 (w down to 2.2e-5 m^2) and the torque grows to 19.3 N*m, against
// 0.11 N*m on the same path at t = 1 s (w = 0.20 m^2); with safety.min_manipulability = 0.02 m^2
// (w = l1 l2 |sin q2|: q2 = 4.6 deg, the tool 0.9992 m from the base) the controller faults
// (kFaultSingularPose, 4096) at t = 1.524 s with w = 0.0199 m^2, before the boundary, commands
// zero torque from then on, and the peak torque is 4.47 N*m. (The linear path's velocity step at
// t = 0 gives 11.8 N*m in the first periods, in both runs: the peaks are taken from t = 0.1 s.)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/control_output.h"
#include "tests/runner/trace_csv.h"

namespace mvdc::sim {
namespace {

std::string scenario(const std::string& safety) {
  return R"(duration: 3.0
robot:
  type: planar_2link
  initial_tool_position: [0.5, -0.45]
outputs:
  plot: false
  manipulability: true
controller:
  axes: [x, z]
  control_period: 0.001
)" + safety +
         R"(
  nodes:
    target:
      type: trajectory
      interpolation: linear
      waypoints:
        - {position: [0.743287, -0.668958], time: 1.5}   # 0.99999 m from the base
        - {position: [0.5, -0.45], time: 3.0}
    impedance:
      type: impedance
      reference: target
      stiffness: 5000
      damping_ratio: 1
)";
}

struct Measured {
  double peak_torque = 0.0;   // N*m, max |tau_j| over the run
  double trip_time = -1.0;    // s, first row with kFaultSingularPose
  double trip_w = 0.0;        // m^2, the manipulability there
  double trip_reach = 0.0;    // m, the tool's distance from the base there
  double min_w = 1.0;         // m^2
  double torque_after = 0.0;  // N*m, max |tau_j| from the row after the trip on
  long faulted_rows = 0;
  long rows = 0;
};

Measured run(const std::string& name, const std::string& safety) {
  test::TempDir dir;
  const RunResult r = test::run_scenario_text(dir, name, scenario(safety));
  EXPECT_TRUE(r.completed);
  const test::TraceCsv trace = test::read_trace_csv(dir / (name + "/trace.csv"));
  const std::size_t t = trace.column("t"), x = trace.column("ee.x"), z = trace.column("ee.z"),
                    w = trace.column("manipulability"), faults = trace.column("faults"), tau1 = trace.column("tau.1"),
                    tau2 = trace.column("tau.2");
  Measured out;
  for (const std::vector<double>& f : trace.rows) {
    ++out.rows;
    const double tau = std::max(std::abs(f.at(tau1)), std::abs(f.at(tau2)));
    if (f.at(t) >= 0.1) out.peak_torque = std::max(out.peak_torque, tau);
    out.min_w = std::min(out.min_w, f.at(w));
    const auto bits = static_cast<long>(f.at(faults));
    if (bits & kFaultSingularPose) {
      ++out.faulted_rows;
      if (out.trip_time < 0.0) {
        out.trip_time = f.at(t);
        out.trip_w = f.at(w);
        out.trip_reach = std::hypot(f.at(x), f.at(z));
        continue;
      }
      out.torque_after = std::max(out.torque_after, tau);
    }
  }
  return out;
}

TEST(SingularPoseRun, WithoutTheGuardTheTorqueGrowsLargeWithItTheArmFaultsBeforeTheReach) {
  const Measured free = run("free", "");
  const Measured guarded = run("guarded", "  safety: {min_manipulability: 0.02}");
  std::printf("without the guard: peak |tau| %.1f N*m, min w %.5f m^2, faulted rows %ld\n", free.peak_torque,
              free.min_w, free.faulted_rows);
  std::printf(
      "with min_manipulability 0.02: tripped at t = %.3f s, w = %.5f m^2, reach %.5f m; peak |tau| %.2f N*m, "
      "after the trip %.2f N*m, %ld of %ld rows faulted\n",
      guarded.trip_time, guarded.trip_w, guarded.trip_reach, guarded.peak_torque, guarded.torque_after,
      guarded.faulted_rows, guarded.rows);
  EXPECT_EQ(free.faulted_rows, 0);
  EXPECT_LT(free.min_w, 1e-3);  // through the singular pose
  EXPECT_GT(free.peak_torque, 15.0);
  ASSERT_GT(guarded.trip_time, 0.0);
  EXPECT_LT(guarded.trip_w, 0.02);
  EXPECT_GT(guarded.trip_w, 0.015);  // caught within one period of the crossing
  EXPECT_LT(guarded.trip_reach, 1.0);
  EXPECT_EQ(guarded.faulted_rows, guarded.rows - static_cast<long>(std::lround(guarded.trip_time / 0.001)));
  EXPECT_LT(guarded.peak_torque, 6.0);
  EXPECT_LT(guarded.peak_torque, 0.3 * free.peak_torque);
  EXPECT_EQ(guarded.torque_after, 0.0);
}

}  // namespace
}  // namespace mvdc::sim
