// One simulated robot in its world: advances one control period at a time. A scenario runner
// drives it as  fill_state() / sensed() -> controller -> advance(tau). No YAML, no controller.
#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "framework/robot_state.h"
#include "framework/sensor_signals.h"
#include "framework/types.h"
#include "sim/environment.h"
#include "sim/force_sensor.h"
#include "sim/planar_arm.h"
#include "sim/proximity_sensor.h"
#include "sim/robot_model.h"
#include "sim/tool_shape.h"
#include "sim/world.h"
#include "sim/wrist_sensor.h"

namespace mvdc::sim {

class UrdfArm;

struct SimulationConfig {
  double control_dt = 1e-3;  ///< control period, s (zero-order hold on the torque)
  int substeps = 1;          ///< physics steps per control period (physics dt = control_dt / substeps)
  Eigen::Vector3d gravity = Eigen::Vector3d(0.0, 0.0, -9.81);  ///< m/s^2, world
  ForceSensorParams force_sensor;
  /// A wrist force/torque sensor (needs a URDF arm): it fills SensorSignals::wrench; its tool's
  /// mass is the caller's to put into the arm's model (UrdfChain::with_payload). The contact force
  /// it feels is the one force_sensor.sample selects.
  std::optional<WristSensorParams> wrist;
  /// The tool's shape (sim/tool_shape.h): a point unless a disc is given (it needs a URDF arm).
  ToolShape tool;
};

class Simulation {
 public:
  /// Builds the robot inside the simulation's world.
  using RobotFactory = std::function<std::unique_ptr<RobotModel>(World&)>;

  /// Throws std::invalid_argument on a bad config (control_dt <= 0, substeps < 1, force sensor,
  /// wrist sensor, a wrist sensor on a robot that is not a URDF arm, a tool shape: Environment::set_tool).
  Simulation(const SimulationConfig& config, const RobotFactory& make_robot);
  /// Convenience: the planar arm.
  Simulation(const SimulationConfig& config, const PlanarArmParams& arm);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Sets the robot's joint state (rad, rad/s) and refreshes the proximity readings. With
  /// ForceSampling::kControlInstant it also starts the force sensor's history again: zero force
  /// before this instant, and this instant's contact force as its first sample.
  void set_joint_state(const JointVector& q, const JointVector& dq);

  /// Adds a proximity channel (index = return value = SensorSignals::proximity slot), measured
  /// now and after every advance(). At most kMaxProximityChannels. direction: world; range: m.
  int add_proximity_sensor(const Eigen::Vector3d& direction, double max_range);

  /// One control period: holds tau (N*m, on top of the robot's gravity compensation) for
  /// `substeps` physics steps, then updates the true force and the sensor outputs (the force
  /// sensor fed per config.force_sensor.sample).
  void advance(const JointVector& tau);

  /// Robot state now (filled by the robot).
  void fill_state(RobotState& state) const { robot_->fill_state(state); }
  RobotState state() const;
  /// What the controller sees: force-sensor output (task axes, N), proximity distances (m) and,
  /// with a wrist sensor, its reading (`wrench`, sensor frame, N and N*m).
  const SensorSignals& sensed() const { return sensed_; }
  /// True contact force of the environment ON the tool during the last physics step: task axes / world.
  const AxisVector& true_force() const { return true_force_; }
  const Eigen::Vector3d& true_force_world() const { return true_force_world_; }
  /// Its moment about the tool point, N*m, world (0 for a point tool: sim/tool_shape.h).
  const Eigen::Vector3d& true_moment_world() const { return true_moment_world_; }
  /// The tangential (friction) part of true_force_world(), N, world.
  const Eigen::Vector3d& true_friction_force_world() const { return environment_->friction_force(); }

  double time() const { return static_cast<double>(steps_) * config_.control_dt; }  ///< s
  long steps() const { return steps_; }                                             ///< control periods advanced
  double control_dt() const { return config_.control_dt; }
  const SimulationConfig& config() const { return config_; }

  World& world() { return *world_; }
  RobotModel& robot() { return *robot_; }
  const RobotModel& robot() const { return *robot_; }
  Environment& environment() { return *environment_; }
  ForceSensor& force_sensor() { return *force_sensor_; }
  const ProximitySensor& proximity_sensor(int channel) const;
  /// The wrist sensor (nullptr without one) and what it was fed at the last control instant.
  const WristSensor* wrist_sensor() const { return wrist_.get(); }
  const WristKinematics& wrist_kinematics() const { return wrist_kinematics_; }
  int proximity_channels() const { return static_cast<int>(proximity_.size()); }

 private:
  void measure_proximity();
  /// The wrist sensor's input now: the tool link's pose, the contact force `f_world` at the tool
  /// point and its moment `m_world` about it, and the tool CoM's acceleration over the last period
  /// (its velocity difference / dt).
  void update_wrist_kinematics(const Eigen::Vector3d& f_world, const Eigen::Vector3d& m_world, bool first);

  SimulationConfig config_;
  // Declaration order = construction order; destruction runs backwards (world last).
  std::unique_ptr<World> world_;
  std::unique_ptr<RobotModel> robot_;
  std::unique_ptr<Environment> environment_;
  std::unique_ptr<ForceSensor> force_sensor_;
  std::vector<ProximitySensor> proximity_;
  std::unique_ptr<WristSensor> wrist_;
  const UrdfArm* wrist_arm_ = nullptr;
  WristKinematics wrist_kinematics_;
  Eigen::Vector3d com_velocity_ = Eigen::Vector3d::Zero();  // of the tool's CoM at the last instant, m/s
  SensorSignals sensed_;
  AxisVector true_force_;
  Eigen::Vector3d true_force_world_ = Eigen::Vector3d::Zero();
  Eigen::Vector3d true_moment_world_ = Eigen::Vector3d::Zero();
  long steps_ = 0;
};

}  // namespace mvdc::sim
