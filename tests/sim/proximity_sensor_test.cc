// Proximity sensor: exact distances, range, robot links ignored.
#include "sim/proximity_sensor.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "sim/simulation.h"

namespace mvdc::sim {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

JointVector jv(double a, double b) {
  JointVector v(2);
  v << a, b;
  return v;
}

void start_at(Simulation& sim, double x, double z) {
  AxisVector x0(2);
  x0 << x, z;
  sim.set_joint_state(sim.robot().inverse_kinematics(x0), jv(0, 0));
}

TEST(ProximitySensor, DistanceToTheWorkpieceIsExact) {
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  sim.environment().add_box(Eigen::Vector3d(0.5, 0.0, -0.55), Eigen::Vector3d(0.2, 0.1, 0.05));
  const int down = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.3);
  const int tilted = sim.add_proximity_sensor(Eigen::Vector3d(0.3, 0, -1), 0.3);  // normalized inside
  for (double gap : {0.002, 0.02, 0.05, 0.2, 0.29}) {
    start_at(sim, 0.5, -0.5 + gap);
    EXPECT_NEAR(sim.sensed().proximity[down], gap, 1e-6) << "gap " << gap;
    EXPECT_NEAR(sim.proximity_sensor(down).measure(), gap, 1e-6);
    const double slant = gap * std::sqrt(1.0 + 0.09);
    if (slant < 0.3) {
      EXPECT_NEAR(sim.sensed().proximity[tilted], slant, 1e-6) << "gap " << gap;
    }
  }
  // Updated by advance() too (the arm falls: no compensation needed for the check, keep it on).
  start_at(sim, 0.5, -0.45);
  sim.advance(jv(0, 0));
  EXPECT_NEAR(sim.sensed().proximity[down], 0.05, 1e-6);
  // Unused channels stay +inf.
  EXPECT_EQ(sim.sensed().proximity[2], kInf);
}

TEST(ProximitySensor, NothingWithinRangeIsInfinity) {
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  sim.environment().add_box(Eigen::Vector3d(0.5, 0.0, -0.55), Eigen::Vector3d(0.2, 0.1, 0.05));
  const int down = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.1);
  const int up = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, 1), 1.0);
  start_at(sim, 0.5, -0.35);  // gap 0.15 > range 0.1
  EXPECT_EQ(sim.sensed().proximity[down], kInf);
  EXPECT_EQ(sim.sensed().proximity[up], kInf);
  start_at(sim, 0.5, -0.45);
  EXPECT_NEAR(sim.sensed().proximity[down], 0.05, 1e-6);
  // Removed objects are not seen.
  sim.environment().remove(0);
  EXPECT_EQ(sim.proximity_sensor(down).measure(), kInf);
}

TEST(ProximitySensor, RobotLinksAreIgnored) {
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  sim.environment().add_box(Eigen::Vector3d(0.5, 0.0, -0.55), Eigen::Vector3d(0.2, 0.1, 0.05));
  const int down = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.3);
  start_at(sim, 0.5, -0.45);
  // A second arm whose 2 cm tip sphere sits in the ray at z = -0.47 (stretched along +x).
  PlanarArmParams other;
  other.tip_radius = 0.02;
  other.base_position = Eigen::Vector3d(0.5 - 1.0, 0.0, -0.47);
  PlanarArm intruder(sim.world(), other);
  intruder.set_joint_state(jv(0, 0), jv(0, 0));
  ASSERT_NEAR((intruder.tool_point_world() - Eigen::Vector3d(0.5, 0, -0.47)).norm(), 0.0, 1e-12);
  sim.world().update_aabbs();
  EXPECT_NEAR(sim.proximity_sensor(down).measure(), 0.05, 1e-6);
  // The same sphere as an environment object is seen: 0.02 - 0.02 = 0... use a small box instead.
  sim.environment().add_box(Eigen::Vector3d(0.5, 0.0, -0.47), Eigen::Vector3d(0.01, 0.01, 0.01));
  EXPECT_NEAR(sim.proximity_sensor(down).measure(), 0.01, 1e-6);
}

TEST(ProximitySensor, RejectsBadArguments) {
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  EXPECT_THROW(sim.add_proximity_sensor(Eigen::Vector3d::Zero(), 0.3), std::invalid_argument);
  EXPECT_THROW(sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.0), std::invalid_argument);
  for (int i = 0; i < kMaxProximityChannels; ++i) sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.3);
  EXPECT_THROW(sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.3), std::invalid_argument);
}

}  // namespace
}  // namespace mvdc::sim
