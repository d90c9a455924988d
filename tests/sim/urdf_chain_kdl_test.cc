// UrdfChain (sim/urdf_chain.h) against Orocos KDL, an implementation no one here wrote: forward
// kinematics of every joint frame and of the tool link, the geometric Jacobian, the joint-space
// mass matrix, the gravity torque (with and without a payload) and, for the velocity terms the
// chain leaves to Bullet, the simulated plant's Coriolis and centrifugal torque C(q, dq) dq and its
// whole forward dynamics, on the Panda and on tests/data/offset_arm6.urdf (offsets, tilted axes, a
// prismatic and a continuous joint, full inertia tensors, a locked side branch), at 200 random
// states each (fixed seed).
//
// Tolerance: 1e-9 on the largest entry of the difference, divided by max(1, largest entry of KDL's
// value). The quantities of order one or below (positions in m, rotation matrix entries, Jacobian
// entries in m and 1, mass matrix entries in kg*m^2) are compared absolutely to 1e-9; torques (the
// Panda's gravity torque reaches ~30 N*m) relative to their size, as rounding error grows with it.
// Both sides are double precision and exact up to rounding: the observed errors are ~1e-14.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <kdl/chain.hpp>
#include <kdl/chaindynparam.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainidsolver_recursive_newton_euler.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/jacobian.hpp>
#include <kdl/jntarray.hpp>
#include <kdl/jntspaceinertiamatrix.hpp>
#include <kdl/rigidbodyinertia.hpp>
#include <kdl/rotationalinertia.hpp>
#include <kdl/segment.hpp>

#include "sim/urdf_arm.h"
#include "sim/world.h"
#include "tests/sim/kdl_chain_from_urdf.h"

namespace mvdc::sim {
namespace {

constexpr double kTolerance = 1e-9;
constexpr int kStates = 200;
constexpr double kStep = 1e-3;  // s, the physics step that measures Bullet's accelerations

struct Arm {
  const char* name;
  std::string urdf;
  const char* base_link;
  const char* tool_link;
};

void PrintTo(const Arm& a, std::ostream* os) { *os << a.name; }  // gtest's name of a parameter

const Arm kArms[] = {
    {"panda", std::string(MVDC_SOURCE_DIR) + "/models/panda/panda.urdf", "panda_link0", "panda_tcp"},
    {"offset_arm6", std::string(MVDC_SOURCE_DIR) + "/tests/data/offset_arm6.urdf", "base_link", "tcp"},
};

// |a - b|_max / max(1, |b|_max): absolute below one, relative above.
double error(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b).cwiseAbs().maxCoeff() / std::max(1.0, b.cwiseAbs().maxCoeff());
}

Eigen::Isometry3d to_eigen(const KDL::Frame& f) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) t.linear()(r, c) = f.M(r, c);
    t.translation()[r] = f.p[r];
  }
  return t;
}

Eigen::Matrix4d matrix(const Eigen::Isometry3d& t) { return t.matrix(); }

KDL::JntArray to_kdl(const JointVector& v) {
  KDL::JntArray a(static_cast<unsigned>(v.size()));
  a.data = v;
  return a;
}

KDL::Vector to_kdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }

// Uniform random joint states: positions within the limits ([-pi, pi] for continuous joints and
// joints without limits), velocities within +-2 rad/s (+-0.5 m/s prismatic).
class States {
 public:
  explicit States(const UrdfChain& chain) : chain_(chain) {}
  double uniform(double lo, double hi) { return lo + (hi - lo) * static_cast<double>(gen_() >> 11) * 0x1.0p-53; }
  void next(JointVector& q, JointVector& dq) {
    const int n = chain_.dof();
    q.resize(n);
    dq.resize(n);
    for (int i = 0; i < n; ++i) {
      const UrdfJoint& j = chain_.joints()[static_cast<std::size_t>(i)];
      const bool limited = !j.continuous && j.upper > j.lower;
      q[i] = limited ? uniform(j.lower, j.upper) : uniform(-M_PI, M_PI);
      dq[i] = j.prismatic ? uniform(-0.5, 0.5) : uniform(-2.0, 2.0);
    }
  }

 private:
  const UrdfChain& chain_;
  std::mt19937_64 gen_{20261223};
};

