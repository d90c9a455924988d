// A disc tool (sim/tool_shape.h) against closed forms: its penalty points; the force and the moment
// of a tilted pad pressed into a plane, fully and partly in contact (the moment of the penalty
// distribution, to 1e-9), in the physics step and applied to the arm; the contact moment in the
// wrist sensor's reading; a point tool without moment; a spinning pad's friction moment; the
// refusals.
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
constexpr double kStiffness = 5.0e4;  // N/m, the plane's
constexpr double kRadius = 0.03;      // m, the pad's

TEST(ToolShape, APointToolIsOnePointOfWeightOne) {
  const std::vector<ToolContactPoint> points = tool_contact_points(ToolShape{});
  ASSERT_EQ(points.size(), 1u);
  EXPECT_EQ(points[0].offset, Eigen::Vector3d::Zero());
  EXPECT_EQ(points[0].weight, 1.0);
}

TEST(ToolShape, ADiscIsItsCentreAndAnEvenRimWithTheMomentsOfAUniformFace) {
  const std::vector<ToolContactPoint> points =
      tool_contact_points(ToolShape{.kind = ToolKind::kDisc, .radius = kRadius, .ring_points = 12});
  ASSERT_EQ(points.size(), 13u);
  EXPECT_EQ(points[0].offset, Eigen::Vector3d::Zero());
  EXPECT_EQ(points[0].weight, 0.5);
  double weight = 0.0;
  Eigen::Vector3d first = Eigen::Vector3d::Zero();
  Eigen::Matrix3d second = Eigen::Matrix3d::Zero();
  for (const ToolContactPoint& p : points) {
    weight += p.weight;
    first += p.weight * p.offset;
    second += p.weight * p.offset * p.offset.transpose();
    if (&p != &points[0]) {
      EXPECT_NEAR(p.offset.head<2>().norm(), kRadius, 1e-15);
      EXPECT_EQ(p.offset.z(), 0.0);
    }
  }
  EXPECT_NEAR(weight, 1.0, 1e-15);
  EXPECT_LT(first.norm(), 1e-17);
  // a uniform pressure over the face: the second moment of area per area is r^2 / 4 about a diameter
  const Eigen::Matrix3d uniform = Eigen::Vector3d(kRadius * kRadius / 4, kRadius * kRadius / 4, 0).asDiagonal();
  EXPECT_LT((second - uniform).cwiseAbs().maxCoeff(), 1e-18);
}

TEST(ToolShape, BadShapesAreRefused) {
  try {
    tool_contact_points(ToolShape{.kind = ToolKind::kDisc, .radius = 0.02, .ring_points = 2});
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()), "ToolShape: a disc needs at least 3 rim points, got 2");
  }
  EXPECT_THROW(tool_contact_points(ToolShape{.radius = -0.01}), std::invalid_argument);
  EXPECT_THROW(tool_contact_points(ToolShape{.kind = ToolKind::kDisc, .radius = std::nan("")}), std::invalid_argument);
}

// The Panda with a pad on its TCP, at a pose whose tool axis is tilted from the vertical.
class DiscOnPlane : public ::testing::Test {
 protected:
  static JointVector tilted() {
    JointVector q(7);
    q << 0.1, -M_PI / 4, 0.05, -3 * M_PI / 4, 0.0, M_PI / 2 + 0.06, M_PI / 4;  // rad
    return q;
  }
  static std::unique_ptr<Simulation> make(const ToolShape& tool, std::optional<WristSensorParams> wrist = {}) {
    SimulationConfig config;
    config.tool = tool;
    config.wrist = wrist;
    UrdfArmParams arm;
    arm.chain = UrdfChain::load(kPanda, "panda_tcp");
    auto sim = std::make_unique<Simulation>(
        config, [&](World& world) -> std::unique_ptr<RobotModel> { return std::make_unique<UrdfArm>(world, arm); });
    sim->set_joint_state(tilted(), JointVector::Zero(7));
    return sim;
  }
  // the plane z <= tool point z + depth (the tool point that deep under it), frictionless
  static void add_plane(Simulation& sim, double depth) {
    ContactParams contact;
    contact.stiffness = kStiffness;
    sim.environment().add_plane(Eigen::Vector3d::UnitZ(), sim.robot().tool_point_world().z() + depth, contact);
    sim.set_joint_state(tilted(), JointVector::Zero(7));
  }
  static Eigen::Matrix3d tool_rotation(const Simulation& sim) {
    Eigen::Matrix3d R;
    Eigen::Vector3d omega;
    sim.robot().tool_frame_world(R, omega);
    return R;
  }
};

