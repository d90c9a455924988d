// FAKES of the robot interfaces docs/hardware.md programs against: just enough of libfranka
// (franka::Robot, RobotState, Model, Torques), of ros2_control (controller_interface::
// ControllerInterface, loaned state and command interfaces, a controller manager's loop), of a
// wrist force/torque sensor's driver and of a position-servoed arm (UR RTDE servoJ, KUKA FRI
// position mode, Yaskawa-like) for the page's code blocks to compile and run in a test
// (tests/docs/CMakeLists.txt). None of this talks to hardware; the names and signatures follow the
// real libraries (libfranka 0.9, ros2_control Humble) where the examples use them, nothing more.
//
// Under every fake is one simulated arm (fake::World): the tool point is a 2 kg point mass moved
// by the first three joints (x, y, z: J = [I3 0] on the position rows), the next three joints
// turn the tool (J = I3 on the rotation rows, held still: the fake ignores their torque), the
// robot's own gravity compensation is on, and a floor spring (20 000 N/m, world z) sits under the
// tool. The tool points down (its frame is the world's turned 180 deg about x), carries a 0.5 kg
// tool with its centre of mass 5 cm out along the tool z, and a wrist F/T sensor between flange
// and tool reads, in the sensor frame (= the tool frame), the environment's force on the tool plus
// the tool's weight plus a bias of (2, -1, 3) N, (0.1, -0.2, 0.05) N*m.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

#include <Eigen/Geometry>

#include "framework/types.h"

namespace fake {

class ControllerManagerAccess;

/// What the test sets before an example's main() runs.
struct Setup {
  int cycles = 3000;                              ///< control cycles a loop runs (a real one: until stopped)
  std::map<std::string, std::string> parameters;  ///< the ros2 parameters (auto_declare)
};
inline Setup& setup() {
  static Setup s;
  return s;
}

/// What the test reads after the example ran.
struct Result {
  int cycles = 0;              ///< control cycles run
  bool finite = true;          ///< every command finite
  double max_command = 0.0;    ///< largest |torque| (N*m) or |position step| (rad) commanded
  double contact_force = 0.0;  ///< N, the true force of the floor on the tool (+z) at the last cycle
  bool stopped_early = false;  ///< the example ended the loop before setup().cycles
};
inline Result& result() {
  static Result r;
  return r;
}

/// The simulated arm (see the file comment).
class World {
 public:
  static constexpr double kMass = 2.0;                  // kg, the tool point
  static constexpr double kFriction = 5.0;              // N*s/m
  static constexpr double kSurfaceZ = 0.30;             // m, the floor's top
  static constexpr double kSurfaceStiffness = 20000.0;  // N/m
  static constexpr double kSurfaceDamping = 50.0;       // N*s/m
  static constexpr double kToolMass = 0.5;              // kg
  static constexpr double kGravity = 9.81;              // m/s^2, along -z

  explicit World(int joints) : q_(joints, 0.0), dq_(joints, 0.0), q_cmd_(joints, 0.0) {}

