// The simulated wrist force/torque sensor (sim/wrist_sensor.h) against closed forms: the tool's
// weight at rest in two orientations, a contact force rotated into the sensor frame and its moment,
// the tool's inertial force, dead time and low-pass, drift and noise; the tool as a payload of the
// URDF arm (UrdfChain::with_payload), and the sensor in the Simulation on the Panda held at rest.
#include "sim/wrist_sensor.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Geometry>

#include "sim/simulation.h"
#include "sim/urdf_arm.h"

namespace mvdc::sim {
namespace {

const std::string kPanda = std::string(MVDC_SOURCE_DIR) + "/models/panda/panda.urdf";
const Eigen::Vector3d kGravity(0.0, 0.0, -9.81);

Eigen::Matrix3d rpy(double roll, double pitch, double yaw) {  // deg, R = Rz(yaw) Ry(pitch) Rx(roll)
  const double k = M_PI / 180.0;
  return (Eigen::AngleAxisd(yaw * k, Eigen::Vector3d::UnitZ()) *
          Eigen::AngleAxisd(pitch * k, Eigen::Vector3d::UnitY()) *
          Eigen::AngleAxisd(roll * k, Eigen::Vector3d::UnitX()))
      .toRotationMatrix();
}

Wrench wrench(double fx, double fy, double fz, double tx, double ty, double tz) {
  Wrench w;
  w << fx, fy, fz, tx, ty, tz;
  return w;
}

// a 0.5 kg tool 6 cm beyond a sensor rotated 90 deg about the tool z, with a bias
WristSensorParams tool_params() {
  WristSensorParams p;
  p.rotation = rpy(0, 0, 90);
  p.position = Eigen::Vector3d(0.0, 0.0, -0.04);
  p.tool_mass = 0.5;
  p.tool_center_of_mass = Eigen::Vector3d(0.01, -0.02, 0.06);
  p.bias = wrench(2, -1, 3, 0.05, -0.02, 0.01);
  return p;
}

TEST(WristSensor, AtRestInTheAirReadsTheToolsWeightInTheSensorFrame) {
  const WristSensorParams p = tool_params();
  for (const Eigen::Matrix3d& R_wt : {rpy(180, 0, 0), rpy(30, -50, 120)}) {
    WristSensor s(p, 1e-3, kGravity);
    WristKinematics k;
    k.tool_rotation = R_wt;
    k.tool_origin = Eigen::Vector3d(0.3, 0.1, 0.5);
    const Eigen::Matrix3d R_ws = R_wt * p.rotation;
    const Eigen::Vector3d f = R_ws.transpose() * (p.tool_mass * kGravity);  // R_ws^T m g
    const Eigen::Vector3d m = p.tool_center_of_mass.cross(f);               // c x F
    s.reset(k);
    for (int i = 0; i < 3; ++i) {
      const Wrench& w = i == 0 ? s.reading() : s.update(k);
      for (int a = 0; a < 3; ++a) {
        EXPECT_NEAR(w[a], f[a] + p.bias[a], 1e-9) << "force " << a;
        EXPECT_NEAR(w[a + 3], m[a] + p.bias[a + 3], 1e-9) << "moment " << a;
      }
    }
    // the weight has the tool's magnitude in every orientation
    EXPECT_NEAR((s.reading().head<3>() - p.bias.head<3>()).norm(), 0.5 * 9.81, 1e-9);
  }
  // the two orientations read differently (the frame turns with the flange)
  WristSensor a(p, 1e-3, kGravity), b(p, 1e-3, kGravity);
  WristKinematics ka, kb;
  ka.tool_rotation = rpy(180, 0, 0);
  kb.tool_rotation = rpy(30, -50, 120);
  EXPECT_GT((a.reset(ka) - b.reset(kb)).head<3>().norm(), 1.0);
}

TEST(WristSensor, AContactForceShowsUpRotatedIntoTheSensorFrame) {
  WristSensorParams p = tool_params();
  p.tool_mass = 0.0;  // the contact alone
  p.bias.setZero();
  WristSensor s(p, 1e-3, kGravity);
  WristKinematics k;
  k.tool_rotation = rpy(180, 0, 0);  // pointing down, like the Panda's TCP at "ready"
  k.tool_origin = Eigen::Vector3d(0.3, 0.0, 0.5);
  k.contact_force = Eigen::Vector3d(1.5, -2.0, 10.0);  // N, world
  k.contact_point = Eigen::Vector3d(0.3, 0.0, 0.38);   // 12 cm below the tool-link origin
  const Wrench w = s.reset(k);
  // R_ws = Rx(180) Rz(90): world (fx, fy, fz) reads (-fy, -fx, -fz) in the sensor frame
  EXPECT_NEAR(w[0], 2.0, 1e-12);
  EXPECT_NEAR(w[1], -1.5, 1e-12);
  EXPECT_NEAR(w[2], -10.0, 1e-12);
  // the moment about the sensor origin (0.04 m above the tool-link origin: the contact is 0.16 m
  // along the sensor's +z): r x F = (0, 0, 0.16) x (2, -1.5, -10) = (0.24, 0.32, 0)
  EXPECT_NEAR(w[3], 0.24, 1e-12);
  EXPECT_NEAR(w[4], 0.32, 1e-12);
  EXPECT_NEAR(w[5], 0.0, 1e-12);
  // and back to the world: R_ws F = F_contact
  EXPECT_LT((s.sensor_rotation(k) * w.head<3>() - k.contact_force).norm(), 1e-12);
}

TEST(WristSensor, TheToolsAccelerationTakesItsInertialForceOff) {
  WristSensorParams p = tool_params();
  p.bias.setZero();
  WristSensor s(p, 1e-3, kGravity);
  WristKinematics k;
  k.tool_rotation = rpy(10, 20, 30);
  k.com_acceleration = Eigen::Vector3d(0.5, -1.0, 2.0);  // m/s^2
  const Eigen::Matrix3d R_ws = k.tool_rotation * p.rotation;
  const Eigen::Vector3d f = R_ws.transpose() * (p.tool_mass * (kGravity - k.com_acceleration));
  const Wrench w = s.reset(k);
  EXPECT_LT((w.head<3>() - f).norm(), 1e-12);
  EXPECT_LT((w.tail<3>() - p.tool_center_of_mass.cross(f)).norm(), 1e-12);
}

TEST(WristSensor, DeadTimeAndLowPassAreTheForceSensorsOnSixAxes) {
  WristSensorParams p;
  p.dead_time = 0.003;
  p.time_constant = 0.01;
  const double dt = 1e-3;
  WristSensor s(p, dt, kGravity);
  WristKinematics k;
  s.reset(k);  // zero
  k.contact_force = Eigen::Vector3d(0, 0, 4.0);
  k.contact_point = Eigen::Vector3d(0.1, 0, 0);  // moment ty = -(0.1 * 4) = -0.4
  const double alpha = -std::expm1(-dt / p.time_constant);
  for (int i = 1; i <= 20; ++i) {
    const Wrench& w = s.update(k);
    // the step enters the filter at sample 4 (3 samples of dead time)
    const int n = std::max(0, i - 3);
    const double fraction = 1.0 - std::pow(1.0 - alpha, n);
    EXPECT_NEAR(w[2], 4.0 * fraction, 1e-12) << "sample " << i;
    EXPECT_NEAR(w[4], -0.4 * fraction, 1e-12) << "sample " << i;
  }
}

TEST(WristSensor, DriftAccumulatesAtItsRate) {
  WristSensorParams p;
  p.bias = wrench(2, -1, 3, 0.1, 0.2, 0.3);
  p.drift = wrench(0.01, -0.02, 0.05, 0.001, 0.0, -0.002);  // per s
  WristSensor s(p, 1e-3, kGravity);
  WristKinematics k;
  EXPECT_LT((s.reset(k) - p.bias).norm(), 1e-15);
  for (int i = 0; i < 2500; ++i) s.update(k);
  EXPECT_NEAR(s.time(), 2.5, 1e-12);
  for (int a = 0; a < 6; ++a) EXPECT_NEAR(s.reading()[a], p.bias[a] + 2.5 * p.drift[a], 1e-12) << a;
  s.reset(k);  // time 0 again
  EXPECT_LT((s.reading() - p.bias).norm(), 1e-15);
}

TEST(WristSensor, NoiseHasItsStandardDeviationAndIsSeeded) {
  WristSensorParams p;
  p.noise_std = 0.2;           // N
  p.moment_noise_std = 0.004;  // N*m
  p.seed = 7;
  WristSensor s(p, 1e-3, kGravity), twin(p, 1e-3, kGravity);
  WristKinematics k;
  s.reset(k);
  twin.reset(k);
  const int n = 20000;
  Wrench sum = Wrench::Zero(), sum2 = Wrench::Zero();
  bool same = true;
  for (int i = 0; i < n; ++i) {
    const Wrench w = s.update(k);
    same = same && w == twin.update(k);
    sum += w;
    sum2 += w.cwiseProduct(w);
  }
  EXPECT_TRUE(same);
  for (int a = 0; a < 6; ++a) {
    const double mean = sum[a] / n;
    const double std = std::sqrt(sum2[a] / n - mean * mean);
    const double expected = a < 3 ? p.noise_std : p.moment_noise_std;
    std::printf("axis %d: mean %.3g, std %.5g (expected %.5g)\n", a, mean, std, expected);
    EXPECT_NEAR(std, expected, 0.03 * expected) << a;
    EXPECT_LT(std::abs(mean), 4.0 * expected / std::sqrt(n)) << a;
  }
}

TEST(WristSensor, BadParametersThrow) {
  auto fails = [](WristSensorParams p, const std::string& message) {
    try {
      WristSensor s(p, 1e-3, kGravity);
      ADD_FAILURE() << "no exception for " << message;
    } catch (const std::invalid_argument& e) {
      EXPECT_EQ(std::string(e.what()), message);
    }
  };
  WristSensorParams p;
  p.tool_mass = -1;
  fails(p, "WristSensor: tool mass must be >= 0 kg, got -1");
  p = WristSensorParams();
  p.rotation(0, 0) = 2;
  fails(p, "WristSensor: the sensor frame's rotation is not a rotation matrix");
  p = WristSensorParams();
  p.noise_std = -0.1;
  fails(p, "WristSensor: noise_std must be >= 0 N, got -0.1");
  p = WristSensorParams();
  p.dead_time = 0.0015;
  fails(p,
        "ForceSensor: dead time 0.0015 s is not a multiple of the control period 0.001 s (within 1e-9 s); use e.g. "
        "0.002 s");
}

// --- the tool on the arm --------------------------------------------------------------------

JointVector ready() {
  JointVector q(7);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  return q;
}

TEST(WristPayload, TheToolsMassIsInTheArmsGravityTorque) {
  const auto chain = UrdfChain::load(kPanda, "panda_tcp");
  const Eigen::Vector3d com(0.01, -0.02, 0.05);  // tool-link frame
  const double m = 0.5;
  const auto loaded = chain->with_payload(m, com);
  EXPECT_DOUBLE_EQ(loaded->payload_mass(), 0.5);
  EXPECT_NEAR(loaded->joints().back().mass, chain->joints().back().mass + m, 1e-12);
  for (const JointVector& q : {ready(), JointVector(JointVector::Constant(7, 0.3))}) {
    // G grows by the payload's own: -J_c^T m g, J_c the Jacobian of its CoM
    const Eigen::Vector3d c = chain->tool_link_pose(q) * com;
    const JointVector expected = chain->gravity_torque(q, kGravity) -
                                 JointVector(chain->jacobian(q, c).topRows<3>().transpose() * (m * kGravity));
    EXPECT_LT((loaded->gravity_torque(q, kGravity) - expected).cwiseAbs().maxCoeff(), 1e-12);
    // the mass matrix by the payload's m J_c^T J_c (a point mass)
    const Eigen::MatrixXd Jc = chain->jacobian(q, c).topRows<3>();
    const Eigen::MatrixXd dM = loaded->mass_matrix(q) - chain->mass_matrix(q);
    EXPECT_LT((dM - m * Jc.transpose() * Jc).cwiseAbs().maxCoeff(), 1e-12);
  }
  EXPECT_THROW(chain->with_payload(-0.1, com), std::invalid_argument);
}

TEST(WristPayload, ThePandaHoldsItsToolAtRestAndTheSensorReadsItsWeight) {
  WristSensorParams w = tool_params();
  SimulationConfig config;
  config.wrist = w;
  UrdfArmParams arm;
  arm.chain =
      UrdfChain::load(kPanda, "panda_tcp")->with_payload(w.tool_mass, w.position + w.rotation * w.tool_center_of_mass);
  arm.tool_offset = Eigen::Vector3d(0, 0, 0.02);
  Simulation sim(config,
                 [&](World& world) -> std::unique_ptr<RobotModel> { return std::make_unique<UrdfArm>(world, arm); });
  for (const JointVector& q0 :
       {ready(), JointVector((JointVector(7) << 0.3, 0.5, -0.7, -1.2, 0.9, 1.8, -0.4).finished())}) {
    sim.set_joint_state(q0, JointVector::Zero(7));
    const Eigen::Matrix3d R_ws = sim.wrist_sensor()->sensor_rotation(sim.wrist_kinematics());
    const Eigen::Vector3d f = R_ws.transpose() * (w.tool_mass * kGravity);
    Wrench expected;
    expected << f, w.tool_center_of_mass.cross(f);
    expected += w.bias;
    double drift_q = 0.0, error = (sim.sensed().wrench - expected).cwiseAbs().maxCoeff();
    for (int i = 0; i < 1000; ++i) {  // 1 s
      sim.advance(JointVector::Zero(7));
      drift_q = std::max(drift_q, (sim.robot().joint_positions() - q0).cwiseAbs().maxCoeff());
      error = std::max(error, (sim.sensed().wrench - expected).cwiseAbs().maxCoeff());
    }
    std::printf("tool at rest for 1 s: joint drift %.3g rad, largest reading error %.3g\n", drift_q, error);
    EXPECT_LT(drift_q, 1e-9);  // the gravity compensation carries the tool (measured: below 1e-13 rad)
    EXPECT_LT(error, 1e-9);    // R_ws^T m g + bias, c x F + bias (measured: below 3e-13)
  }
}

TEST(WristPayload, AWristSensorNeedsAUrdfArm) {
  SimulationConfig config;
  config.wrist = WristSensorParams();
  try {
    Simulation sim(config, PlanarArmParams());
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "Simulation: a wrist force/torque sensor needs a robot with an orientation (a URDF arm)");
  }
}

}  // namespace
}  // namespace mvdc::sim
