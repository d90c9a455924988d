// Which contact force the force sensor samples at a control instant (sensors.force.sample), and the
// loop latency that follows, measured in control steps: the smallest L with
//   sensed_k = f(state_{k-L}) = max(0, K (-0.5 - z_{k-L}) - D v_{z,k-L})   for every step k.
// previous_step (the default): L = dead time / dt + 1; control_instant: L = dead time / dt.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "sim/simulation.h"

namespace mvdc::sim {
namespace {

constexpr double kK = 5.0e4;  // N/m
constexpr double kD = 20.0;   // N*s/m

JointVector jv(double a, double b) {
  JointVector v(2);
  v << a, b;
  return v;
}

struct Record {
  std::vector<double> z, vz;       // tool point at instant k, m and m/s
  std::vector<double> sensed;      // sensor output at instant k (what a controller reads), N
  std::vector<double> true_force;  // force of the physics step that ended at instant k, N
};

// A varying press on the paper's workpiece: a PD toward 1 mm under the face plus 10 + 5 sin(2 pi 7 t) N.
Record press(ForceSampling sample, double dead_time, int steps = 400) {
  SimulationConfig cfg;
  cfg.force_sensor.dead_time = dead_time;
  cfg.force_sensor.sample = sample;
  Simulation sim(cfg, PlanarArmParams{});
  sim.environment().add_box(Eigen::Vector3d(0.5, 0.0, -0.55), Eigen::Vector3d(0.2, 0.1, 0.05), ContactParams{kK, kD});
  AxisVector x0(2);
  x0 << 0.5, -0.4995;
  sim.set_joint_state(sim.robot().inverse_kinematics(x0), jv(0, 0));
  Record r;
  for (int k = 0; k < steps; ++k) {
    const RobotState s = sim.state();
    r.z.push_back(s.x[1]);
    r.vz.push_back(s.dx[1]);
    r.sensed.push_back(sim.sensed().force[1]);
    r.true_force.push_back(sim.true_force()[1]);
    const double t = k * cfg.control_dt;
    const Eigen::Vector2d f(
        300.0 * (0.5 - s.x[0]) - 30.0 * s.dx[0],
        300.0 * (-0.501 - s.x[1]) - 30.0 * s.dx[1] - 10.0 - 5.0 * std::sin(2.0 * std::numbers::pi * 7.0 * t));
    const Eigen::Vector2d tau = s.J.transpose() * f;
    sim.advance(jv(tau[0], tau[1]));
  }
  return r;
}

double contact_force(const Record& r, int k) {
  if (k < 0) return 0.0;  // the sensor's history starts at zero force
  const double pen = -0.5 - r.z[static_cast<std::size_t>(k)];
  return pen > 0.0 ? std::max(0.0, kK * pen - kD * r.vz[static_cast<std::size_t>(k)]) : 0.0;
}

// The latency in steps, or -1 when no L in 0..20 explains every sample.
int latency_steps(const Record& r) {
  for (int L = 0; L <= 20; ++L) {
    bool all = true;
    for (int k = 0; k < static_cast<int>(r.sensed.size()) && all; ++k) {
      all = std::abs(r.sensed[static_cast<std::size_t>(k)] - contact_force(r, k - L)) < 1e-6;
    }
    if (all) return L;
  }
  return -1;
}

TEST(ForceSampling, PreviousStepIsOneStepLaterThanTheDeadTime) {
  for (int n : {0, 3, 10}) {
    const Record r = press(ForceSampling::kPreviousStep, n * 1e-3);
    EXPECT_EQ(latency_steps(r), n + 1) << "dead time " << n << " ms";
  }
}

TEST(ForceSampling, ControlInstantIsTheDeadTimeAlone) {
  for (int n : {0, 3, 10}) {
    const Record r = press(ForceSampling::kControlInstant, n * 1e-3);
    EXPECT_EQ(latency_steps(r), n) << "dead time " << n << " ms";
  }
}

// The sample at instant k is the force the next physics step applies: the trace's true force of
// row k + 1, to rounding (the geometric evaluation agrees with Bullet's manifold).
TEST(ForceSampling, ControlInstantSampleIsTheNextStepsForce) {
  const Record r = press(ForceSampling::kControlInstant, 0.0);
  int in_contact = 0;
  for (std::size_t k = 0; k + 1 < r.sensed.size(); ++k) {
    EXPECT_NEAR(r.sensed[k], r.true_force[k + 1], 1e-9) << "step " << k;
    if (r.sensed[k] > 1.0) ++in_contact;
  }
  EXPECT_GT(in_contact, 300);
}

// The default is what every published number was measured with.
TEST(ForceSampling, DefaultIsPreviousStep) { EXPECT_EQ(ForceSensorParams{}.sample, ForceSampling::kPreviousStep); }

}  // namespace
}  // namespace mvdc::sim