TEST_F(DiscOnPlane, APadFullyInContactFeelsTheForceAndTiltMomentOfAUniformFace) {
  auto sim = make(ToolShape{.kind = ToolKind::kDisc, .radius = kRadius});
  const double depth = 0.004;  // m, the tool point's
  add_plane(*sim, depth);
  const Eigen::Matrix3d R = tool_rotation(*sim);
  const Eigen::Vector3d n = Eigen::Vector3d::UnitZ();
  const double tilt = std::acos(std::abs(R.col(2).dot(n)));  // rad
  ASSERT_GT(tilt, 0.03);
  ASSERT_LT(kRadius * std::sin(tilt), depth);  // every rim point is under the surface
  // F = K d n; M = sum_i (R o_i) x (K w_i (d - n.R o_i) n) = -K (r^2/4) (R P R^T n) x n, P = diag(1, 1, 0)
  const Eigen::Matrix3d P = Eigen::Vector3d(1, 1, 0).asDiagonal();
  const Eigen::Vector3d force = kStiffness * depth * n;
  const Eigen::Vector3d moment = -kStiffness * kRadius * kRadius / 4 * (R * P * R.transpose() * n).cross(n);
  EXPECT_GT(moment.norm(), 0.3);  // N*m: not a trivial zero
  const Environment::Wrench3 now = sim->environment().contact_wrench_now();
  EXPECT_LT((now.force - force).norm(), 1e-9);
  EXPECT_LT((now.moment - moment).norm(), 1e-9);
  // the moment turns the pad back towards flat: it opposes the tilt of the tool axis
  const Eigen::Vector3d towards_flat = R.col(2).cross(R.col(2).dot(n) > 0 ? n : Eigen::Vector3d(-n));
  EXPECT_GT(moment.dot(towards_flat), 0.0);

  // the physics step applies what the state at its start gives (one substep: exactly that state)
  double deepest = 0.0;  // m, of the lowest point
  for (const ToolContactPoint& c : tool_contact_points(ToolShape{.kind = ToolKind::kDisc, .radius = kRadius}))
    deepest = std::max(deepest, depth - n.dot(R * c.offset));
  sim->advance(JointVector::Zero(7));
  EXPECT_LT((sim->environment().contact_force() - force).norm(), 1e-9);
  EXPECT_LT((sim->true_moment_world() - moment).norm(), 1e-9);
  EXPECT_NEAR(sim->environment().penetration(), deepest, 1e-12);
}

TEST_F(DiscOnPlane, APadTouchingAtItsRimFeelsOnlyThePointsUnderTheSurface) {
  const ToolShape tool{.kind = ToolKind::kDisc, .radius = kRadius, .ring_points = 16};
  auto sim = make(tool);
  add_plane(*sim, -0.001);  // the centre 1 mm above the surface, the lower rim below it
  const Eigen::Matrix3d R = tool_rotation(*sim);
  const Eigen::Vector3d p = sim->robot().tool_point_world();
  const double surface = p.z() - 0.001;
  Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  int inside = 0;
  for (const ToolContactPoint& c : tool_contact_points(tool)) {
    const Eigen::Vector3d arm = R * c.offset;
    const double d = surface - (p + arm).z();
    if (!(d > 0.0)) continue;
    ++inside;
    const Eigen::Vector3d f = kStiffness * c.weight * d * Eigen::Vector3d::UnitZ();
    force += f;
    moment += arm.cross(f);
  }
  ASSERT_GT(inside, 0);
  ASSERT_LT(inside, 8);  // only part of the rim
  const Environment::Wrench3 now = sim->environment().contact_wrench_now();
  EXPECT_LT((now.force - force).norm(), 1e-9);
  EXPECT_LT((now.moment - moment).norm(), 1e-9);
  EXPECT_GT(now.moment.norm(), 1e-3);
}

TEST_F(DiscOnPlane, APointToolHasNoMoment) {
  auto sim = make(ToolShape{});
  add_plane(*sim, 0.004);
  const Environment::Wrench3 now = sim->environment().contact_wrench_now();
  EXPECT_LT((now.force - kStiffness * 0.004 * Eigen::Vector3d::UnitZ()).norm(), 1e-9);
  EXPECT_EQ(now.moment, Eigen::Vector3d::Zero());
  sim->advance(JointVector::Zero(7));
  EXPECT_EQ(sim->true_moment_world(), Eigen::Vector3d::Zero());
}