  int joints() const { return static_cast<int>(q_.size()); }
  const std::vector<double>& q() const { return q_; }
  const std::vector<double>& dq() const { return dq_; }
  /// The tool point: 3 mm above the floor at q = 0.
  Eigen::Vector3d position() const { return Eigen::Vector3d(0.4 + q_[0], q_[1], kSurfaceZ + 0.003 + q_[2]); }
  Eigen::Vector3d velocity() const { return Eigen::Vector3d(dq_[0], dq_[1], dq_[2]); }
  /// The tool frame in the world: pointing down (180 deg about x).
  Eigen::Matrix3d rotation() const { return Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix(); }
  /// 6 x joints, world frame: linear rows, then angular rows.
  Eigen::MatrixXd jacobian() const {
    Eigen::MatrixXd J = Eigen::MatrixXd::Zero(6, joints());
    for (int i = 0; i < std::min(6, joints()); ++i) J(i, i) = 1.0;
    return J;
  }
  /// N, world: the floor's force on the tool.
  Eigen::Vector3d contact() const {
    const double depth = kSurfaceZ - position().z();
    if (depth <= 0.0) return Eigen::Vector3d::Zero();
    return Eigen::Vector3d(0, 0, std::max(0.0, kSurfaceStiffness * depth - kSurfaceDamping * dq_[2]));
  }
  /// The wrist sensor's raw reading, sensor (= tool) frame: force then moment, with the tool's
  /// weight (quasi-static) and the bias.
  mvdc::Wrench wrist_reading() const {
    const Eigen::Matrix3d R = rotation();
    const Eigen::Vector3d weight = R.transpose() * Eigen::Vector3d(0, 0, -kToolMass * kGravity);
    const Eigen::Vector3d com(0, 0, 0.05), tip(0, 0, 0.1);  // m, sensor frame: the contact is at the tool tip
    const Eigen::Vector3d f_contact = R.transpose() * contact();
    mvdc::Wrench w;
    w.head<3>() = f_contact + weight + Eigen::Vector3d(2, -1, 3);
    w.tail<3>() = com.cross(weight) + tip.cross(f_contact) + Eigen::Vector3d(0.1, -0.2, 0.05);
    return w;
  }
  /// One period with joint torques on top of gravity compensation (the first three move the tool).
  void step_torque(const double* tau, double dt) {
    check(tau);
    const Eigen::Vector3d f = Eigen::Vector3d(tau[0], tau[1], tau[2]) + contact() - kFriction * velocity();
    for (int i = 0; i < 3; ++i) {
      dq_[i] += f[i] / kMass * dt;  // semi-implicit Euler
      q_[i] += dq_[i] * dt;
    }
    finish_cycle();
  }
  /// One period of a position servo: the command delayed by 2 periods, then a first-order joint
  /// servo of 30 Hz bandwidth (a stiff arm: the floor does not push it back).
  void step_position(const double* q_cmd, double dt) {
    check(q_cmd);
    for (int i = 0; i < joints(); ++i)
      result().max_command = std::max(result().max_command, std::abs(q_cmd[i] - q_[i]));
    delayed_.emplace_back(q_cmd, q_cmd + joints());
    if (delayed_.size() > 2) {
      q_cmd_ = delayed_.front();
      delayed_.pop_front();
    }
    const double a = 1.0 - std::exp(-2.0 * M_PI * 30.0 * dt);
    for (int i = 0; i < 3; ++i) {
      const double before = q_[i];
      q_[i] += a * (q_cmd_[i] - q_[i]);
      dq_[i] = (q_[i] - before) / dt;
    }
    finish_cycle();
  }

 private:
  void check(const double* command) {
    for (int i = 0; i < joints(); ++i) {
      if (!std::isfinite(command[i])) result().finite = false;
      result().max_command = std::max(result().max_command, std::abs(command[i]));
    }
  }
  void finish_cycle() {
    ++result().cycles;
    result().contact_force = contact().z();
  }

  std::vector<double> q_, dq_, q_cmd_;
  std::deque<std::vector<double>> delayed_;
};

/// The one simulated arm of a run (made by the first robot interface constructed).
inline World& world(int joints = 7) {
  static World w(joints);
  return w;
}

/// A wrist F/T sensor's driver (e.g. an ATI Net F/T over UDP): the latest sample, without blocking.
class WristSensor {
 public:
  explicit WristSensor(const std::string& /*address*/) {}
  /// fx, fy, fz (N), tx, ty, tz (N*m), sensor frame, as the sensor reports them.
  std::array<double, 6> latest() const {
    const mvdc::Wrench w = world().wrist_reading();
    return {w[0], w[1], w[2], w[3], w[4], w[5]};
  }
  std::uint64_t sample_count() const { return static_cast<std::uint64_t>(result().cycles) + 1; }
};

/// Stands in for a kinematics library (KDL, Pinocchio) built from the robot's URDF.
class Kinematics {
 public:
  void update(const std::vector<double>& q) {
    (void)q;  // the fake's forward kinematics is the world's own
    position_ = world().position();
    rotation_ = world().rotation();
    jacobian_ = world().jacobian();
  }
  const Eigen::Vector3d& tool_position() const { return position_; }
  const Eigen::Matrix3d& tool_rotation() const { return rotation_; }
  const Eigen::MatrixXd& jacobian() const { return jacobian_; }  ///< 6 x joints, world frame

 private:
  Eigen::Vector3d position_ = Eigen::Vector3d::Zero();
  Eigen::Matrix3d rotation_ = Eigen::Matrix3d::Identity();
  Eigen::MatrixXd jacobian_;
};

/// A position-servoed arm's interface (UR RTDE servoJ, KUKA FRI position mode, Yaskawa-like):
/// joint positions and velocities out, a joint position command in, applied by the arm's own
/// servo with its own delay and bandwidth.
class PositionArm {
 public:
  explicit PositionArm(const std::string& /*address*/, int joints = 6) { world(joints); }
  int joints() const { return world().joints(); }
  /// Blocks until the arm's next cycle (the fake: at once); false when the arm ends the session.
  bool wait_for_cycle() {
    if (result().cycles >= setup().cycles) return false;
    return true;
  }
  /// False when the arm has ended the session (a protective stop, a lost connection; the fake:
  /// after setup().cycles cycles).
  bool connected() const { return result().cycles < setup().cycles; }
  const std::vector<double>& joint_positions() const { return world().q(); }
  const std::vector<double>& joint_velocities() const { return world().dq(); }
  /// The command for the next cycle, rad.
  void servo(const std::vector<double>& q, double period) { world().step_position(q.data(), period); }
};

}  // namespace fake