// The largest error of each quantity over all states.
struct Worst {
  double frames = 0, tool = 0, jacobian = 0, jacobian_point = 0, mass = 0, gravity = 0, gravity_tilted = 0,
         payload_mass = 0, payload_gravity = 0, coriolis = 0, forward_dynamics = 0;
  double largest_gravity = 0, largest_coriolis = 0;  // N*m, KDL's values: the comparison is not of zeros
};

// The simulated arm of the chain without anything that is not rigid-body dynamics: no gravity
// compensation, joint limits or effort clamp.
UrdfArmParams plant(const std::shared_ptr<const UrdfChain>& chain) {
  UrdfArmParams p;
  p.chain = chain;
  p.gravity_compensation = false;
  p.joint_limits = false;
  p.torque_limits = false;
  return p;
}

// Bullet's joint accelerations at (q, dq) with zero joint torque: one semi-implicit Euler step
// advances dq by exactly h * qdd(q, dq).
JointVector bullet_acceleration(World& world, UrdfArm& arm, const JointVector& q, const JointVector& dq) {
  arm.set_joint_state(q, dq);
  arm.apply_joint_torques(JointVector::Zero(q.size()));
  world.step(kStep);
  return (arm.joint_velocities() - dq) / kStep;
}

class UrdfChainMatchesKdl : public ::testing::TestWithParam<Arm> {};

