#include "layers/impedance.h"

#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Cholesky>

#include "framework/axis_kernels.h"
#include "framework/singularity.h"
#include "layers/damping.h"
#include "layers/gain_inputs.h"

namespace mvdc {

namespace {
constexpr GainInput kInputs[] = {GainInput::kStiffness, GainInput::kDamping, GainInput::kDampingRatio};

void put_matrix(const AxisMatrix& m, double* p) {
  for (Eigen::Index c = 0; c < m.cols(); ++c)
    for (Eigen::Index r = 0; r < m.rows(); ++r) *p++ = m(r, c);
}

using HeldJacobian = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxAxes + 3, kMaxJoints>;
using HeldSquare = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, kMaxAxes + 3, kMaxAxes + 3>;
}  // namespace

Impedance::Impedance(Gains gains)
    : gains_(std::move(gains)), axes_(static_cast<int>(gains_.stiffness.rows())),
      gain_inputs_(is_diagonal(gains_.stiffness) && is_diagonal(gains_.damping) && is_diagonal(gains_.mass)) {}

std::size_t Impedance::state_size() const { return block_offset() + GainBlock::size(axes_); }

void Impedance::reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const {
  const RobotState& robot = context.robot;
  if (gains_.acceleration_feedforward &&
      (!robot.has_task_inertia || robot.task_inertia.rows() != axes_ || robot.task_inertia.cols() != axes_)) {
    throw std::invalid_argument(
        "the impedance node has acceleration_feedforward: true, but the robot state offers no task inertia");
  }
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
  put_matrix(gains_.stiffness, state.data() + matrices_offset());
  put_matrix(gains_.damping, state.data() + matrices_offset() + axes_ * axes_);
  GainBlock(state.subspan(block_offset(), GainBlock::size(axes_)), axes_)
      .reset(gains_.mass, gains_.stiffness, gains_.damping, gains_.damping_ratio);
  self.x = context.tool_position;
  self.dx.setZero();
  self.ddx.setZero();
}

template <int N>
[[gnu::always_inline]] inline void Impedance::command_n(const CommandContext& context, double* state,
                                                        AxisVector& task_force, JointVector& torque) const {
  const RobotState& robot = context.robot;
  const NodeMotion& ref = context.reference;
  // task-space impedance toward the reference, with the gains in use (the state's), size-specialised:
  // F_r = sum_c (-D_rc) (x'_c - x_ref'_c), then F_r -= sum_c K_rc (x_c - x_ref_c)
  const double* stiffness = state + matrices_offset();
  const double* damping = stiffness + axes_ * axes_;
  {
    const int n = kernels::count<N>(axes_);
    double velocity_error[kMaxAxes], position_error[kMaxAxes];
    for (int r = 0; r < n; ++r) {
      velocity_error[r] = context.tool_velocity[r] - ref.dx[r];
      position_error[r] = context.tool_position[r] - ref.x[r];
    }
    double* f = task_force.data();
    for (int r = 0; r < n; ++r) {
      double s = -damping[r] * velocity_error[0];
      for (int c = 1; c < n; ++c) s += -damping[r + c * n] * velocity_error[c];
      f[r] = s;
    }
    for (int r = 0; r < n; ++r) f[r] -= kernels::row_dot<N>(stiffness, n, r, position_error);
  }
  if (gains_.acceleration_feedforward) task_force.noalias() += robot.task_inertia * ref.ddx;
  bool done = false;
  if constexpr (N != Eigen::Dynamic && N <= 3) {
    // tau_j = sum_a J_aj F_a over the axes in order: for up to 3 axes Eigen's product below sums
    // the same way (tests/bench's twin checks 2 and 3 axes bit for bit)
    const TaskJacobian& jacobian = context.jacobian;
    if (jacobian.rows() == N) {
      const double* j = jacobian.data();
      const double* f = task_force.data();
      const auto joints = jacobian.cols();
      torque.resize(joints);
      for (Eigen::Index c = 0; c < joints; ++c) {
        const double* column = j + c * N;
        double s = column[0] * f[0];
        for (int a = 1; a < N; ++a) s += column[a] * f[a];
        torque[c] = s;
      }
      done = true;
    }
  }
  if (!done) {
    // Eigen's own product: for 4 or more axes it sums contiguous columns of J in packets, an order a
    // kernel would have to copy per size
    torque.noalias() = context.jacobian.transpose() * task_force;
  }

  // the orientation is held when asked and the robot state carries it (checked at reset)
  const bool hold_orientation = (gains_.orientation_stiffness > 0.0 || gains_.orientation_damping > 0.0) &&
                                robot.has_orientation && robot.J_angular.cols() == robot.q.size();
  if (hold_orientation) {
    // the reference's orientation when it carries one, else the one held since reset
    const Eigen::Quaterniond held = ref.has_orientation
                                        ? ref.orientation
                                        : Eigen::Quaterniond(state[kMaxJoints + 0], state[kMaxJoints + 1],
                                                             state[kMaxJoints + 2], state[kMaxJoints + 3]);
    Eigen::Quaterniond error = robot.orientation * held.conjugate();
    if (error.w() < 0.0) error.coeffs() = -error.coeffs();
    const Eigen::Vector3d e_o = 2.0 * error.vec();
    const Eigen::Vector3d moment =
        ref.has_orientation
            ? Eigen::Vector3d(-gains_.orientation_stiffness * e_o -
                              gains_.orientation_damping * (robot.angular_velocity - ref.angular_velocity))
            : Eigen::Vector3d(-gains_.orientation_stiffness * e_o -
                              gains_.orientation_damping * robot.angular_velocity);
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
    jjt.diagonal().array() += kNullSpaceDamping * kNullSpaceDamping;  // framework/singularity.h
    Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAxes + 3, 1> jp(rows);
    jp.noalias() = j * posture;
    Eigen::LDLT<HeldSquare> ldlt(jjt);
    const Eigen::Matrix<double, Eigen::Dynamic, 1, 0, kMaxAxes + 3, 1> y = ldlt.solve(jp);
    torque += posture;
    torque.noalias() -= j.transpose() * y;
  }
}

void Impedance::command(const CommandContext& context, std::span<double> state, AxisVector& task_force,
                        JointVector& torque) const {
  kernels::with_axis_count(
      axes_, [&](auto axes) { command_n<decltype(axes)::value>(context, state.data(), task_force, torque); });
}

template <int N>
void Impedance::command_kernel_n(const Node& node, const CommandKernelArgs& args) {
  const CommandContext context{*args.robot,         *args.reference, *args.tool_position,
                               *args.tool_velocity, *args.jacobian,  args.dt};
  static_cast<const Impedance&>(node).command_n<N>(context, args.state, *args.task_force, *args.torque);
}

CommandKernel Impedance::command_kernel(int axes) const {
  return kernels::with_axis_count(axes, [](auto n) -> CommandKernel { return &command_kernel_n<decltype(n)::value>; });
}

std::optional<NodeLinearModel> Impedance::linear_model() const {
  NodeLinearModel m;
  m.kind = NodeLinearModel::Kind::kTaskImpedance;
  m.damping = gains_.damping;
  m.stiffness = gains_.stiffness;
  m.posture_stiffness = gains_.posture_stiffness;
  m.posture_damping = gains_.posture_damping;
  m.orientation_stiffness = gains_.orientation_stiffness;
  m.orientation_damping = gains_.orientation_damping;
  return m;
}

std::vector<InputDecl> Impedance::inputs() const {
  if (!gain_inputs_) return {};
  return gain_input_decls(kInputs, axes_);
}

void Impedance::read_input(int index, std::span<const double> state, std::span<double> out) const {
  read_gain(state.subspan(block_offset(), GainBlock::size(axes_)), axes_, kInputs[index], out);
}

void Impedance::write_input(int index, std::span<const double> values, NodeMotion&, std::span<double> state) const {
  GainBlock gains(state.subspan(block_offset(), GainBlock::size(axes_)), axes_);
  if (!gains.write(kInputs[index], values)) return;
  double* k = state.data() + matrices_offset();
  double* d = k + axes_ * axes_;
  for (int i = 0; i < axes_; ++i) {  // diagonal: the off-diagonal entries stay 0
    k[i * axes_ + i] = gains.stiffness(i);
    d[i * axes_ + i] = gains.damping(i);
  }
}

double Impedance::rejected_writes(std::span<const double> state) const {
  return rejected_gain_writes(state.subspan(block_offset(), GainBlock::size(axes_)), axes_);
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
  t.params.push_back(with_default(
      non_negative(number_param(
          "orientation_stiffness", "N*m/rad",
          "holds the tool orientation at reset, or the orientation of a trajectory that turns the tool (spatial arms; 0 = off)")),
      0.0));
  t.params.push_back(with_default(
      non_negative(number_param("orientation_damping", "N*m*s/rad", "angular damping of the orientation hold")), 0.0));
  t.params.push_back(
      with_default(bool_param("acceleration_feedforward",
                              "adds Lambda x_ref'' with the robot's task-space inertia (the robot must offer it)"),
                   false));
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
    gains.mass = ctx.params.matrix("mass");
    gains.damping_ratio = damping_ratio_of(ctx.params, ctx.axes());
    gains.acceleration_feedforward = ctx.params.boolean("acceleration_feedforward");
    return std::make_unique<Impedance>(std::move(gains));
  };
  return t;
}

}  // namespace mvdc