namespace franka {

struct RobotState {
  std::array<double, 7> q{}, dq{};        // rad, rad/s
  std::array<double, 16> O_T_EE{};        // the end effector in the base frame, 4x4 column-major
  std::array<double, 6> O_F_ext_hat_K{};  // N, N*m: estimated wrench the robot applies to the environment, base frame
};

class Duration {
 public:
  explicit Duration(std::uint64_t milliseconds = 0) : ms_(milliseconds) {}
  double toSec() const { return static_cast<double>(ms_) * 1e-3; }
  std::uint64_t toMSec() const { return ms_; }

 private:
  std::uint64_t ms_;
};

struct Torques {
  Torques(const std::array<double, 7>& torques) : tau_J(torques) {}  // NOLINT: implicit, like libfranka's
  std::array<double, 7> tau_J;                                       // N*m, on top of the robot's gravity compensation
  bool motion_finished = false;
};
/// Returned from the callback: this is the last command; control() returns.
inline Torques MotionFinished(Torques command) {
  command.motion_finished = true;
  return command;
}

enum class Frame { kFlange, kEndEffector, kStiffness };

class Model {
 public:
  /// 6x7 column-major: the zero (base-frame) Jacobian of `frame`.
  std::array<double, 42> zeroJacobian(Frame /*frame*/, const RobotState& /*state*/) const {
    const Eigen::MatrixXd J = fake::world().jacobian();
    std::array<double, 42> out{};
    for (int c = 0; c < 7; ++c) {
      for (int r = 0; r < 6; ++r) out[static_cast<std::size_t>(c * 6 + r)] = J(r, c);
    }
    return out;
  }
};

class Exception : public std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Robot {
 public:
  explicit Robot(const std::string& /*hostname*/) { fake::world(7); }
  RobotState readOnce() const { return state(); }
  Model loadModel() const { return Model(); }
  /// Calls `callback` once per millisecond (period 0 on the first call) and applies its torques,
  /// until it returns MotionFinished (the fake also stops after setup().cycles cycles).
  void control(const std::function<Torques(const RobotState&, Duration)>& callback) {
    std::uint64_t period = 0;
    for (int k = 0; k < fake::setup().cycles; ++k) {
      const Torques tau = callback(state(), Duration(period));
      fake::world().step_torque(tau.tau_J.data(), 0.001);
      period = 1;
      if (tau.motion_finished) {
        fake::result().stopped_early = k + 1 < fake::setup().cycles;
        return;
      }
    }
  }

 private:
  static RobotState state() {
    const fake::World& w = fake::world();
    RobotState s;
    std::copy(w.q().begin(), w.q().end(), s.q.begin());
    std::copy(w.dq().begin(), w.dq().end(), s.dq.begin());
    Eigen::Map<Eigen::Matrix4d> T(s.O_T_EE.data());
    T.setIdentity();
    T.topLeftCorner<3, 3>() = w.rotation();
    T.topRightCorner<3, 1>() = w.position();
    const Eigen::Vector3d f = -w.contact();  // the robot's push on the floor
    for (int i = 0; i < 3; ++i) s.O_F_ext_hat_K[static_cast<std::size_t>(i)] = f[i];
    return s;
  }
};

}  // namespace franka

// ros2_control (Humble) ---------------------------------------------------------------------------

namespace rclcpp {
class Time {
 public:
  explicit Time(double seconds = 0.0) : s_(seconds) {}
  double seconds() const { return s_; }

 private:
  double s_;
};
class Duration {
 public:
  explicit Duration(double seconds) : s_(seconds) {}
  double seconds() const { return s_; }

 private:
  double s_;
};
}  // namespace rclcpp

namespace rclcpp_lifecycle {
class State {};
}  // namespace rclcpp_lifecycle

namespace hardware_interface {
inline constexpr char HW_IF_POSITION[] = "position";
inline constexpr char HW_IF_VELOCITY[] = "velocity";
inline constexpr char HW_IF_EFFORT[] = "effort";

class LoanedStateInterface {
 public:
  LoanedStateInterface(std::string name, const double* value) : name_(std::move(name)), value_(value) {}
  const std::string& get_name() const { return name_; }
  double get_value() const { return *value_; }

 private:
  std::string name_;
  const double* value_;
};
class LoanedCommandInterface {
 public:
  LoanedCommandInterface(std::string name, double* value) : name_(std::move(name)), value_(value) {}
  const std::string& get_name() const { return name_; }
  void set_value(double v) { *value_ = v; }
  double get_value() const { return *value_; }

 private:
  std::string name_;
  double* value_;
};
}  // namespace hardware_interface

