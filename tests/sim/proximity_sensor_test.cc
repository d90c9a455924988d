// Proximity sensor: exact distances, range, robot links ignored, and a finite reading in contact
// (0 while the tool point is pressed into the face the ray looks into).
#include "sim/proximity_sensor.h"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>
#include <Eigen/Geometry>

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

// The paper's workpiece: top face z = -0.5, x in [0.3, 0.7].
Environment::ObjectId add_workpiece(Simulation& sim) {
  return sim.environment().add_box(Eigen::Vector3d(0.5, 0.0, -0.55), Eigen::Vector3d(0.2, 0.1, 0.05));
}

// Issue 18.1: once the tool point was inside the workpiece the ray started inside the box, Bullet
// reported no hit and the reading jumped to +inf for the whole contact.
TEST(ProximitySensor, ApproachContactAndLeavingStayFinite) {
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  add_workpiece(sim);
  const int down = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.05);
  struct Pose {
    double z, reading;
  };
  const Pose poses[] = {
      {-0.46, 0.04},   {-0.49, 0.01}, {-0.4999, 1e-4},  // approach: the gap
      {-0.5, 0.0},                                      // on the face: touching
      {-0.5002, 0.0},  {-0.501, 0.0},                   // pressed in 0.2 mm, 1 mm: touching
      {-0.4998, 2e-4}, {-0.47, 0.03},                   // leaving: the gap again
  };
  for (const Pose& p : poses) {
    start_at(sim, 0.5, p.z);
    EXPECT_NEAR(sim.sensed().proximity[down], p.reading, 1e-6) << "z " << p.z;
  }
  // the last nanometres before the face (Bullet's own ray misses a face closer than ~1e-8 m)
  for (double gap : {1e-7, 1e-8, 1e-9, 1e-10}) {
    start_at(sim, 0.5, -0.5 + gap);
    const double exact = sim.robot().tool_point_world().z() + 0.5;  // the IK's own rounding, ~1e-16 m
    EXPECT_NEAR(sim.sensed().proximity[down], exact, 1e-13) << "gap " << gap;
  }
}

// Grazing: pressed 0.2 mm into the top face, only a ray that looks into that face reads 0; a ray
// along the face sees the wall ahead, a ray away from it nothing. Past the edge the tool is outside.
TEST(ProximitySensor, InsideOnlyTheTouchedFaceReadsZero) {
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  add_workpiece(sim);
  sim.environment().add_box(Eigen::Vector3d(0.56, 0.0, -0.45), Eigen::Vector3d(0.01, 0.1, 0.1));  // wall, face x = 0.55
  const int down = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.05);
  const int slanted = sim.add_proximity_sensor(Eigen::Vector3d(-1, 0, -1), 0.05);
  const int along = sim.add_proximity_sensor(Eigen::Vector3d(1, 0, 0), 0.1);
  const int up = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, 1), 0.05);
  const int back = sim.add_proximity_sensor(Eigen::Vector3d(-1, 0, 0), 0.1);
  start_at(sim, 0.5, -0.5002);
  EXPECT_EQ(sim.sensed().proximity[down], 0.0);
  EXPECT_EQ(sim.sensed().proximity[slanted], 0.0);
  EXPECT_NEAR(sim.sensed().proximity[along], 0.05, 1e-6);
  EXPECT_EQ(sim.sensed().proximity[up], kInf);
  EXPECT_EQ(sim.sensed().proximity[back], kInf);
  // grazing from above: the ray along the face, 0.1 mm over it
  start_at(sim, 0.5, -0.4999);
  EXPECT_NEAR(sim.sensed().proximity[down], 1e-4, 1e-6);
  EXPECT_NEAR(sim.sensed().proximity[along], 0.05, 1e-6);
  // slid over the edge at x = 0.7, still 0.2 mm below the face: outside, nothing below
  start_at(sim, 0.7002, -0.5002);
  EXPECT_EQ(sim.sensed().proximity[down], kInf);
}

// A half-space and a tilted box: the face normal in the world decides.
TEST(ProximitySensor, InsideAPlaneAndATiltedBoxReadsZero) {
  {
    Simulation sim(SimulationConfig{}, PlanarArmParams{});
    sim.environment().add_plane(Eigen::Vector3d(0, 0, 1), -0.5);
    const int down = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.05);
    const int up = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, 1), 0.05);
    start_at(sim, 0.5, -0.4997);
    EXPECT_NEAR(sim.sensed().proximity[down], 3e-4, 1e-6);
    start_at(sim, 0.5, -0.5003);
    EXPECT_EQ(sim.sensed().proximity[down], 0.0);
    EXPECT_EQ(sim.sensed().proximity[up], kInf);
  }
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  const Eigen::Quaterniond tilt(Eigen::AngleAxisd(0.5, Eigen::Vector3d::UnitY()));
  const Eigen::Vector3d normal = tilt * Eigen::Vector3d::UnitZ();  // of the top face
  const Eigen::Vector3d touch(0.5, 0.0, -0.5);                     // 0.2 mm under the top face
  sim.environment().add_box(touch - (0.05 - 0.0002) * normal, Eigen::Vector3d(0.2, 0.1, 0.05), {}, tilt);
  const int into = sim.add_proximity_sensor(-normal, 0.05);
  const int away = sim.add_proximity_sensor(normal, 0.05);
  start_at(sim, touch.x(), touch.z());
  EXPECT_EQ(sim.sensed().proximity[into], 0.0);
  EXPECT_EQ(sim.sensed().proximity[away], kInf);
  const Eigen::Vector3d above = touch + 0.0012 * normal;  // 1 mm over the face
  start_at(sim, above.x(), above.z());
  EXPECT_NEAR(sim.sensed().proximity[into], 0.001, 1e-6);
}

// In the closed loop: a PD on the tool point presses it 0.2 mm into the workpiece (target 5 mm
// under the face) and lifts it off again (target 1 cm over it); the reading is the gap
// max(0, z + 0.5) at every step, never +inf while the tool touches.
TEST(ProximitySensor, ReadsTheGapAtEveryStepOfAPressAndALift) {
  Simulation sim(SimulationConfig{}, PlanarArmParams{});
  add_workpiece(sim);
  const int down = sim.add_proximity_sensor(Eigen::Vector3d(0, 0, -1), 0.05);
  start_at(sim, 0.5, -0.49);
  const double kp = 2000.0, kd = 60.0;  // N/m, N*s/m
  int touching = 0, lifted = 0;
  for (int k = 0; k < 2000; ++k) {
    const RobotState s = sim.state();
    const Eigen::Vector2d target(0.5, k < 1000 ? -0.505 : -0.49);
    const Eigen::Vector2d x(s.x[0], s.x[1]), v(s.dx[0], s.dx[1]);
    const Eigen::Vector2d tau = s.J.transpose() * (kp * (target - x) - kd * v);
    sim.advance(jv(tau[0], tau[1]));
    const double z = sim.robot().tool_point_world().z();
    ASSERT_LT(z + 0.5, 0.05) << "step " << k;
    ASSERT_NEAR(sim.sensed().proximity[down], std::max(0.0, z + 0.5), 1e-6) << "step " << k << " z " << z;
    if (z < -0.5) ++touching;
    if (k >= 1000 && z > -0.495) ++lifted;
  }
  EXPECT_GT(touching, 800);  // it did press in
  EXPECT_GT(lifted, 500);    // and it did leave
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
