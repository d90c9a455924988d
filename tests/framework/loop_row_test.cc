// LoopRow (framework/loop_row.h): the fixed columns of a logged control step, their order, and
// the values of one step in them.
#include "framework/loop_row.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/recorder.h"

namespace mvdc {
namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

TEST(LoopRow, ColumnsInTheirOrder) {
  EXPECT_EQ(joined(LoopRow({"x", "z"}, 2).columns()),
            "t,q.1,q.2,dq.1,dq.2,ee.x,ee.z,ee_velocity.x,ee_velocity.z,J.x.1,J.x.2,J.z.1,J.z.2,"
            "f_sensed.x,f_sensed.z,force_sample,f_cmd.x,f_cmd.z,tau.1,tau.2,faults,limits");
  EXPECT_EQ(joined(LoopRow({"z"}, 1, {.orientation = true, .wrench = true, .position_command = true}).columns()),
            "t,q.1,dq.1,ee.z,ee_velocity.z,J.z.1,orientation.w,orientation.x,orientation.y,orientation.z,"
            "angular_velocity.x,angular_velocity.y,angular_velocity.z,J_angular.x.1,J_angular.y.1,J_angular.z.1,"
            "f_sensed.z,force_sample,wrench.fx,wrench.fy,wrench.fz,wrench.tx,wrench.ty,wrench.tz,f_cmd.z,tau.1,"
            "q_cmd.1,dq_cmd.1,faults,limits");
  EXPECT_EQ(
      joined(LoopRow({"x"}, 1, {.world_names = true}).columns()),
      "t,q.1,dq.1,ee_world.x,ee_velocity_world.x,J.x.1,f_sensed_world.x,force_sample,f_cmd.x,tau.1,faults,limits");
}

TEST(LoopRow, OneStepsValuesInTheirColumns) {
  LoopRow layout({"x", "z"}, 2, {.orientation = true, .wrench = true, .position_command = true});
  RobotState robot;
  robot.resize(2, 2);
  robot.q << 0.1, 0.2;
  robot.dq << -1, -2;
  robot.x << 0.5, -0.5;
  robot.dx << 0.01, 0.02;
  robot.J << 1, 2, 3, 4;
  robot.has_orientation = true;
  robot.orientation = Eigen::Quaterniond(0, 1, 0, 0);
  robot.angular_velocity << 7, 8, 9;
  robot.J_angular << 11, 12, 13, 14, 15, 16;
  SensorSignals sensors(2);
  sensors.force << 0.5, 10;
  sensors.force_sample = 42;
  sensors.wrench << 1, 2, 3, 4, 5, 6;
  ControlOutput out;
  out.task_force = robot.x * 10;
  out.torque = robot.q * 100;
  out.joint_position = robot.q;
  out.joint_velocity = robot.dq;
  out.faults = kFaultStaleForce;
  out.limits = kLimitTorque;
  const auto row = layout.fill(0.25, robot, sensors, out);
  // clang-format off
  const std::vector<double> expected{
      0.25,                                         // t
      0.1, 0.2, -1, -2, 0.5, -0.5, 0.01, 0.02,      // q, dq, ee, ee_velocity
      1, 2, 3, 4,                                   // J.x.*, J.z.*
      0, 1, 0, 0, 7, 8, 9, 11, 12, 13, 14, 15, 16,  // orientation w x y z, angular_velocity, J_angular
      0.5, 10, 42, 1, 2, 3, 4, 5, 6,                // f_sensed, force_sample, wrench
      5, -5, 10, 20, 0.1, 0.2, -1, -2,              // f_cmd, tau, q_cmd, dq_cmd
      32, 1};                                       // faults (kFaultStaleForce), limits (kLimitTorque)
  // clang-format on
  ASSERT_EQ(row.size(), layout.columns().size());
  ASSERT_EQ(row.size(), expected.size());
  for (std::size_t i = 0; i < row.size(); ++i) EXPECT_EQ(row[i], expected[i]) << layout.columns()[i];
  // and a Recorder of its columns takes it
  Recorder recorder(layout.columns(), 2);
  EXPECT_TRUE(recorder.record(row));
}

TEST(LoopRow, AShortRobotStateLeavesNaNAndATorqueGraphHasNoCommandPositions) {
  LoopRow layout({"x", "z"}, 2, {.position_command = true});
  RobotState robot;
  robot.resize(2, 1);  // one joint where the layout has two
  SensorSignals sensors(2);
  ControlOutput out;  // a torque graph's output: joint_position empty
  out.task_force.setZero(2);
  out.torque.setZero(2);
  const auto row = layout.fill(0, robot, sensors, out);
  const auto& c = layout.columns();
  auto value = [&](const std::string& name) {
    return row[static_cast<std::size_t>(std::find(c.begin(), c.end(), name) - c.begin())];
  };
  EXPECT_EQ(value("q.1"), 0.0);
  EXPECT_TRUE(std::isnan(value("q.2")));
  EXPECT_TRUE(std::isnan(value("J.z.2")));
  EXPECT_TRUE(std::isnan(value("q_cmd.1")));
  EXPECT_EQ(value("tau.2"), 0.0);
}

TEST(LoopRow, RefusesNoAxisAndABadJointCount) {
  EXPECT_THROW(LoopRow({}, 2), std::invalid_argument);
  EXPECT_THROW(LoopRow({"x"}, 0), std::invalid_argument);
  EXPECT_THROW(LoopRow({"x"}, kMaxJoints + 1), std::invalid_argument);
}

}  // namespace
}  // namespace mvdc