namespace controller_interface {
enum class return_type { OK, ERROR };
enum class CallbackReturn { SUCCESS, FAILURE, ERROR };
enum class interface_configuration_type { ALL, INDIVIDUAL, NONE };
struct InterfaceConfiguration {
  interface_configuration_type type;
  std::vector<std::string> names;
};

class ControllerInterface {
 public:
  virtual ~ControllerInterface() = default;
  virtual CallbackReturn on_init() = 0;
  virtual InterfaceConfiguration command_interface_configuration() const = 0;
  virtual InterfaceConfiguration state_interface_configuration() const = 0;
  virtual CallbackReturn on_configure(const rclcpp_lifecycle::State&) { return CallbackReturn::SUCCESS; }
  virtual CallbackReturn on_activate(const rclcpp_lifecycle::State&) { return CallbackReturn::SUCCESS; }
  virtual CallbackReturn on_deactivate(const rclcpp_lifecycle::State&) { return CallbackReturn::SUCCESS; }
  virtual return_type update(const rclcpp::Time& time, const rclcpp::Duration& period) = 0;

  /// Declares a parameter and returns its value (the fake: from fake::setup().parameters).
  template <class T>
  T auto_declare(const std::string& name, const T& default_value) {
    const auto it = fake::setup().parameters.find(name);
    if (it == fake::setup().parameters.end()) return default_value;
    if constexpr (std::is_same_v<T, std::string>) return it->second;
    else return static_cast<T>(std::stod(it->second));
  }

 protected:
  std::vector<hardware_interface::LoanedStateInterface> state_interfaces_;
  std::vector<hardware_interface::LoanedCommandInterface> command_interfaces_;

  friend class ::fake::ControllerManagerAccess;
};
}  // namespace controller_interface

#define PLUGINLIB_EXPORT_CLASS(Class, Base) static_assert(std::is_base_of_v<Base, Class>);

namespace fake {

class ControllerManagerAccess {
 public:
  static auto& states(controller_interface::ControllerInterface& c) { return c.state_interfaces_; }
  static auto& commands(controller_interface::ControllerInterface& c) { return c.command_interfaces_; }
};

/// A controller manager's loop over a torque-controlled arm of `joints` joints
/// (`<joint>/position`, `<joint>/velocity` state, `<joint>/effort` command interfaces, joints
/// named joint1..N) and a wrist F/T sensor (`ft_sensor/force.x` ... `ft_sensor/torque.z`): the
/// lifecycle (on_init, on_configure, on_activate), then update() at 1 kHz for setup().cycles
/// cycles, then on_deactivate. Returns 0, or 1 when a callback failed.
class ControllerManager {
 public:
  explicit ControllerManager(int joints) : joints_(joints) { world(joints); }

  int run(controller_interface::ControllerInterface& controller) {
    using controller_interface::CallbackReturn;
    if (controller.on_init() != CallbackReturn::SUCCESS) return 1;
    const rclcpp_lifecycle::State state;
    if (controller.on_configure(state) != CallbackReturn::SUCCESS) return 1;
    std::map<std::string, double> values;  // every interface's value, by name (stable addresses)
    auto name = [](int j, const char* what) { return "joint" + std::to_string(j + 1) + "/" + what; };
    for (const auto& n : controller.state_interface_configuration().names) {
      values[n] = 0.0;
      ControllerManagerAccess::states(controller).emplace_back(n, &values[n]);
    }
    for (const auto& n : controller.command_interface_configuration().names) {
      values[n] = 0.0;
      ControllerManagerAccess::commands(controller).emplace_back(n, &values[n]);
    }
    static const char* kFt[] = {"force.x", "force.y", "force.z", "torque.x", "torque.y", "torque.z"};
    auto read = [&] {
      for (int j = 0; j < joints_; ++j) {
        values[name(j, "position")] = world().q()[static_cast<std::size_t>(j)];
        values[name(j, "velocity")] = world().dq()[static_cast<std::size_t>(j)];
      }
      const mvdc::Wrench w = world().wrist_reading();
      for (int i = 0; i < 6; ++i) values[std::string("ft_sensor/") + kFt[i]] = w[i];
    };
    read();
    if (controller.on_activate(state) != CallbackReturn::SUCCESS) return 1;
    std::vector<double> tau(static_cast<std::size_t>(joints_));
    for (int k = 0; k < setup().cycles; ++k) {
      read();
      if (controller.update(rclcpp::Time(0.001 * k), rclcpp::Duration(0.001)) != controller_interface::return_type::OK)
        return 1;
      for (int j = 0; j < joints_; ++j) tau[static_cast<std::size_t>(j)] = values[name(j, "effort")];
      world().step_torque(tau.data(), 0.001);
    }
    return controller.on_deactivate(state) == CallbackReturn::SUCCESS ? 0 : 1;
  }

 private:
  int joints_;
};

}  // namespace fake
