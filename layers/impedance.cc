#include "layers/impedance.h"

#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Cholesky>

#include "layers/damping.h"

namespace mvdc {

namespace {
constexpr double kPseudoInverseDamping = 1e-6;  // lambda, m (regularizes J J^T near singularities)
using HeldJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxAxes + 3, kMaxJoints>;
using HeldSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxAxes + 3, kMaxAxes + 3>;
}  // namespace

void Impedance::reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const {
  const RobotState& robot = context.robot;
  if (gains_.orientation_stiffness > 0.0 || gains_.orientation_damping > 0.0) {
    if (!robot.has_orientation || robot.J_angular.cols() != robot.q.size()) {
      throw std::invalid_argument("the impedance node holds the orientation, but the robot state has no orientation");
    }
  }
  std::fill(state.begin(), state.end(), 0.0);
  for (int j = 0; j < robot.q.size(); ++j) state[static_cast<std::size_t>(j)] = robot.q[j];
  const Eigen::Quaterniond& o = robot.orientation;
  state[kMaxJoints + 0] = o.w();
  state[kMaxJoints + 1] = o.x();
  state[kMaxJoints + 2] = o.y();
  state[kMaxJoints + 3] = o.z();
  self.x = context.tool_position;
  self.dx.setZero();
  self.ddx.setZero();
}

void Impedance::command(const CommandContext& context, std::span<double> state, AxisVector& task_force,
                        JointVector& torque) const {
  const RobotState& robot = context.robot;
  const NodeMotion& ref = context.reference;
  // task-space impedance toward the reference
  task_force.noalias() = -gains_.damping * (context.tool_velocity - ref.dx);
  task_force.noalias() -= gains_.stiffness * (context.tool_position - ref.x);
  torque.noalias() = context.jacobian.transpose() * task_force;

  // the orientation is held when asked and the robot state carries it (checked at reset)
  const bool hold_orientation = (gains_.orientation_stiffness > 0.0 || gains_.orientation_damping > 0.0) &&
                                robot.has_orientation && robot.J_angular.cols() == robot.q.size();
  if (hold_orientation) {
    const Eigen::Quaterniond held(state[kMaxJoints + 0], state[kMaxJoints + 1], state[kMaxJoints + 2],
                                  state[kMaxJoints + 3]);
    Eigen::Quaterniond error = robot.orientation * held.conjugate();
    if (error.w() < 0.0) error.coeffs() = -error.coeffs();
    const Eigen::Vector3d e_o = 2.0 * error.vec();
    const Eigen::Vector3d moment =
        -gains_.orientation_stiffness * e_o - gains_.orientation_damping * robot.angular_velocity;
    torque.noalias() += robot.J_angular.transpose() * moment;
  }

  if (gains_.posture_stiffness > 0.0 || gains_.posture_damping > 0.0) {
    const int joints = static_cast<int>(robot.q.size());
    const int rows = static_cast<int>(context.jacobian.rows()) + (hold_orientation ? 3 : 0);
    HeldJacobian j(rows, joints);
    j.topRows(context.jacobian.rows()) = context.jacobian;
    if (hold_orientation) j.bottomRows(3) = robot.J_angular;
    JointVector posture(joints);
    for (int k = 0; k < joints; ++k) {
      posture[k] = -gains_.posture_stiffness * (robot.q[k] - state[static_cast<std::size_t>(k)]) -
                   gains_.posture_damping * robot.dq[k];
    }
    // N^T posture = posture - J^T (J J^T + lambda^2 I)^-1 J posture
    HeldSquare jjt(rows, rows);
    jjt.noalias() = j * j.transpose();
    jjt.diagonal().array() += kPseudoInverseDamping * kPseudoInverseDamping;
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAxes + 3, 1> jp(rows);
    jp.noalias() = j * posture;
    Eigen::LDLT<HeldSquare> ldlt(jjt);
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAxes + 3, 1> y = ldlt.solve(jp);
    torque += posture;
    torque.noalias() -= j.transpose() * y;
  }
}

std::optional<NodeLinearModel> Impedance::linear_model() const {
  NodeLinearModel m;
  m.kind = NodeLinearModel::Kind::kTaskImpedance;
  m.damping = gains_.damping;
  m.stiffness = gains_.stiffness;
  if (gains_.posture_stiffness > 0.0 || gains_.posture_damping > 0.0) {
    m.notes.push_back(
        "the impedance's null-space posture term is left out: the task-space model sees no joint posture");
  }
  if (gains_.orientation_stiffness > 0.0 || gains_.orientation_damping > 0.0) {
    m.notes.push_back(
        "the impedance's orientation hold is left out: the model leaves the tool free to rotate (task-space inertia of the translation alone)");
  }
  return m;
}

NodeType impedance_type() {
  NodeType t;
  t.name = "impedance";
  t.summary =
      "the physical layer: F = -D(x' - x_ref') - K(x - x_ref), tau = J^T F (paper eq 2), optional null-space posture and orientation hold";
  t.role = NodeRole::kCommand;
  t.params = {
      required(non_negative(axis_matrix_param("stiffness", "N/m", "impedance stiffness K_di"))),
  };
  add_damping_params(t.params);
  t.params.push_back(with_default(
      positive(axis_matrix_param("mass", "kg", "nominal mass, used only to turn damping_ratio into damping")), 1.0));
  t.params.push_back(with_default(
      non_negative(number_param("posture_stiffness", "N*m/rad",
                                "null-space stiffness toward the joint posture at reset (redundant arms)")),
      0.0));
  t.params.push_back(
      with_default(non_negative(number_param("posture_damping", "N*m*s/rad", "null-space joint damping")), 0.0));
  t.params.push_back(
      with_default(non_negative(number_param("orientation_stiffness", "N*m/rad",
                                             "holds the tool orientation at reset (spatial arms; 0 = off)")),
                   0.0));
  t.params.push_back(with_default(
      non_negative(number_param("orientation_damping", "N*m*s/rad", "angular damping of the orientation hold")), 0.0));
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<Node> {
    Impedance::Gains gains;
    gains.stiffness = ctx.params.matrix("stiffness");
    auto damping = resolve_damping(ctx, ctx.params.matrix("mass"), gains.stiffness);
    if (!damping) return nullptr;
    gains.damping = *damping;
    gains.posture_stiffness = ctx.params.number("posture_stiffness");
    gains.posture_damping = ctx.params.number("posture_damping");
    gains.orientation_stiffness = ctx.params.number("orientation_stiffness");
    gains.orientation_damping = ctx.params.number("orientation_damping");
    return std::make_unique<Impedance>(std::move(gains));
  };
  return t;
}

}  // namespace mvdc