TEST_P(UrdfChainMatchesKdl, KinematicsDynamicsAndThePlant) {
  const Arm& arm_case = GetParam();
  const auto chain = UrdfChain::load(arm_case.urdf, arm_case.tool_link, arm_case.base_link);
  const KDL::Chain kdl = testing::kdl_chain_from_urdf(arm_case.urdf, arm_case.base_link, arm_case.tool_link);
  const int n = chain->dof();
  ASSERT_EQ(static_cast<int>(kdl.getNrOfJoints()), n);

  // the same payload on both: UrdfChain::with_payload and one more rigid KDL segment at the tool link
  const double payload = 1.3;  // kg
  const Eigen::Vector3d payload_com(0.02, -0.01, 0.06);
  Eigen::Matrix3d payload_inertia;
  payload_inertia << 0.004, 0.0003, -0.0002, 0.0003, 0.005, 0.0001, -0.0002, 0.0001, 0.003;
  const auto loaded = chain->with_payload(payload, payload_com, payload_inertia);
  KDL::Chain kdl_loaded = kdl;
  kdl_loaded.addSegment(
      KDL::Segment("payload", KDL::Joint(KDL::Joint::Fixed), KDL::Frame::Identity(),
                   KDL::RigidBodyInertia(
                       payload, to_kdl(payload_com),
                       KDL::RotationalInertia(payload_inertia(0, 0), payload_inertia(1, 1), payload_inertia(2, 2),
                                              payload_inertia(0, 1), payload_inertia(0, 2), payload_inertia(1, 2)))));

  const Eigen::Vector3d g(0.0, 0.0, -9.81), g_tilted(1.7, -2.9, -9.1);  // m/s^2, base-link frame
  KDL::ChainFkSolverPos_recursive fk(kdl);
  KDL::ChainJntToJacSolver jac(kdl);
  KDL::ChainDynParam dyn(kdl, to_kdl(g)), dyn_tilted(kdl, to_kdl(g_tilted)), dyn_loaded(kdl_loaded, to_kdl(g));
  KDL::ChainIdSolver_RNE rne(kdl, to_kdl(g));

  // KDL's segment index of each moving joint's child link (the joint frame UrdfChain reports)
  std::vector<int> joint_segment;
  for (unsigned s = 0; s < kdl.getNrOfSegments(); ++s) {
    if (kdl.getSegment(s).getJoint().getType() != KDL::Joint::Fixed) joint_segment.push_back(static_cast<int>(s) + 1);
  }
  ASSERT_EQ(static_cast<int>(joint_segment.size()), n);

  World world(g), world_free(Eigen::Vector3d::Zero());
  UrdfArm arm(world, plant(chain)), arm_free(world_free, plant(chain));

  States states(*chain);
  Worst w;
  JointVector q, dq;
  std::vector<Eigen::Isometry3d> frames;
  for (int k = 0; k < kStates; ++k) {
    states.next(q, dq);
    const KDL::JntArray kq = to_kdl(q), kdq = to_kdl(dq);

    // forward kinematics: every joint frame and the tool link
    chain->joint_frames(q, frames);
    KDL::Frame f;
    for (int j = 0; j < n; ++j) {
      ASSERT_GE(fk.JntToCart(kq, f, joint_segment[static_cast<std::size_t>(j)]), 0);
      w.frames = std::max(w.frames, error(matrix(frames[static_cast<std::size_t>(j)]), matrix(to_eigen(f))));
    }
    ASSERT_GE(fk.JntToCart(kq, f), 0);
    const Eigen::Isometry3d tool = to_eigen(f);
    w.tool = std::max(w.tool, error(matrix(chain->tool_link_pose(q)), matrix(tool)));

    // geometric Jacobian: KDL's reference point is the tool-link origin, both in the base frame
    KDL::Jacobian J(static_cast<unsigned>(n));
    ASSERT_GE(jac.JntToJac(kq, J), 0);
    w.jacobian = std::max(w.jacobian, error(chain->jacobian(q, tool.translation()), J.data));
    // ... and of a point 0.15 m off the tool link, moved by KDL (changeRefPoint takes the base-frame
    // vector from the old reference point to the new one)
    const Eigen::Vector3d offset = tool.linear() * Eigen::Vector3d(0.05, -0.1, 0.1);
    J.changeRefPoint(to_kdl(offset));
    w.jacobian_point = std::max(w.jacobian_point, error(chain->jacobian(q, tool.translation() + offset), J.data));

    // mass matrix and gravity torque (the torque that holds the arm still)
    KDL::JntSpaceInertiaMatrix M(static_cast<unsigned>(n));
    ASSERT_GE(dyn.JntToMass(kq, M), 0);
    w.mass = std::max(w.mass, error(chain->mass_matrix(q), M.data));
    KDL::JntArray G(static_cast<unsigned>(n));
    ASSERT_GE(dyn.JntToGravity(kq, G), 0);
    w.gravity = std::max(w.gravity, error(chain->gravity_torque(q, g), G.data));
    ASSERT_GE(dyn_tilted.JntToGravity(kq, G), 0);
    w.gravity_tilted = std::max(w.gravity_tilted, error(chain->gravity_torque(q, g_tilted), G.data));

    // with the payload
    KDL::JntSpaceInertiaMatrix M_loaded(static_cast<unsigned>(n));
    ASSERT_GE(dyn_loaded.JntToMass(kq, M_loaded), 0);
    w.payload_mass = std::max(w.payload_mass, error(loaded->mass_matrix(q), M_loaded.data));
    ASSERT_GE(dyn_loaded.JntToGravity(kq, G), 0);
    w.payload_gravity = std::max(w.payload_gravity, error(loaded->gravity_torque(q, g), G.data));

    // the simulated plant's velocity terms: without gravity and torque M qdd = -C(q, dq) dq
    KDL::JntArray C(static_cast<unsigned>(n));
    ASSERT_GE(dyn.JntToCoriolis(kq, kdq, C), 0);
    const JointVector c_bullet = -M.data * bullet_acceleration(world_free, arm_free, q, dq);
    w.coriolis = std::max(w.coriolis, error(c_bullet, C.data));
    w.largest_coriolis = std::max(w.largest_coriolis, C.data.cwiseAbs().maxCoeff());
    // ... and its whole forward dynamics under gravity: KDL's inverse dynamics of Bullet's
    // acceleration is the zero torque that was applied (scaled by the gravity torque's size)
    const KDL::JntArray qdd = to_kdl(bullet_acceleration(world, arm, q, dq));
    KDL::JntArray tau(static_cast<unsigned>(n));
    KDL::Wrenches no_wrench(kdl.getNrOfSegments(), KDL::Wrench::Zero());
    ASSERT_GE(rne.CartToJnt(kq, kdq, qdd, no_wrench, tau), 0);
    ASSERT_GE(dyn.JntToGravity(kq, G), 0);
    w.largest_gravity = std::max(w.largest_gravity, G.data.cwiseAbs().maxCoeff());
    w.forward_dynamics =
        std::max(w.forward_dynamics, tau.data.cwiseAbs().maxCoeff() / std::max(1.0, G.data.cwiseAbs().maxCoeff()));
  }

  std::printf(
      "%s, %d states, largest error (absolute below 1, relative above):\n"
      "  joint frames %.2e  tool link %.2e  Jacobian %.2e (offset point %.2e)\n"
      "  mass matrix %.2e  gravity %.2e (tilted %.2e)  payload: mass matrix %.2e gravity %.2e\n"
      "  Bullet: C(q,dq)dq %.2e  forward dynamics %.2e\n"
      "  largest |G| %.1f N*m, largest |C(q,dq)dq| %.2f N*m\n",
      arm_case.name, kStates, w.frames, w.tool, w.jacobian, w.jacobian_point, w.mass, w.gravity, w.gravity_tilted,
      w.payload_mass, w.payload_gravity, w.coriolis, w.forward_dynamics, w.largest_gravity, w.largest_coriolis);
  EXPECT_GT(w.largest_gravity, 1.0);
  EXPECT_GT(w.largest_coriolis, 0.1);
  EXPECT_LE(w.frames, kTolerance);
  EXPECT_LE(w.tool, kTolerance);
  EXPECT_LE(w.jacobian, kTolerance);
  EXPECT_LE(w.jacobian_point, kTolerance);
  EXPECT_LE(w.mass, kTolerance);
  EXPECT_LE(w.gravity, kTolerance);
  EXPECT_LE(w.gravity_tilted, kTolerance);
  EXPECT_LE(w.payload_mass, kTolerance);
  EXPECT_LE(w.payload_gravity, kTolerance);
  EXPECT_LE(w.coriolis, kTolerance);
  EXPECT_LE(w.forward_dynamics, kTolerance);
}