TEST_F(DiscOnPlane, TheWristSensorReadsTheContactMoment) {
  WristSensorParams wrist;  // at the tool-link origin, no tool mass, no filter: the contact alone
  auto sim = make(ToolShape{.kind = ToolKind::kDisc, .radius = kRadius}, wrist);
  add_plane(*sim, 0.004);
  const Environment::Wrench3 now = sim->environment().contact_wrench_now();
  const WristKinematics& k = sim->wrist_kinematics();
  const Eigen::Matrix3d R_ws = sim->wrist_sensor()->sensor_rotation(k);
  const Eigen::Vector3d r_p = R_ws.transpose() * (k.contact_point - sim->wrist_sensor()->sensor_origin(k));
  const Eigen::Vector3d f = R_ws.transpose() * now.force;
  const Eigen::Vector3d m = r_p.cross(f) + R_ws.transpose() * now.moment;
  EXPECT_LT((sim->sensed().wrench.head<3>() - f).norm(), 1e-9);
  EXPECT_LT((sim->sensed().wrench.tail<3>() - m).norm(), 1e-9);
  EXPECT_GT((R_ws.transpose() * now.moment).norm(), 0.3);  // the pad's own moment is part of it
}

// Pressed flat at "ready" (the TCP's z axis straight down, on joint 7's axis) and spun about its
// axis by joint 7 alone: each rim point slides on its first contact (its damped trial force
// D w |v| beyond mu K w d), so it feels mu K w d against its own velocity omega x arm; the centre
// does not move and feels none. The friction moment about the axis is -mu (K d / 2) r: the rim's
// half of the force at the rim (a uniform pressure over a continuous face would give 2/3 mu F r).
TEST(DiscTool, ASpinningPadFeelsTheRimsFrictionMoment) {
  SimulationConfig config;
  config.tool = ToolShape{.kind = ToolKind::kDisc, .radius = kRadius};
  UrdfArmParams arm;
  arm.chain = UrdfChain::load(kPanda, "panda_tcp");
  Simulation sim(config,
                 [&](World& world) -> std::unique_ptr<RobotModel> { return std::make_unique<UrdfArm>(world, arm); });
  JointVector ready(7), spin = JointVector::Zero(7);
  ready << 0, -M_PI / 4, 0, -3 * M_PI / 4, 0, M_PI / 2, M_PI / 4;
  spin[6] = 1.0;  // rad/s
  sim.set_joint_state(ready, spin);
  ContactParams contact;
  contact.stiffness = 1.0e4;  // N/m
  contact.damping = 50.0;     // N*s/m: rim trial 50 * 0.03 = 1.5 N per unit weight, mu K d = 0.3 N
  contact.friction = 0.3;
  const double depth = 1.0e-4;  // m
  sim.environment().add_plane(Eigen::Vector3d::UnitZ(), sim.robot().tool_point_world().z() + depth, contact);
  Eigen::Matrix3d R;
  Eigen::Vector3d omega;
  sim.robot().tool_frame_world(R, omega);
  ASSERT_NEAR(std::abs(R.col(2).z()), 1.0, 1e-9);                      // the pad lies flat
  ASSERT_NEAR(omega.norm(), 1.0, 1e-9);                                // spun about its own axis
  ASSERT_LT((sim.robot().tool_jacobian_world() * spin).norm(), 1e-9);  // its centre at rest
  const Environment::Wrench3 now = sim.environment().contact_wrench_now();
  const double normal = contact.stiffness * depth;  // N
  EXPECT_NEAR(now.force.z(), normal, 1e-9);
  EXPECT_LT(now.force.head<2>().norm(), 1e-12);  // the rim's frictions cancel
  const Eigen::Vector3d moment = -contact.friction * normal / 2 * kRadius * omega.normalized();
  EXPECT_LT((now.moment - moment).norm(), 1e-12) << now.moment.transpose() << " vs " << moment.transpose();
}

TEST(DiscTool, ADiscNeedsAnArmThatReportsItsOrientation) {
  SimulationConfig config;
  config.tool = ToolShape{.kind = ToolKind::kDisc, .radius = kRadius};
  try {
    Simulation sim(config, PlanarArmParams());
    ADD_FAILURE() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_EQ(std::string(e.what()),
              "Environment::set_tool: a tool with extent needs a robot that reports its tool orientation (a URDF "
              "arm)");
  }
}

}  // namespace
}  // namespace mvdc::sim
