// The scenario's `robot: type: urdf` section (scenario/robot_spec.h): keys, file:line:col errors,
// and a user-written URDF running the MVDFC graph end to end.
#include <gtest/gtest.h>

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <string>

#include <fmt/format.h>

#include "framework/diagnostics.h"
#include "runner/runner.h"
#include "scenario/scenario.h"

namespace mvdc::sim {
namespace {

namespace fs = std::filesystem;

const std::string kRoot = MVDC_SOURCE_DIR;

fs::path temp_dir() {
  const fs::path dir = fs::temp_directory_path() / ("mvdc_urdf_scenario_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  return dir;
}

std::string write(const std::string& name, const std::string& text) {
  const fs::path p = temp_dir() / name;
  std::ofstream(p) << text;
  return p.string();
}

// A scenario around a robot section; the controller is the Panda graph (axes x, y, z).
std::string scenario(const std::string& robot) {
  return "duration: 0.2\nrobot:\n" + robot + "controller: " + kRoot + "/graphs/panda_mvdfc.yaml\n";
}

const std::string kPandaRobot =
    "  type: urdf\n"
    "  urdf: " +
    kRoot +
    "/models/panda/panda.urdf\n"
    "  tool_link: panda_tcp\n"
    "  initial_joint_positions: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\n";

std::string load_error(const std::string& file) {
  try {
    load_scenario(file, {});
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UrdfScenario, PandaScenariosLoad) {
  for (const char* name : {"panda_damping.yaml", "panda_contact_loss.yaml"}) {
    const auto cases = load_scenario(kRoot + "/graphs/paper/" + name, {});
    ASSERT_FALSE(cases.empty());
    const RobotSpec& r = cases[0].robot;
    EXPECT_EQ(r.type, "urdf");
    ASSERT_TRUE(r.urdf.chain);
    EXPECT_EQ(r.urdf.chain->dof(), 7);
    EXPECT_EQ(robot_task_axes(r), (std::vector<std::string>{"x", "y", "z"}));
    EXPECT_TRUE(r.urdf.friction.has_value());
    EXPECT_NEAR(r.urdf.tool_offset.z(), 0.02, 1e-15);
    ASSERT_TRUE(r.initial_joint_positions);
    EXPECT_EQ(r.initial_joint_positions->size(), 7);
  }
}

TEST(UrdfScenario, RelativePathAndDefaults) {
  const fs::path dir = temp_dir() / "rel";
  fs::create_directories(dir / "arms");
  fs::copy_file(kRoot + "/models/panda/panda.urdf", dir / "arms" / "mine.urdf", fs::copy_options::overwrite_existing);
  const std::string file = (dir / "s.yaml").string();
  std::ofstream(file) << scenario(
      "  type: urdf\n  urdf: arms/mine.urdf\n  tool_link: panda_hand\n"
      "  initial_joint_positions: [0, -0.785, 0, -2.356, 0, 1.571, 0.785]\n");
  const auto cases = load_scenario(file, {});
  const RobotSpec& r = cases[0].robot;
  EXPECT_EQ(r.urdf_path, (dir / "arms" / "mine.urdf").lexically_normal().string());
  EXPECT_FALSE(r.urdf.friction.has_value());
  EXPECT_TRUE(r.urdf.gravity_compensation);
  EXPECT_EQ(r.urdf.task_axes, (std::vector<std::string>{"x", "y", "z"}));
}

TEST(UrdfScenario, ErrorsPointAtTheKey) {
  // missing file: at the urdf: value (line 3, column 9)
  std::string f = write(
      "missing.yaml", scenario("  type: urdf\n  urdf: nothere.urdf\n  tool_link: a\n  initial_joint_positions: [0]\n"));
  std::string msg = load_error(f);
  EXPECT_NE(msg.find(f + ":4:9: error: robot.urdf: URDF file '" + (temp_dir() / "nothere.urdf").string() +
                     "' does not exist"),
            std::string::npos)
      << msg;
  // unknown link: at tool_link
  f = write("link.yaml", scenario("  type: urdf\n  urdf: " + kRoot +
                                  "/models/panda/panda.urdf\n  tool_link: gripper\n"
                                  "  initial_joint_positions: [0]\n"));
  msg = load_error(f);
  EXPECT_NE(msg.find(f + ":5:14: error: robot.tool_link: tool_link 'gripper' is not a link of"), std::string::npos)
      << msg;
  // wrong joint count, an angle outside the limits, an unknown key, a bad axis list
  f = write("keys.yaml",
            scenario("  type: urdf\n  urdf: " + kRoot +
                     "/models/panda/panda.urdf\n  tool_link: panda_tcp\n"
                     "  task_axes: [x, q]\n  tool_ofset: [0, 0, 0]\n  initial_joint_positions: [0, 0, 0]\n"));
  msg = load_error(f);
  EXPECT_NE(msg.find("robot.initial_joint_positions: expected a list of 7 numbers (one per joint)"), std::string::npos)
      << msg;
  EXPECT_NE(msg.find("robot.task_axes: expected world axes"), std::string::npos) << msg;
  EXPECT_NE(msg.find("tool_ofset"), std::string::npos) << msg;
  f = write("limits.yaml", scenario("  type: urdf\n  urdf: " + kRoot +
                                    "/models/panda/panda.urdf\n  tool_link: panda_tcp\n"
                                    "  initial_joint_positions: [0, 0, 0, 0, 0, 0, 0]\n"));
  msg = load_error(f);
  EXPECT_NE(
      msg.find("robot.initial_joint_positions[3]: 0 is outside the limits [-3.0718, -0.0698] of joint 'panda_joint4'"),
      std::string::npos)
      << msg;
  // the graph's axes must match task_axes
  f = write("axes.yaml", scenario(kPandaRobot + "  task_axes: [x, z]\n"));
  msg = load_error(f);
  EXPECT_NE(msg.find("the robot has task axes [x, z], the controller has [x, y, z]"), std::string::npos) << msg;
  // joint_friction: true needs 7 joints
  const std::string two = write("two.urdf", R"(<robot name="two"><link name="a"/>
  <joint name="j1" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="50" velocity="1"/></joint>
  <link name="b"><inertial><origin xyz="0.25 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
  <joint name="j2" type="revolute"><parent link="b"/><child link="c"/><origin xyz="0.5 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="50" velocity="1"/></joint>
  <link name="c"><inertial><origin xyz="0.25 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.02"/></inertial></link>
</robot>)");
  f = write("friction.yaml", scenario("  type: urdf\n  urdf: " + two +
                                      "\n  tool_link: c\n  joint_friction: true\n"
                                      "  initial_joint_positions: [0.5, -1]\n"));
  msg = load_error(f);
  EXPECT_NE(msg.find("joint_friction: true is the Panda's model"), std::string::npos) << msg;
}

// A user's own 2-joint URDF arm in the x-z plane runs the paper's planar MVDFC graph and holds 10 N.
TEST(UrdfScenario, OwnUrdfRunsTheMvdfcGraph) {
  const std::string two = write("own.urdf", R"(<robot name="own"><link name="base"/>
  <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="200" velocity="5"/></joint>
  <link name="upper"><inertial><origin xyz="0.25 0 0"/><mass value="1"/><inertia ixx="1e-9" ixy="0" ixz="0" iyy="0.0208333333" iyz="0" izz="0.0208333333"/></inertial></link>
  <joint name="elbow" type="revolute"><parent link="upper"/><child link="fore"/><origin xyz="0.5 0 0"/><axis xyz="0 1 0"/><limit lower="-3" upper="3" effort="200" velocity="5"/></joint>
  <link name="fore"><inertial><origin xyz="0.25 0 0"/><mass value="1"/><inertia ixx="1e-9" ixy="0" ixz="0" iyy="0.0208333333" iyz="0" izz="0.0208333333"/></inertial></link>
  <joint name="tip" type="fixed"><parent link="fore"/><child link="tool"/><origin xyz="0.5 0 0"/></joint>
  <link name="tool"/>
</robot>)");
  // the planar paper start: tool at (0.5, -0.45), elbow-down IK solution of the 2-link arm
  const double l = 0.5, x = 0.5, w = 0.45;
  const double q2 = -std::acos((x * x + w * w - 2 * l * l) / (2 * l * l));
  const double q1 = std::atan2(w, x) - std::atan2(l * std::sin(q2), l + l * std::cos(q2));
  const std::string f = write("own.yaml", fmt::format(R"(duration: 2.0
robot:
  type: urdf
  urdf: own.urdf
  tool_link: tool
  task_axes: [x, z]
  initial_joint_positions: [{:.17g}, {:.17g}]
environment:
  objects:
    workpiece: {{type: box, center: [0.5, 0.0, -0.55], size: [0.4, 0.2, 0.1], stiffness: 50000}}
sensors:
  force: {{dead_time: 0.01}}
controller: {}/graphs/mvdfc.yaml
)",
                                                      q1, q2, kRoot));
  const auto cases = load_scenario(f, {});
  const RunResult r = run_case(cases[0], {});
  ASSERT_TRUE(r.completed);
  double steady = NAN;
  for (const auto& [k, v] : r.metrics)
    if (k == "steady_state_error") steady = v;
  EXPECT_LT(std::abs(steady), 0.2);
  EXPECT_EQ(r.fault_steps, 0);
}

}  // namespace
}  // namespace mvdc::sim
