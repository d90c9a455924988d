#include "framework/loop_row.h"

#include <limits>
#include <stdexcept>

#include "framework/log_schema.h"
#include "framework/types.h"

namespace mvdc {

namespace {

constexpr double kMissing = std::numeric_limits<double>::quiet_NaN();

// entry i of a vector, NaN beyond its size
template <class V>
double at(const V& v, int i) {
  return i < v.size() ? v[i] : kMissing;
}

}  // namespace

LoopRow::LoopRow(std::vector<std::string> axis_names, int joints, LoopRowOptions options)
    : axis_names_(std::move(axis_names)), joints_(joints), options_(options) {
  if (axis_names_.empty()) throw std::invalid_argument("a LoopRow needs at least one axis");
  if (joints < 1 || joints > kMaxJoints)
    throw std::invalid_argument("a LoopRow needs 1 to " + std::to_string(kMaxJoints) + " joints");
  namespace ls = log_schema;
  const ls::Shape shape{.axes = &axis_names_, .joints = joints_};
  const auto add = [&](const ls::Family& f) { ls::append(columns_, f, shape); };
  add(ls::kT);
  add(ls::kQ);
  add(ls::kDq);
  add(options_.world_names ? ls::kEeWorld : ls::kEe);
  add(options_.world_names ? ls::kEeVelocityWorld : ls::kEeVelocity);
  add(ls::kJ);
  if (options_.orientation) {
    add(ls::kOrientation);
    add(ls::kAngularVelocity);
    add(ls::kJAngular);
  }
  add(options_.world_names ? ls::kFSensedWorld : ls::kFSensed);
  add(ls::kForceSample);
  if (options_.wrench) add(ls::kWrench);
  add(ls::kFCmd);
  add(ls::kTau);
  if (options_.position_command) {
    add(ls::kQCmd);
    add(ls::kDqCmd);
  }
  add(ls::kFaults);
  add(ls::kLimits);
  values_.assign(columns_.size(), 0.0);
}

std::span<const double> LoopRow::fill(double t, const RobotState& robot, const SensorSignals& sensors,
                                      const ControlOutput& out) {
  const int axes = static_cast<int>(axis_names_.size());
  double* v = values_.data();
  *v++ = t;
  for (int j = 0; j < joints_; ++j) *v++ = at(robot.q, j);
  for (int j = 0; j < joints_; ++j) *v++ = at(robot.dq, j);
  for (int a = 0; a < axes; ++a) *v++ = at(robot.x, a);
  for (int a = 0; a < axes; ++a) *v++ = at(robot.dx, a);
  for (int a = 0; a < axes; ++a) {
    for (int j = 0; j < joints_; ++j) *v++ = a < robot.J.rows() && j < robot.J.cols() ? robot.J(a, j) : kMissing;
  }
  if (options_.orientation) {
    const Eigen::Quaterniond& o = robot.orientation;
    *v++ = o.w();
    *v++ = o.x();
    *v++ = o.y();
    *v++ = o.z();
    for (int i = 0; i < 3; ++i) *v++ = robot.angular_velocity[i];
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < joints_; ++j) *v++ = j < robot.J_angular.cols() ? robot.J_angular(i, j) : kMissing;
    }
  }
  for (int a = 0; a < axes; ++a) *v++ = at(sensors.force, a);
  *v++ = static_cast<double>(sensors.force_sample);
  if (options_.wrench) {
    for (int i = 0; i < 6; ++i) *v++ = sensors.wrench[i];
  }
  for (int a = 0; a < axes; ++a) *v++ = at(out.task_force, a);
  for (int j = 0; j < joints_; ++j) *v++ = at(out.torque, j);
  if (options_.position_command) {
    for (int j = 0; j < joints_; ++j) *v++ = at(out.joint_position, j);
    for (int j = 0; j < joints_; ++j) *v++ = at(out.joint_velocity, j);
  }
  *v++ = static_cast<double>(out.faults);
  *v++ = static_cast<double>(out.limits);
  return {values_.data(), values_.size()};
}

}  // namespace mvdc
