#include "sim/simulation.h"

#include <stdexcept>
#include <string>

#include "sim/urdf_arm.h"

namespace mvdc::sim {

Simulation::Simulation(const SimulationConfig& config, const RobotFactory& make_robot) : config_(config) {
  if (!(config.control_dt > 0.0)) {
    throw std::invalid_argument("Simulation: control_dt must be > 0 s, got " + std::to_string(config.control_dt));
  }
  if (config.substeps < 1) {
    throw std::invalid_argument("Simulation: substeps must be >= 1, got " + std::to_string(config.substeps));
  }
  world_ = std::make_unique<World>(config.gravity);
  robot_ = make_robot(*world_);
  if (!robot_) throw std::invalid_argument("Simulation: the robot factory returned no robot");
  environment_ = std::make_unique<Environment>(*world_, *robot_);
  environment_->set_tool(config.tool);
  force_sensor_ = std::make_unique<ForceSensor>(config.force_sensor, config.control_dt, robot_->task_axes());
  if (config.wrist) {
    wrist_arm_ = dynamic_cast<const UrdfArm*>(robot_.get());
    if (!wrist_arm_) {
      throw std::invalid_argument(
          "Simulation: a wrist force/torque sensor needs a robot with an orientation (a URDF arm)");
    }
    wrist_ = std::make_unique<WristSensor>(*config.wrist, config.control_dt, config.gravity);
  }
  proximity_.reserve(kMaxProximityChannels);
  sensed_ = SensorSignals(robot_->task_axes());
  true_force_.setZero(robot_->task_axes());
}

Simulation::Simulation(const SimulationConfig& config, const PlanarArmParams& arm)
    : Simulation(config,
                 [&arm](World& w) -> std::unique_ptr<RobotModel> { return std::make_unique<PlanarArm>(w, arm); }) {}

Simulation::~Simulation() = default;

void Simulation::set_joint_state(const JointVector& q, const JointVector& dq) {
  robot_->set_joint_state(q, dq);
  const bool instant = config_.force_sensor.sample == ForceSampling::kControlInstant;
  // the contact at this state, computed once for the force sensor and the wrist sensor
  const Environment::Wrench3 now = instant || wrist_ ? environment_->contact_wrench_now() : Environment::Wrench3{};
  if (instant) {
    force_sensor_->reset(AxisVector::Zero(robot_->task_axes()));
    sensed_.force = force_sensor_->update(robot_->task_force(now.force));
  }
  if (wrist_) {
    update_wrist_kinematics(now.force, now.moment, true);
    sensed_.wrench = wrist_->reset(wrist_kinematics_);
  }
  measure_proximity();
}

void Simulation::update_wrist_kinematics(const Eigen::Vector3d& f_world, const Eigen::Vector3d& m_world, bool first) {
  Eigen::Isometry3d pose;
  Eigen::Vector3d v_origin, omega;
  wrist_arm_->tool_link_motion(pose, v_origin, omega);
  WristKinematics& k = wrist_kinematics_;
  k.tool_rotation = pose.linear();
  k.tool_origin = pose.translation();
  k.contact_force = f_world;
  k.contact_point = robot_->tool_point_world();
  k.contact_moment = m_world;
  // the CoM's velocity now; its difference over the period is the mean acceleration of the
  // period, the one Bullet's step integrated (exact for one physics substep); 0 at a new state
  const Eigen::Vector3d v_com = v_origin + omega.cross(wrist_->tool_center_of_mass_world(k) - k.tool_origin);
  k.com_acceleration = first ? Eigen::Vector3d::Zero() : Eigen::Vector3d((v_com - com_velocity_) / config_.control_dt);
  com_velocity_ = v_com;
}

int Simulation::add_proximity_sensor(const Eigen::Vector3d& direction, double max_range) {
  if (proximity_channels() >= kMaxProximityChannels) {
    throw std::invalid_argument("Simulation: at most " + std::to_string(kMaxProximityChannels) + " proximity channels");
  }
  proximity_.emplace_back(*world_, *robot_, direction, max_range);
  const int channel = proximity_channels() - 1;
  sensed_.proximity[static_cast<std::size_t>(channel)] = proximity_.back().measure();
  return channel;
}

const ProximitySensor& Simulation::proximity_sensor(int channel) const {
  if (channel < 0 || channel >= proximity_channels()) {
    throw std::out_of_range("Simulation: no proximity channel " + std::to_string(channel));
  }
  return proximity_[static_cast<std::size_t>(channel)];
}

void Simulation::advance(const JointVector& tau) {
  if (tau.size() != robot_->dof()) {
    throw std::invalid_argument("Simulation::advance: tau has " + std::to_string(tau.size()) +
                                " entries, the robot has " + std::to_string(robot_->dof()) + " joints");
  }
  robot_->apply_joint_torques(tau);
  world_->step(config_.control_dt, config_.substeps);
  ++steps_;
  true_force_world_ = environment_->contact_force();
  true_moment_world_ = environment_->contact_moment();
  true_force_ = robot_->task_force(true_force_world_);
  // sampled at the control instant: the contact at the new state, computed once for both sensors
  // (the tool's kinematics and every penalty point of a disc); else the last physics step's
  const bool instant = config_.force_sensor.sample == ForceSampling::kControlInstant;
  const Environment::Wrench3 now =
      instant ? environment_->contact_wrench_now() : Environment::Wrench3{true_force_world_, true_moment_world_};
  sensed_.force = force_sensor_->update(instant ? robot_->task_force(now.force) : true_force_);
  ++sensed_.force_sample;  // one new sample per control period
  if (wrist_) {
    update_wrist_kinematics(now.force, now.moment, false);
    sensed_.wrench = wrist_->update(wrist_kinematics_);
  }
  measure_proximity();
}

RobotState Simulation::state() const {
  RobotState s;
  robot_->fill_state(s);
  return s;
}

void Simulation::measure_proximity() {
  for (std::size_t i = 0; i < proximity_.size(); ++i) sensed_.proximity[i] = proximity_[i].measure();
}

}  // namespace mvdc::sim