// The comparison sees a small error: a gram more on the offset arm's locked side branch (0.4 % of
// that link) moves the mass matrix and the gravity torque far beyond the tolerance.
TEST(UrdfChainKdlSensitivity, AGramOnTheLockedBranchIsSeen) {
  const Arm& a = kArms[1];
  std::ifstream in(a.urdf);
  std::stringstream text;
  text << in.rdbuf();
  std::string urdf = text.str();
  const std::string mass = "<mass value=\"0.25\"/>";  // cable_guide, the only link of that mass
  const std::size_t at = urdf.find(mass);
  ASSERT_NE(at, std::string::npos);
  ASSERT_EQ(urdf.find(mass, at + 1), std::string::npos);
  urdf.replace(at, mass.size(), "<mass value=\"0.251\"/>");
  const std::filesystem::path heavier =
      std::filesystem::temp_directory_path() / ("mvdc_kdl_offset_arm6_" + std::to_string(::getpid()) + ".urdf");
  std::ofstream(heavier) << urdf;
  const auto chain = UrdfChain::load(a.urdf, a.tool_link, a.base_link);
  const KDL::Chain kdl = testing::kdl_chain_from_urdf(heavier.string(), a.base_link, a.tool_link);
  std::filesystem::remove(heavier);
  const Eigen::Vector3d g(0.0, 0.0, -9.81);
  KDL::ChainDynParam dyn(kdl, to_kdl(g));
  States states(*chain);
  JointVector q, dq;
  states.next(q, dq);
  const KDL::JntArray kq = to_kdl(q);
  KDL::JntSpaceInertiaMatrix M(static_cast<unsigned>(chain->dof()));
  KDL::JntArray G(static_cast<unsigned>(chain->dof()));
  ASSERT_GE(dyn.JntToMass(kq, M), 0);
  ASSERT_GE(dyn.JntToGravity(kq, G), 0);
  EXPECT_GT(error(chain->mass_matrix(q), M.data), 1e-6);
  EXPECT_GT(error(chain->gravity_torque(q, g), G.data), 1e-5);
}

INSTANTIATE_TEST_SUITE_P(Arms, UrdfChainMatchesKdl, ::testing::ValuesIn(kArms),
                         [](const ::testing::TestParamInfo<Arm>& p) { return std::string(p.param.name); });

}  // namespace
}  // namespace mvdc::sim
