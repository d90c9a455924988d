// URDF arms (sim/urdf_arm.h): loading, forward kinematics of the Panda-like model against the Craig
// DH table, Jacobians against finite differences, gravity compensation, torque limits, the error
// cases.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <Eigen/Geometry>

#include "sim/simulation.h"
#include "sim/urdf_arm.h"

namespace mvdc::sim {
namespace {

namespace fs = std::filesystem;

const std::string kPanda = std::string(MVDC_SOURCE_DIR) + "/models/panda/panda.urdf";

std::string write_temp(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / ("mvdc_urdf_test_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const fs::path p = dir / name;
  std::ofstream(p) << text;
  return p.string();
}

// --- an independent Craig-DH model of the Panda (Franka's DH table) ------------------------
Eigen::Isometry3d dh_flange(const JointVector& q) {
  const double a[7] = {0, 0, 0, 0.0825, -0.0825, 0, 0.088};
  const double d[7] = {0.333, 0, 0.316, 0, 0.384, 0, 0};
  const double alpha[7] = {0, -M_PI / 2, M_PI / 2, M_PI / 2, -M_PI / 2, M_PI / 2, M_PI / 2};
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  for (int i = 0; i < 7; ++i) {
    // T(i-1, i) = Rot_x(alpha) Trans_x(a) Rot_z(theta) Trans_z(d)
    T = T * Eigen::AngleAxisd(alpha[i], Eigen::Vector3d::UnitX()) * Eigen::Translation3d(a[i], 0, 0) *
        Eigen::AngleAxisd(q[i], Eigen::Vector3d::UnitZ()) * Eigen::Translation3d(0, 0, d[i]);
  }
  return T * Eigen::Translation3d(0, 0, 0.107);
}

JointVector config(int k) {
  JointVector q(7);
  switch (k) {
    case 0: q << 0, 0, 0, 0, 0, 0, 0; break;
    case 1: q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4; break;  // "ready"
    case 2: q << 0.3, 0.5, -0.7, -1.2, 0.9, 1.8, -0.4; break;
    case 3: q << -2.5, 1.6, 2.7, -2.9, -2.6, 3.5, 2.8; break;
    default: q << 1.1, -1.3, 0.2, -0.1, 2.2, 0.1, -2.0; break;
  }
  return q;
}

double rotation_error(const Eigen::Matrix3d& A, const Eigen::Matrix3d& B) {
  return Eigen::AngleAxisd(A.transpose() * B).angle();
}

TEST(UrdfLoad, PandaLinksMassesAxes) {
  auto chain = UrdfChain::load(kPanda, "panda_hand");
  ASSERT_EQ(chain->dof(), 7);
  EXPECT_EQ(chain->robot_name(), "panda_like");
  EXPECT_EQ(chain->link_names().size(), 11u);  // link0..link8, hand, tcp
  EXPECT_EQ(chain->base_link(), "panda_link0");
  EXPECT_TRUE(chain->locked_joints().empty());
  const double m[7] = {4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 0.735522 + 0.73};
  const double effort[7] = {87, 87, 87, 87, 12, 12, 12};
  for (int j = 0; j < 7; ++j) {
    const UrdfJoint& uj = chain->joints()[static_cast<std::size_t>(j)];
    EXPECT_EQ(uj.name, "panda_joint" + std::to_string(j + 1));
    EXPECT_NEAR(uj.mass, m[j], 1e-12) << uj.name;
    EXPECT_NEAR((uj.axis - Eigen::Vector3d::UnitZ()).norm(), 0.0, 1e-15) << uj.name;
    EXPECT_FALSE(uj.prismatic);
    EXPECT_DOUBLE_EQ(uj.effort, effort[j]);
  }
  EXPECT_DOUBLE_EQ(chain->joints()[3].lower, -3.0718);
  EXPECT_DOUBLE_EQ(chain->joints()[3].upper, -0.0698);
  // link 1's COM and inertia as written (a body with no merged links)
  EXPECT_NEAR((chain->joints()[0].com - Eigen::Vector3d(3.875e-3, 2.081e-3, -0.0476)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(chain->joints()[0].inertia(0, 0), 7.0337e-1, 1e-15);
  EXPECT_NEAR(chain->joints()[0].inertia(1, 2), 1.9169e-2, 1e-15);
  // body 7 = link 7 + hand, COM by the lever rule (hand c in the flange frame = link7 + 0.107 z)
  const Eigen::Vector3d c7(1.0517e-2, -4.252e-3, 6.1597e-2), ch(-0.01, 0, 0.03 + 0.107);
  const Eigen::Vector3d c = (0.735522 * c7 + 0.73 * ch) / (0.735522 + 0.73);
  EXPECT_NEAR((chain->joints()[6].com - c).norm(), 0.0, 1e-14);
  EXPECT_NEAR(chain->tool_link_in_last().translation().z(), 0.107, 1e-15);
}

TEST(UrdfLoad, GenericChainAxesPrismaticFixedAndLockedBranch) {
  const std::string urdf = R"(<?xml version="1.0"?>
<robot name="t">
  <link name="base"/>
  <joint name="slide" type="prismatic"><parent link="base"/><child link="carriage"/>
    <origin xyz="0.1 0 0.2" rpy="0 0 0"/><axis xyz="2 0 0"/><limit lower="-0.5" upper="0.5" effort="100" velocity="1"/></joint>
  <link name="carriage"><inertial><origin xyz="0 0 0.05"/><mass value="2"/><inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial></link>
  <joint name="weld" type="fixed"><parent link="carriage"/><child link="plate"/><origin xyz="0 0 0.1" rpy="0 0 0"/></joint>
  <link name="plate"><inertial><origin xyz="0 0 0"/><mass value="1"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="side" type="revolute"><parent link="plate"/><child link="finger"/><origin xyz="0 0.1 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <link name="finger"><inertial><origin xyz="0 0 0"/><mass value="0.5"/><inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/></inertial></link>
  <joint name="hinge" type="continuous"><parent link="plate"/><child link="arm"/><origin xyz="0 0 0.05" rpy="0.3 0 0"/><axis xyz="0 1 1"/></joint>
  <link name="arm"><inertial><origin xyz="0.2 0 0" rpy="0.1 0.2 0.3"/><mass value="1.5"/><inertia ixx="0.002" ixy="0.0001" ixz="0" iyy="0.02" iyz="0" izz="0.021"/></inertial></link>
</robot>)";
  auto chain = UrdfChain::load(write_temp("generic.urdf", urdf), "arm");
  ASSERT_EQ(chain->dof(), 2);
  const UrdfJoint& slide = chain->joints()[0];
  const UrdfJoint& hinge = chain->joints()[1];
  EXPECT_TRUE(slide.prismatic);
  EXPECT_TRUE(hinge.continuous);
  EXPECT_NEAR((slide.axis - Eigen::Vector3d::UnitX()).norm(), 0.0, 1e-15);
  EXPECT_NEAR((hinge.axis - Eigen::Vector3d(0, 1, 1).normalized()).norm(), 0.0, 1e-15);
  // carriage + plate + the locked finger
  EXPECT_NEAR(slide.mass, 3.5, 1e-15);
  EXPECT_NEAR((slide.com - Eigen::Vector3d(0, 0.5 * 0.1 / 3.5, (2 * 0.05 + 1 * 0.1 + 0.5 * 0.1) / 3.5)).norm(), 0.0,
              1e-15);
  EXPECT_NEAR(hinge.mass, 1.5, 1e-15);
  ASSERT_EQ(chain->locked_joints().size(), 1u);
  EXPECT_EQ(chain->locked_joints()[0], "side");
  // Bullet's link frames agree with the chain's kinematics, prismatic included
  World world;
  UrdfArmParams p;
  p.chain = chain;
  p.base_position = Eigen::Vector3d(0.3, -0.2, 0.1);
  UrdfArm arm(world, p);
  JointVector q(2), dq = JointVector::Zero(2);
  q << 0.27, -1.9;
  arm.set_joint_state(q, dq);
  std::vector<Eigen::Isometry3d> frames;
  chain->joint_frames(q, frames);
  for (int b = 0; b < 2; ++b) {
    Eigen::Isometry3d expected = frames[static_cast<std::size_t>(b)] * arm.body_com_frame(b);
    expected.translation() += p.base_position;
    const Eigen::Isometry3d got = arm.bullet_link_pose(b);
    EXPECT_NEAR((got.translation() - expected.translation()).norm(), 0.0, 1e-12) << b;
    EXPECT_NEAR(rotation_error(got.linear(), expected.linear()), 0.0, 1e-9) << b;
  }
}

TEST(UrdfKinematics, PandaFlangeMatchesDhTable) {
  auto chain = UrdfChain::load(kPanda, "panda_link8");
  double worst_p = 0.0, worst_r = 0.0;
  for (int k = 0; k < 5; ++k) {
    const JointVector q = config(k);
    const Eigen::Isometry3d dh = dh_flange(q);
    const Eigen::Isometry3d urdf = chain->tool_link_pose(q);
    worst_p = std::max(worst_p, (dh.translation() - urdf.translation()).norm());
    worst_r = std::max(worst_r, rotation_error(dh.linear(), urdf.linear()));
  }
  RecordProperty("fk_position_error_m", std::to_string(worst_p));
  std::printf("Panda FK vs DH: max position error %.3g m, max rotation error %.3g rad\n", worst_p, worst_r);
  EXPECT_LT(worst_p, 1e-9);
  EXPECT_LT(worst_r, 1e-9);
  // the ready pose: flange at (0.3069, 0, 0.5903) pointing straight down
  const Eigen::Isometry3d ready = chain->tool_link_pose(config(1));
  EXPECT_NEAR(ready.translation().x(), 0.306891, 1e-6);
  EXPECT_NEAR(ready.translation().z(), 0.590282, 1e-6);
  EXPECT_NEAR(ready.linear().col(2).z(), -1.0, 1e-12);
}

TEST(UrdfKinematics, BulletLinkFramesMatchChain) {
  World world;
  UrdfArmParams p;
  p.chain = UrdfChain::load(kPanda, "panda_hand");
  p.tool_offset = Eigen::Vector3d(0.01, -0.02, 0.12);
  UrdfArm arm(world, p);
  double worst = 0.0;
  for (int k = 0; k < 5; ++k) {
    const JointVector q = config(k);
    arm.set_joint_state(q, JointVector::Zero(7));
    std::vector<Eigen::Isometry3d> frames;
    arm.chain().joint_frames(q, frames);
    for (int b = 0; b < 7; ++b) {
      const Eigen::Isometry3d expected = frames[static_cast<std::size_t>(b)] * arm.body_com_frame(b);
      const Eigen::Isometry3d got = arm.bullet_link_pose(b);
      worst = std::max(worst, (got.translation() - expected.translation()).norm());
      EXPECT_NEAR(rotation_error(got.linear(), expected.linear()), 0.0, 1e-9);
    }
    // the tip sphere sits on the tool point
    const btTransform tip = arm.tool_collider()->getWorldTransform();
    const auto* compound = static_cast<const btCompoundShape*>(arm.tool_collider()->getCollisionShape());
    const Eigen::Vector3d sphere = to_eigen((tip * compound->getChildTransform(0)).getOrigin());
    EXPECT_NEAR((sphere - arm.tool_point_world()).norm(), 0.0, 1e-12);
  }
  EXPECT_LT(worst, 1e-12);
}

TEST(UrdfKinematics, JacobianMatchesFiniteDifferences) {
  auto chain = UrdfChain::load(kPanda, "panda_hand");
  const Eigen::Vector3d offset(0.0, 0.0, 0.12);
  const double h = 1e-6;
  double worst_v = 0.0, worst_w = 0.0;
  for (int k = 0; k < 5; ++k) {
    const JointVector q = config(k);
    const Eigen::Isometry3d T = chain->tool_link_pose(q);
    const auto J = chain->jacobian(q, T * offset);
    for (int j = 0; j < 7; ++j) {
      JointVector qp = q, qm = q;
      qp[j] += h;
      qm[j] -= h;
      const Eigen::Isometry3d Tp = chain->tool_link_pose(qp), Tm = chain->tool_link_pose(qm);
      const Eigen::Vector3d dv = (Tp * offset - Tm * offset) / (2 * h);
      const Eigen::AngleAxisd dR(Tp.linear() * Tm.linear().transpose());
      const Eigen::Vector3d dw = dR.angle() * dR.axis() / (2 * h);
      worst_v = std::max(worst_v, (J.col(j).head<3>() - dv).norm());
      worst_w = std::max(worst_w, (J.col(j).tail<3>() - dw).norm());
    }
  }
  std::printf("Panda Jacobian vs central differences (h = 1e-6): linear %.3g m/rad, angular %.3g rad/rad\n", worst_v,
              worst_w);
  EXPECT_LT(worst_v, 1e-8);
  EXPECT_LT(worst_w, 1e-8);
}

TEST(UrdfDynamics, GravityTorqueIsThePotentialGradient) {
  auto chain = UrdfChain::load(kPanda, "panda_hand");
  const Eigen::Vector3d g(0, 0, -9.81);
  auto potential = [&](const JointVector& q) {
    std::vector<Eigen::Isometry3d> f;
    chain->joint_frames(q, f);
    double V = 0.0;
    for (int b = 0; b < 7; ++b)
      V -= chain->joints()[static_cast<std::size_t>(b)].mass *
           g.dot(f[static_cast<std::size_t>(b)] * chain->joints()[static_cast<std::size_t>(b)].com);
    return V;
  };
  for (int k = 0; k < 5; ++k) {
    const JointVector q = config(k);
    const JointVector G = chain->gravity_torque(q, g);
    for (int j = 0; j < 7; ++j) {
      JointVector qp = q, qm = q;
      qp[j] += 1e-6;
      qm[j] -= 1e-6;
      EXPECT_NEAR(G[j], (potential(qp) - potential(qm)) / 2e-6, 1e-7) << "config " << k << " joint " << j;
    }
  }
}

TEST(UrdfDynamics, GravityCompensationHoldsThePandaStill) {
  SimulationConfig sim_config;
  UrdfArmParams p;
  p.chain = UrdfChain::load(kPanda, "panda_hand");
  p.tool_offset = Eigen::Vector3d(0, 0, 0.12);
  Simulation sim(sim_config, [&](World& w) -> std::unique_ptr<RobotModel> { return std::make_unique<UrdfArm>(w, p); });
  for (int k : {1, 2}) {
    const JointVector q0 = config(k);
    sim.set_joint_state(q0, JointVector::Zero(7));
    const Eigen::Vector3d x0 = sim.robot().tool_point_world();
    double drift_q = 0.0, drift_x = 0.0;
    for (int i = 0; i < 2000; ++i) {  // 2 s
      sim.advance(JointVector::Zero(7));
      drift_q = std::max(drift_q, (sim.robot().joint_positions() - q0).cwiseAbs().maxCoeff());
      drift_x = std::max(drift_x, (sim.robot().tool_point_world() - x0).norm());
    }
    std::printf("gravity compensation, config %d, 2 s: max joint drift %.3g rad, tool drift %.3g m\n", k, drift_q,
                drift_x);
    EXPECT_LT(drift_q, 1e-6);
    EXPECT_LT(drift_x, 1e-6);
  }
  // without it the arm falls
  sim.robot().set_gravity_compensation(false);
  const JointVector q0 = config(1);
  sim.set_joint_state(q0, JointVector::Zero(7));
  const Eigen::Vector3d x0 = sim.robot().tool_point_world();
  for (int i = 0; i < 200; ++i) sim.advance(JointVector::Zero(7));
  EXPECT_LT(sim.robot().tool_point_world().z(), x0.z() - 0.02);
}

TEST(UrdfDynamics, EffortLimitsClampTheTotalTorque) {
  World world;
  UrdfArmParams p;
  p.chain = UrdfChain::load(kPanda, "panda_hand");
  UrdfArm arm(world, p);
  arm.set_joint_state(config(1), JointVector::Zero(7));
  JointVector tau(7);
  tau << 500, -500, 1, 0, 50, -50, 0;
  arm.apply_joint_torques(tau);
  world.step(1e-3);
  const JointVector G = p.chain->gravity_torque(config(1), world.gravity());
  const JointVector& applied = arm.applied_joint_torques();
  EXPECT_DOUBLE_EQ(applied[0], 87.0);
  EXPECT_DOUBLE_EQ(applied[1], -87.0);
  EXPECT_NEAR(applied[2], 1.0 + G[2], 1e-9);
  EXPECT_DOUBLE_EQ(applied[4], 12.0);
  EXPECT_DOUBLE_EQ(applied[5], -12.0);
  EXPECT_EQ(arm.saturated_steps(), 1);
  EXPECT_EQ(arm.commanded_joint_torques(), tau);
}

TEST(UrdfDynamics, GazFrictionOpposesMotion) {
  const JointFriction f = JointFriction::panda();
  EXPECT_NEAR(f.torque(JointVector::Zero(7)).cwiseAbs().maxCoeff(), 0.0, 1e-15);
  const JointVector up = f.torque(JointVector::Constant(7, 1.0));
  const JointVector down = f.torque(JointVector::Constant(7, -1.0));
  for (int j = 0; j < 7; ++j) {
    EXPECT_GT(up[j], 0.0);
    EXPECT_LT(down[j], 0.0);
    EXPECT_LT(up[j], f.phi1[j]);
  }
  // a joint spun up and left alone slows down
  World world;
  UrdfArmParams p;
  p.chain = UrdfChain::load(kPanda, "panda_hand");
  p.friction = f;
  UrdfArm arm(world, p);
  JointVector dq = JointVector::Zero(7);
  dq[6] = 1.0;
  arm.set_joint_state(config(1), dq);
  for (int i = 0; i < 100; ++i) world.step(1e-3);
  EXPECT_LT(std::abs(arm.joint_velocities()[6]), 0.9);
}

TEST(UrdfState, TaskAxesSelectWorldRowsAndOrientation) {
  World world;
  UrdfArmParams p;
  p.chain = UrdfChain::load(kPanda, "panda_hand");
  p.tool_offset = Eigen::Vector3d(0, 0, 0.12);
  p.task_axes = {"x", "z"};
  p.base_position = Eigen::Vector3d(0.1, 0.2, 0.3);
  UrdfArm arm(world, p);
  JointVector dq(7);
  dq << 0.1, -0.2, 0.3, 0.1, -0.1, 0.2, 0.5;
  arm.set_joint_state(config(2), dq);
  RobotState s;
  arm.fill_state(s);
  const Eigen::Vector3d tool = arm.tool_point_world();
  ASSERT_EQ(s.x.size(), 2);
  EXPECT_NEAR(s.x[0], tool.x(), 1e-15);
  EXPECT_NEAR(s.x[1], tool.z(), 1e-15);
  const PointJacobian J3 = arm.tool_jacobian_world();
  EXPECT_NEAR((s.J.row(0) - J3.row(0)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((s.J.row(1) - J3.row(2)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(s.has_orientation);
  EXPECT_NEAR(rotation_error(s.orientation.toRotationMatrix(), arm.tool_link_pose_world(config(2)).linear()), 0.0,
              1e-12);
  EXPECT_NEAR((s.angular_velocity - s.J_angular * dq).norm(), 0.0, 1e-15);
  const AxisVector f = arm.task_force(Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(f[0], 1.0);
  EXPECT_EQ(f[1], 3.0);
  UrdfArmParams bad = p;
  bad.task_axes = {"x", "x"};
  EXPECT_THROW(UrdfArm(world, bad), std::invalid_argument);
}

// --- error cases -------------------------------------------------------------------------------

std::string load_error(const std::string& path, const std::string& tool, const std::string& base = {}) {
  try {
    UrdfChain::load(path, tool, base);
  } catch (const UrdfError& e) {
    return e.what();
  }
  return "(no error)";
}

TEST(UrdfErrors, MissingFile) {
  const std::string msg = load_error("/nonexistent/arm.urdf", "tool");
  EXPECT_EQ(msg, "URDF file '/nonexistent/arm.urdf' does not exist");
}

TEST(UrdfErrors, MalformedFile) {
  const std::string msg = load_error(write_temp("broken.urdf", "<robot name=\"x\"><link name=\"a\"></robot>"), "a");
  EXPECT_NE(msg.find("could not be parsed"), std::string::npos) << msg;
}

TEST(UrdfErrors, UnknownLink) {
  const std::string msg = load_error(kPanda, "panda_link9");
  EXPECT_NE(msg.find("tool_link 'panda_link9' is not a link of '" + kPanda + "'; links: panda_hand, panda_link0"),
            std::string::npos)
      << msg;
  const std::string base = load_error(kPanda, "panda_hand", "panda_base");
  EXPECT_NE(base.find("base_link 'panda_base' is not a link of"), std::string::npos) << base;
}

TEST(UrdfErrors, UnsupportedJointType) {
  const std::string urdf =
      R"(<robot name="t"><link name="a"/><link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="free" type="floating"><parent link="a"/><child link="b"/></joint></robot>)";
  const std::string msg = load_error(write_temp("floating.urdf", urdf), "b");
  EXPECT_NE(msg.find("joint 'free' (a -> b) in '"), std::string::npos) << msg;
  EXPECT_NE(msg.find("is of type floating, which is not supported (supported: revolute, continuous, prismatic, fixed)"),
            std::string::npos)
      << msg;
}

TEST(UrdfErrors, ChainDoesNotReachTheToolLink) {
  const std::string msg = load_error(kPanda, "panda_link3", "panda_link5");
  EXPECT_EQ(msg,
            "the chain from base_link 'panda_link5' does not reach tool_link 'panda_link3' in '" + kPanda +
                "': 'panda_link3' is not below 'panda_link5' (its chain from the root is panda_link0 -> panda_link1 -> "
                "panda_link2 -> panda_link3)");
  const std::string none = load_error(kPanda, "panda_tcp", "panda_link8");
  EXPECT_NE(none.find("has no revolute, continuous or prismatic joint"), std::string::npos) << none;
}

}  // namespace
}  // namespace mvdc::sim
