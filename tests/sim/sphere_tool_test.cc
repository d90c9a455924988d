// A ball tip (sim/tool_shape.h, `shape: sphere`) against closed forms: one point, its centre, that
// meets the objects grown by the ball's radius; it touches when its surface reaches a plane's, a
// sphere's or a cylinder's, pressing along the normal through its centre (F = K d n, no moment);
// sliding, its friction acts at its contact point r under the centre, with that point's velocity
// v + omega x (-r n) and the moment -r n x f_t about the centre; spun about the normal it feels
// none; the refusals.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include <Eigen/Geometry>

#include "sim/simulation.h"
#include "sim/tool_shape.h"
#include "sim/urdf_arm.h"

namespace mvdc::sim {
namespace {

const std::string kPanda = std::string(MVDC_SOURCE_DIR) + "/models/panda/panda.urdf";
constexpr double kStiffness = 5.0e4;  // N/m, the objects'
constexpr double kRadius = 0.01;      // m, the ball's
constexpr ToolShape kBall{.kind = ToolKind::kSphere, .radius = kRadius};

// The "ready" pose: the TCP's z axis straight down.
JointVector ready() {
  JointVector q(7);
  q << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;  // rad
  return q;
}

std::unique_ptr<Simulation> panda(const ToolShape& tool) {
  SimulationConfig config;
  config.tool = tool;
  UrdfArmParams arm;
  arm.chain = UrdfChain::load(kPanda, "panda_tcp");
  auto sim = std::make_unique<Simulation>(
      config, [&](World& world) -> std::unique_ptr<RobotModel> { return std::make_unique<UrdfArm>(world, arm); });
  sim->set_joint_state(ready(), JointVector::Zero(7));
  return sim;
}

ContactParams frictionless() {
  ContactParams c;
  c.stiffness = kStiffness;
  return c;
}

TEST(SphereTool, ABallIsOnePointAtItsCentre) {
  const std::vector<ToolContactPoint> points = tool_contact_points(kBall);
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].offset, Eigen::Vector3d::Zero());
  EXPECT_EQ(points[0].weight, 1.0);
  try {
    tool_contact_points(ToolShape{.kind = ToolKind::kSphere});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "ToolShape: a disc or a ball needs a radius > 0 m");
  }
  try {
    tool_contact_points(ToolShape{.radius = 0.01});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "ToolShape: a point tool has no radius, got 0.010000");
  }
}

TEST(SphereTool, ABallTouchesAPlaneWithItsSurface) {
  // the plane half a radius under the centre: the ball is r / 2 deep, a point tool not in contact
  for (const bool ball : {true, false}) {
    auto sim = panda(ball ? kBall : ToolShape{});
    const Eigen::Vector3d c = sim->robot().tool_point_world();
    sim->environment().add_plane(Eigen::Vector3d::UnitZ(), c.z() - kRadius / 2, frictionless());
    const Environment::Wrench3 now = sim->environment().contact_wrench_now();
    if (!ball) {
      EXPECT_EQ(now.force, Eigen::Vector3d::Zero());
      continue;
    }
    EXPECT_LT((now.force - kStiffness * kRadius / 2 * Eigen::Vector3d::UnitZ()).norm(), 1e-9);
    EXPECT_LT(now.moment.norm(), 1e-15);  // the normal force passes through the centre
    // the physics step applies it, and its penetration is the ball's
    sim->advance(JointVector::Zero(7));
    EXPECT_NEAR(sim->environment().contact_force().z(), kStiffness * kRadius / 2, 1e-9);
    EXPECT_NEAR(sim->environment().penetration(), kRadius / 2, 1e-12);
  }
  // 10 um clear of the plane: no contact
  auto clear = panda(kBall);
  clear->environment().add_plane(Eigen::Vector3d::UnitZ(), clear->robot().tool_point_world().z() - kRadius - 1e-5,
                                 frictionless());
  EXPECT_EQ(clear->environment().contact_wrench_now().force, Eigen::Vector3d::Zero());
}

