// The wrist sensor's step allocates nothing (every stage: the wrench, the dead time and low-pass,
// bias, drift, noise). Its own executable: it links the counting allocator.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/wrist_sensor.h"
#include "tests/support/counting_allocator.h"

namespace mvdc::sim {
namespace {

TEST(Realtime, WristSensorUpdateAllocatesNothing) {
  WristSensorParams p;
  p.tool_mass = 0.5;
  p.tool_center_of_mass = Eigen::Vector3d(0, 0, 0.05);
  p.bias << 2, -1, 3, 0.1, 0.1, 0.1;
  p.drift << 0.01, 0.01, 0.01, 0.001, 0.001, 0.001;
  p.noise_std = 0.05;
  p.moment_noise_std = 0.002;
  p.dead_time = 0.005;
  p.time_constant = 0.005;
  WristSensor s(p, 1e-3, Eigen::Vector3d(0, 0, -9.81));
  WristKinematics k;
  s.reset(k);
  double sum = 0.0;
  test::AllocationCount count;
  for (int i = 0; i < 5000; ++i) {
    k.contact_force.z() = 0.002 * i;
    k.com_acceleration.x() = 1e-3 * i;
    sum += s.update(k)[2];
  }
  EXPECT_EQ(count.news(), 0u);
  EXPECT_EQ(count.mallocs(), 0u);
  EXPECT_TRUE(std::isfinite(sum));
}

}  // namespace
}  // namespace mvdc::sim
