#include "analysis/robot_at_point.h"

#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Geometry>
#include <Eigen/LU>

#include "analysis/contact_face.h"
#include "scenario/robots/robot_type.h"
#include "sim/planar_arm.h"
#include "sim/urdf_arm.h"
#include "sim/world.h"

namespace mvdc::analysis {

namespace {

RobotAtPoint planar_at(const sim::ScenarioCase& c, const AxisVector& tool, const JointSpaceGains& gains,
                       bool joint_space) {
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
  if (gains.holds_posture() || gains.holds_orientation())
    r.notes.push_back(
        "the planar arm is modelled in task space: the impedance's posture and orientation terms are left out");
  if (joint_space) {  // its position servo acts on the joints
    ArmModel a;
    a.M = planar_mass_matrix(c.robot.arm, q[1]);
    a.J = J;
    a.Kj = a.Dj = Eigen::MatrixXd::Zero(2, 2);
    a.friction = Eigen::VectorXd::Zero(2);
    a.joint_names = {"joint1", "joint2"};
    r.arm = std::move(a);
    r.notes.push_back(
        "the planar arm is modelled in joint space for its position servo (its closed-form M(q) and J at the "
        "operating pose, gravity compensation exact)");
  }
  return r;
}

// The pose nearest the start (damped least squares from the initial joints) with the tool point
// at `tool` on the task axes, its other world coordinates and the tool-link orientation as at
// the start (what the impedance holds).
// What the impedance adds in joint space besides J^T F at pose q (layers/impedance.h), N*m: the
// orientation hold J_w^T (-K_o e_o) and the null-space posture N^T (-K_q (q - q_reset)) at rest.
Eigen::VectorXd joint_space_torque(const sim::UrdfChain& chain, const Eigen::Vector3d& offset,
                                   const std::vector<int>& world_axis, const JointVector& q_reset,
                                   const JointSpaceGains& g, const JointVector& q) {
  const Eigen::Isometry3d T = chain.tool_link_pose(q);
  const auto J6 = chain.jacobian(q, Eigen::Vector3d(T * offset));
  Eigen::VectorXd tau = Eigen::VectorXd::Zero(chain.dof());
  const bool hold = g.holds_orientation();
  if (hold) {
    const Eigen::Quaterniond held(chain.tool_link_pose(q_reset).linear());
    Eigen::Quaterniond error = Eigen::Quaterniond(T.linear()).normalized() * held.normalized().conjugate();
    if (error.w() < 0.0) error.coeffs() = -error.coeffs();
    tau += J6.bottomRows<3>().transpose() * (-g.orientation_stiffness * 2.0 * error.vec());
  }
  if (g.holds_posture()) {
    const auto rows = static_cast<Eigen::Index>(world_axis.size()) + (hold ? 3 : 0);
    Eigen::MatrixXd Jh(rows, chain.dof());
    for (std::size_t a = 0; a < world_axis.size(); ++a) Jh.row(static_cast<Eigen::Index>(a)) = J6.row(world_axis[a]);
    if (hold) Jh.bottomRows(3) = J6.bottomRows<3>();
    tau += null_space_projector(Jh) * (-g.posture_stiffness * (q - q_reset));
  }
  return tau;
}

// The arm in joint space at pose q (analysis/arm_model.h): K_j is the numerical Jacobian of
// joint_space_torque (central differences), D_j its velocity terms J_w^T D_o J_w + N^T D_q.
ArmModel urdf_arm_model(const sim::UrdfChain& chain, const Eigen::Vector3d& offset, const std::vector<int>& world_axis,
                        const JointVector& q_reset, const JointSpaceGains& g, const JointVector& q,
                        const Eigen::MatrixXd& Jt, const Eigen::MatrixXd& M, const Eigen::VectorXd& friction) {
  const int n = chain.dof();
  ArmModel arm;
  arm.M = M;
  arm.J = Jt;
  arm.friction = friction;
  for (const auto& joint : chain.joints()) arm.joint_names.push_back(joint.name);
  arm.Kj = Eigen::MatrixXd::Zero(n, n);
  arm.Dj = Eigen::MatrixXd::Zero(n, n);
  constexpr double kStep = 1e-6;  // rad
  for (int j = 0; j < n; ++j) {
    JointVector qp = q, qm = q;
    qp[j] += kStep;
    qm[j] -= kStep;
    arm.Kj.col(j) = -(joint_space_torque(chain, offset, world_axis, q_reset, g, qp) -
                      joint_space_torque(chain, offset, world_axis, q_reset, g, qm)) /
                    (2.0 * kStep);
  }
  const Eigen::Isometry3d T = chain.tool_link_pose(q);
  const auto J6 = chain.jacobian(q, Eigen::Vector3d(T * offset));
  const bool hold = g.holds_orientation();
  if (hold) arm.Dj += g.orientation_damping * J6.bottomRows<3>().transpose() * J6.bottomRows<3>();
  if (g.holds_posture()) {
    Eigen::MatrixXd Jh(Jt.rows() + (hold ? 3 : 0), n);
    Jh.topRows(Jt.rows()) = Jt;
    if (hold) Jh.bottomRows(3) = J6.bottomRows<3>();
    arm.Dj += g.posture_damping * null_space_projector(Jh);
  }
  return arm;
}

RobotAtPoint urdf_at(const sim::ScenarioCase& c, const AxisVector& tool, const std::vector<std::string>& axes,
                     const JointSpaceGains& gains, bool position_servo) {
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
  if (position_servo) {
    // the joint position command's differential IK (layers/joint_position_command.h) holds the
    // task axes only: the pose its minimal-norm joint motion reaches along the straight path from
    // the start, in small steps each solved on the task rows
    const Eigen::Vector3d start = tool_point(q);
    constexpr int kSteps = 100;
    for (int step = 1; step <= kSteps; ++step) {
      const Eigen::Vector3d g = start + (goal - start) * (static_cast<double>(step) / kSteps);
      for (int it = 0; it < 50; ++it) {
        const Eigen::Vector3d p = tool_point(q);
        const auto J6 = chain.jacobian(q, p);
        Eigen::MatrixXd Jt(static_cast<Eigen::Index>(axes.size()), chain.dof());
        Eigen::VectorXd err(static_cast<Eigen::Index>(axes.size()));
        for (std::size_t a = 0; a < axes.size(); ++a) {
          const auto i = static_cast<Eigen::Index>(a);
          Jt.row(i) = world_axis[a] >= 0 ? Eigen::VectorXd(J6.row(world_axis[a]).transpose())
                                         : Eigen::VectorXd::Zero(chain.dof());
          err[i] = world_axis[a] >= 0 ? g[world_axis[a]] - p[world_axis[a]] : 0.0;
        }
        err_norm = err.norm();
        if (err_norm < 1e-13) break;
        Eigen::MatrixXd JJt = Jt * Jt.transpose();
        JJt.diagonal().array() += kLambda * kLambda;
        q += Jt.transpose() * JJt.partialPivLu().solve(err);
      }
    }
    if (err_norm > 1e-7)
      throw std::runtime_error(fmt::format(
          "the joint position command's differential IK does not reach the point (residual {:.3g})", err_norm));
  }
  for (int it = 0; it < 200 && !position_servo; ++it) {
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
  if (!position_servo && err_norm > 1e-7)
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
  Eigen::VectorXd b = Eigen::VectorXd::Zero(chain.dof());
  if (const auto& f = c.robot.urdf.friction) {
    // Gaz et al.'s friction tau_f = phi1/(1 + exp(-phi2 (dq + phi3))) - ... is smooth: about an
    // operating point at rest a small motion sees its slope at dq = 0 as joint damping,
    // B_j = phi1 phi2 e/(1 + e)^2 with e = exp(-phi2 phi3) (N*m*s/rad).
    for (int j = 0; j < chain.dof(); ++j) {
      const double e = std::exp(-f->phi2[j] * f->phi3[j]);
      b[j] = f->phi1[j] * f->phi2[j] * e / ((1.0 + e) * (1.0 + e));
    }
    // dynamically consistent inverse Jbar = M^-1 J^T Lambda: task damping D = Jbar^T B Jbar (N*s/m)
    const Eigen::MatrixXd Jbar = Minv * Jt.transpose() * r.inverse_task_inertia.inverse();
    r.task_damping = Jbar.transpose() * b.asDiagonal() * Jbar;
    r.notes.push_back(
        "joint friction is linearised at rest (its slope at zero speed, small motions only) as joint damping");
  }
  r.arm = urdf_arm_model(chain, offset, world_axis, *c.robot.initial_joint_positions, gains, q, Jt,
                         chain.mass_matrix(q), b);
  r.notes.push_back(position_servo
                        ? "the URDF arm is modelled in joint space at the operating pose (its mass matrix there; the "
                          "pose the command's minimal-norm differential IK reaches along the straight path from the "
                          "start, the orientation free; gravity compensation exact)"
                        : "the URDF arm is modelled in joint space at the operating pose (its mass matrix there, the "
                          "impedance's posture and orientation terms linearised, gravity compensation exact)");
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
  // dx_task = S^T J dq; the posture's null space and the orientation hold do not change (the task
  // rows span the same world directions)
  if (robot.arm) robot.arm->J = S.transpose() * robot.arm->J;
  return robot;
}

namespace {

using ModelAt = RobotAtPoint (*)(const sim::ScenarioCase& c, const AxisVector& tool,
                                 const std::vector<std::string>& axes, const JointSpaceGains& gains,
                                 bool position_servo);
struct RobotModelEntry {
  const char* type;  ///< a robot type's name (scenario/robots/)
  ModelAt at;
};

// The analysis's model of each robot type, one line per type.
const RobotModelEntry* model_of(const sim::ScenarioCase& c) {
  static const RobotModelEntry models[] = {
      {"planar_2link", [](const sim::ScenarioCase& s, const AxisVector& tool, const std::vector<std::string>&,
                          const JointSpaceGains& gains, bool servo) { return planar_at(s, tool, gains, servo); }},
      {"urdf", urdf_at},
  };
  const sim::RobotType* type = sim::find_robot_type(c.robot.type);
  for (const RobotModelEntry& m : models)
    if (type && type == sim::find_robot_type(m.type)) return &m;
  return nullptr;
}

}  // namespace

bool robot_modelled(const sim::ScenarioCase& c) { return model_of(c) != nullptr; }

RobotAtPoint robot_at_point(const sim::ScenarioCase& c, const AxisVector& tool, const std::vector<std::string>& axes,
                            const JointSpaceGains& gains, bool position_servo) {
  if (const RobotModelEntry* m = model_of(c)) return m->at(c, tool, axes, gains, position_servo);
  throw std::invalid_argument(
      fmt::format("the stability analysis models the planar_2link and urdf robots, found '{}'", c.robot.type));
}

}  // namespace mvdc::analysis