TEST(SphereTool, ABallOnASphereOrACylinderPressesAlongTheNormalThroughItsCentre) {
  constexpr double kWorkpiece = 0.2, kDepth = 0.002;  // m: the workpiece's radius, the ball's depth
  // a sphere whose centre lies R + r - d from the ball's, along u
  {
    auto sim = panda(kBall);
    const Eigen::Vector3d c = sim->robot().tool_point_world();
    const Eigen::Vector3d u = Eigen::Vector3d(0.3, -0.2, 1.0).normalized();
    sim->environment().add_sphere(c - (kWorkpiece + kRadius - kDepth) * u, kWorkpiece, frictionless());
    const Environment::Wrench3 now = sim->environment().contact_wrench_now();
    EXPECT_LT((now.force - kStiffness * kDepth * u).norm(), 1e-9);
    EXPECT_LT(now.moment.norm(), 1e-15);
  }
  // a cylinder along y whose axis lies R + r - d from the ball's centre, along u (normal to y)
  {
    auto sim = panda(kBall);
    const Eigen::Vector3d c = sim->robot().tool_point_world();
    const Eigen::Vector3d u = Eigen::Vector3d(0.4, 0.0, 1.0).normalized();
    sim->environment().add_cylinder(c - (kWorkpiece + kRadius - kDepth) * u, kWorkpiece, 1.0, Eigen::Vector3d::UnitY(),
                                    frictionless());
    const Environment::Wrench3 now = sim->environment().contact_wrench_now();
    EXPECT_LT((now.force - kStiffness * kDepth * u).norm(), 1e-9);
    EXPECT_LT(now.moment.norm(), 1e-15);
  }
}

TEST(SphereTool, ASlidingBallFeelsFrictionAtItsContactPoint) {
  // pressed 2 mm into a plane with friction and moving (translating and turning): on its first
  // contact the anchor is the contact point, the trial force -D v_ct exceeds mu F_n, so it slides
  // with f_t = -mu F_n v_ct / |v_ct|, v_ct the tangential velocity of the contact point
  auto sim = panda(kBall);
  JointVector dq(7);
  dq << 0.2, -0.1, 0.3, 0.1, -0.2, 0.3, 0.5;  // rad/s
  sim->set_joint_state(ready(), dq);
  ContactParams contact;
  contact.stiffness = 1.0e4;  // N/m
  contact.damping = 50.0;     // N*s/m
  contact.friction = 0.2;
  const double depth = 2.0e-3;  // m
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  sim->environment().add_plane(n, sim->robot().tool_point_world().z() - kRadius + depth, contact);
  Eigen::Matrix3d R;
  Eigen::Vector3d omega;
  sim->robot().tool_frame_world(R, omega);
  const Eigen::Vector3d v = sim->robot().tool_jacobian_world() * dq;
  const Eigen::Vector3d arm = -kRadius * n;
  const Eigen::Vector3d vc = v + omega.cross(arm);
  const Eigen::Vector3d vct = vc - vc.dot(n) * n;
  const double normal = std::max(0.0, contact.stiffness * depth - contact.damping * vc.dot(n));  // N
  ASSERT_GT(normal, 0.0);
  ASSERT_GT(contact.damping * vct.norm(), contact.friction * normal);  // it slides
  // the ball's turn moves its contact point: v_ct is not the centre's tangential velocity
  ASSERT_GT((vct - (v - v.dot(n) * n)).norm(), 1e-3);
  const Eigen::Vector3d friction = -contact.friction * normal * vct.normalized();
  const Environment::Wrench3 now = sim->environment().contact_wrench_now();
  EXPECT_LT((now.force - (normal * n + friction)).norm(), 1e-12);
  EXPECT_LT((now.moment - arm.cross(friction)).norm(), 1e-14);
  EXPECT_GT(now.moment.norm(), 1e-4);  // N*m: not a trivial zero
}

TEST(SphereTool, ABallSpunAboutTheNormalFeelsNoFriction) {
  // at "ready", joint 7 alone spins the ball about the vertical through its centre: the contact
  // point does not move, so nothing slides (a spun disc feels -mu (F / 2) r, disc_tool_test.cc)
  auto sim = panda(kBall);
  JointVector spin = JointVector::Zero(7);
  spin[6] = 1.0;  // rad/s
  sim->set_joint_state(ready(), spin);
  ContactParams contact;
  contact.stiffness = 1.0e4;
  contact.damping = 50.0;
  contact.friction = 0.3;
  const double depth = 1.0e-4;
  sim->environment().add_plane(Eigen::Vector3d::UnitZ(), sim->robot().tool_point_world().z() - kRadius + depth,
                               contact);
  const Environment::Wrench3 now = sim->environment().contact_wrench_now();
  EXPECT_NEAR(now.force.z(), contact.stiffness * depth, 1e-9);
  EXPECT_LT(now.force.head<2>().norm(), 1e-9);
  EXPECT_LT(now.moment.norm(), 1e-11);
}

TEST(SphereTool, ABallNeedsAnArmThatReportsItsOrientation) {
  SimulationConfig config;
  config.tool = kBall;
  EXPECT_THROW(Simulation(config, PlanarArmParams()), std::invalid_argument);
}

}  // namespace
}  // namespace mvdc::sim
