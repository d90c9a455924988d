#include "sim/analysis/robot_at_point.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "sim/analysis/contact_face.h"
#include "sim/planar_arm.h"
#include "sim/urdf_arm.h"
#include "sim/world.h"

namespace mvdc::analysis {

namespace {

RobotAtPoint planar_at(const sim::ScenarioCase& c, const AxisVector& tool) {
  sim::World world(c.gravity);
  sim::PlanarArm arm(world, c.robot.arm);
  sim::Elbow elbow = sim::Elbow::kDown;
  if (c.robot.initial_joint_positions && (*c.robot.initial_joint_positions)[1] > 0.0) elbow = sim::Elbow::kUp;
  const Eigen::Vector2d q = arm.inverse_kinematics(Eigen::Vector2d(tool[0], tool[1]), elbow);
  const Eigen::Matrix2d J = arm.jacobian(q);
  RobotAtPoint r;
  r.q = JointVector(q);
  r.inverse_task_inertia = J * planar_mass_matrix(c.robot.arm, q[1]).inverse() * J.transpose();
  r.task_damping = Eigen::MatrixXd::Zero(2, 2);
  return r;
}

// The pose nearest the start (damped least squares from the initial joints) with the tool point
// at `tool` on the task axes, its other world coordinates and the tool-link orientation as at
// the start (what the impedance holds).
RobotAtPoint urdf_at(const sim::ScenarioCase& c, const AxisVector& tool, const std::vector<std::string>& axes) {
  const sim::UrdfChain& chain = *c.robot.urdf.chain;
  const Eigen::Vector3d offset = c.robot.urdf.tool_offset;
  if (!c.robot.initial_joint_positions) throw std::invalid_argument("a urdf robot needs initial_joint_positions");
  JointVector q = *c.robot.initial_joint_positions;
  auto tool_point = [&](const JointVector& qq) {
    return Eigen::Vector3d(chain.tool_link_pose(qq) * offset);
  };  // base-link frame
  const Eigen::Matrix3d R0 = chain.tool_link_pose(q).linear();
  Eigen::Vector3d goal = tool_point(q);
  const Eigen::Vector3d base = c.robot.urdf.base_position;
  std::vector<int> world_axis;
  for (const auto& a : axes) world_axis.push_back(world_component(a));
  for (std::size_t a = 0; a < axes.size(); ++a) {
    if (world_axis[a] >= 0) goal[world_axis[a]] = tool[static_cast<Eigen::Index>(a)] - base[world_axis[a]];
  }
  constexpr double kLambda = 1e-3;
  double err_norm = 0.0;
  for (int it = 0; it < 200; ++it) {
    const Eigen::Isometry3d T = chain.tool_link_pose(q);
    const Eigen::Vector3d p = T * offset;
    Eigen::Matrix<double, 6, 1> err;
    err.head<3>() = goal - p;
    const Eigen::AngleAxisd rot(R0 * T.linear().transpose());
    err.tail<3>() = rot.angle() * rot.axis();
    err_norm = err.norm();
    if (err_norm < 1e-12) break;
    const auto J = chain.jacobian(q, p);
    Eigen::MatrixXd JJt = J * J.transpose();
    JJt.diagonal().array() += kLambda * kLambda;
    const Eigen::VectorXd dq = J.transpose() * JJt.partialPivLu().solve(Eigen::VectorXd(err));
    q += dq;
  }
  if (err_norm > 1e-7)
    throw std::runtime_error(
        fmt::format("no pose of the arm puts the tool there with the start orientation (residual {:.3g})", err_norm));
  const Eigen::Vector3d p = tool_point(q);
  const auto J6 = chain.jacobian(q, p);
  Eigen::MatrixXd Jt(static_cast<Eigen::Index>(axes.size()), chain.dof());
  for (std::size_t a = 0; a < axes.size(); ++a) Jt.row(static_cast<Eigen::Index>(a)) = J6.row(world_axis[a]);
  const Eigen::MatrixXd Minv = chain.mass_matrix(q).inverse();
  RobotAtPoint r;
  r.q = q;
  r.inverse_task_inertia = Jt * Minv * Jt.transpose();
  r.task_damping = Eigen::MatrixXd::Zero(Jt.rows(), Jt.rows());
  if (const auto& f = c.robot.urdf.friction) {
    // Gaz et al.'s friction tau_f = phi1/(1 + exp(-phi2 (dq + phi3))) - ... is smooth: about an
    // operating point at rest a small motion sees its slope at dq = 0 as joint damping,
    // B_j = phi1 phi2 e/(1 + e)^2 with e = exp(-phi2 phi3) (N*m*s/rad).
    Eigen::VectorXd b(chain.dof());
    for (int j = 0; j < chain.dof(); ++j) {
      const double e = std::exp(-f->phi2[j] * f->phi3[j]);
      b[j] = f->phi1[j] * f->phi2[j] * e / ((1.0 + e) * (1.0 + e));
    }
    // dynamically consistent inverse Jbar = M^-1 J^T Lambda: task damping D = Jbar^T B Jbar (N*s/m)
    const Eigen::MatrixXd Jbar = Minv * Jt.transpose() * r.inverse_task_inertia.inverse();
    r.task_damping = Jbar.transpose() * b.asDiagonal() * Jbar;
    r.notes.push_back(
        "joint friction is linearised at rest (its slope at zero speed, small motions only) and mapped to task-space damping");
  }
  r.notes.push_back(
      "the URDF arm's task-space inertia is taken at the operating pose; its null-space motion is left out");
  return r;
}

}  // namespace

Eigen::Matrix2d planar_mass_matrix(const sim::PlanarArmParams& arm, double q2) {
  return sim::PlanarArm::mass_matrix(arm, q2);
}

RobotAtPoint in_task_frame(RobotAtPoint robot, const TaskFrame& frame) {
  if (!frame.rotated) return robot;
  const Eigen::MatrixXd S = frame.on_axes;
  robot.inverse_task_inertia = S.transpose() * robot.inverse_task_inertia * S;
  robot.task_damping = S.transpose() * robot.task_damping * S;
  return robot;
}

RobotAtPoint robot_at_point(const sim::ScenarioCase& c, const AxisVector& tool, const std::vector<std::string>& axes) {
  if (c.robot.type == "planar_2link") return planar_at(c, tool);
  if (c.robot.type == "urdf") return urdf_at(c, tool, axes);
  throw std::invalid_argument(
      fmt::format("the stability analysis models the planar_2link and urdf robots, found '{}'", c.robot.type));
}

}  // namespace mvdc::analysis
