// safety.max_contact_force in the paper scenario (Bullet, the 2-link arm pressing 10 N on a
// 50 kN/m workpiece, the force 10 ms late): a cap of 6 N below the pressing force trips in the step
// the sensed force first exceeds it; the retract lifts the tool along the force (+z) by 2 cm at
// 5 cm/s and the contact force stays bounded; hold keeps the tool at the surface with the force
// relieved.
#include <cstdio>

#include <gtest/gtest.h>

#include "tests/reliability/paper_loop.h"

namespace mvdc::sim {
namespace {

TEST(ContactForceCapSim, RetractBoundsTheForceAndLiftsTheTool) {
  const auto run = run_paper(
      paper_graph("safety: {max_contact_force: {norm: 6, reaction: retract, distance: 0.02, speed: 0.05}}"), 1.0, 2.0);
  const long trip = first_with(run, kFaultContactForceCap);
  ASSERT_GT(trip, 0);
  // the trip step is the first whose sensed force exceeds 6 N
  EXPECT_GT(run[trip].sensed, 6.0);
  EXPECT_LE(run[trip - 1].sensed, 6.0);
  double peak = 0.0, z_trip = run[trip].z;
  for (std::size_t k = 0; k < run.size(); ++k) peak = std::max(peak, run[k].force);
  for (std::size_t k = trip; k < run.size(); ++k) ASSERT_TRUE(run[k].faults & kFaultContactForceCap);
  std::printf(
      "cap 6 N retract: trip at %.3f s (sensed %.2f N, true %.2f N), peak true force %.2f N, tool z %.5f -> "
      "%.5f m (+%.2f mm), contact force at the end %.3f N\n",
      run[trip].t, run[trip].sensed, run[trip].force, peak, z_trip, run.back().z, 1e3 * (run.back().z - z_trip),
      run.back().force);
  EXPECT_LT(peak, 9.0);                            // bounded below the 10 N the task would press
  EXPECT_NEAR(run.back().z - z_trip, 0.02, 1e-3);  // 2 cm up, along the force
  EXPECT_EQ(run.back().force, 0.0);                // off the surface
  // at 5 cm/s: half way (1 cm) about 0.2 s after the trip, the tool lagging its reference a little
  const std::size_t half = static_cast<std::size_t>(trip) + 200;
  EXPECT_NEAR(run[half].z - z_trip, 0.01, 2e-3);
}

TEST(ContactForceCapSim, HoldRelievesTheForceAtTheSurface) {
  const auto run = run_paper(paper_graph("safety: {max_contact_force: {norm: 6, reaction: hold}}"), 1.0, 2.0);
  const long trip = first_with(run, kFaultContactForceCap);
  ASSERT_GT(trip, 0);
  double peak = 0.0;
  for (std::size_t k = 0; k < run.size(); ++k) peak = std::max(peak, run[k].force);
  std::printf("cap 6 N hold: trip at %.3f s, peak %.2f N, force at the end %.3f N, tool z %.5f m\n", run[trip].t, peak,
              run.back().force, run.back().z);
  EXPECT_LT(peak, 9.0);
  EXPECT_LT(run.back().force, 1.0);       // the reference at the tool: no spring pressing
  EXPECT_NEAR(run.back().z, -0.5, 2e-4);  // still at the surface
}

}  // namespace
}  // namespace mvdc::sim
