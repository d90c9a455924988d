// graphs/tasks/panda_orientation_track.yaml on the simulated Panda-like arm: the tool turned 90 deg
// and then back through 190 deg about its axis in mid-air, by a trajectory whose waypoints give
// orientations and the impedance's orientation hold that follows them. The tool reaches each
// waypoint's yaw, the tool point stays put, and the torque has no step anywhere, also where the
// reference passes 180 deg from where its segment began (the quaternion's hemisphere crossing).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "tests/support/scenario_run.h"

namespace mvdc::sim {
namespace {

const std::string kScenario = std::string(MVDC_SOURCE_DIR) + "/graphs/tasks/panda_orientation_track.yaml";

double metric(const test::CaseRun& run, const std::string& name) {
  for (const auto& [key, value] : run.metrics)
    if (key == name) return value;
  ADD_FAILURE() << "no metric " << name;
  return std::nan("");
}

// deg: the yaw of the tool's x axis in the world x-y plane (the tool points down) at sample k
double yaw_at(const TraceColumns& trace, std::size_t k) {
  const double w = trace.column("orientation.w")[k], x = trace.column("orientation.x")[k],
               y = trace.column("orientation.y")[k], z = trace.column("orientation.z")[k];
  return std::atan2(2.0 * (x * y + w * z), 1.0 - 2.0 * (y * y + z * z)) * 180.0 / M_PI;
}

TEST(PandaOrientationTrack, TheToolFollowsTheTurnsWithoutATorqueStep) {
  for (const auto& [name, bound] : {std::pair<std::string, double>{"stiff", 0.25}, {"panda_mvdfc", 0.55}}) {
    const test::CaseRun run = test::run_scenario_case(kScenario, name);
    const TraceColumns& trace = run.trace;
    const auto t = trace.column("t");
    ASSERT_EQ(t.size(), 5500u);
    // each waypoint's yaw (deg) when the path reaches it: -45 at the start, +45, -50, -145
    for (const auto& [time, yaw] : {std::pair<double, double>{0.0, -45.0}, {1.5, 45.0}, {3.0, -50.0}, {4.5, -145.0}}) {
      const auto k = static_cast<std::size_t>(std::lround(time / 0.001));
      EXPECT_NEAR(yaw_at(trace, std::min(k, t.size() - 1)), yaw, bound) << name << " at " << time << " s";
    }
    // measured: 0.152 deg (stiff), 0.484 deg (panda_mvdfc)
    const double error = metric(run, "orientation_tracking_error_max");
    EXPECT_LT(error, bound) << name;
    EXPECT_GT(error, 0.0) << name;
    // the largest step of any joint torque between two periods, against the largest torque:
    // measured 1.6 % (panda_mvdfc); a sign flip of the error at the crossing would be a step of
    // twice the hold's torque
    double largest = 0.0, largest_step = 0.0, step_at = 0.0;
    for (int j = 1; j <= 7; ++j) {
      const auto tau = trace.column("tau." + std::to_string(j));
      for (std::size_t k = 0; k < tau.size(); ++k) {
        largest = std::max(largest, std::abs(tau[k]));
        if (k > 0 && std::abs(tau[k] - tau[k - 1]) > largest_step) {
          largest_step = std::abs(tau[k] - tau[k - 1]);
          step_at = t[k];
        }
      }
    }
    std::printf("%s: orientation error max %.4f deg, largest torque %.4f N*m, largest step %.5f N*m at %.3f s\n",
                name.c_str(), error, largest, largest_step, step_at);
    EXPECT_LT(largest_step, 0.05 * largest) << name;
    RecordProperty(name + "_orientation_error_max_deg", test::number_text(error));
  }
}

}  // namespace
}  // namespace mvdc::sim
