#include "layers/joint_position_command.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <Eigen/Cholesky>

namespace mvdc {

namespace {

// A per-joint list against the robot's joint count (size 0: none; `broadcast`: 1 is all).
void check_joint_list(const JointVector& list, const SourceMark& mark, const std::string& path, int joints,
                      bool broadcast) {
  const auto n = static_cast<int>(list.size());
  if (n == 0 || n == joints || (broadcast && n == 1)) return;
  throw ConfigError({Diagnostic{mark, path,
                                fmt::format("{} values for a robot with {} joints (give one per joint{})", n, joints,
                                            broadcast ? ", or one for all" : "")}});
}

// `key`: a list of numbers, one per joint (or one number when `broadcast`); reports and returns
// nullopt on a wrong shape; an absent key is an empty vector.
std::optional<JointVector> read_joint_list(const BuildContext& ctx, const char* key, bool broadcast, bool positive) {
  JointVector out(0);
  const auto node = ctx.config.find(key);
  if (!node) return out;
  std::vector<ConfigNode> items;
  if (node->is_sequence()) {
    for (std::size_t i = 0; i < node->size(); ++i) items.push_back(node->at(i));
  } else if (broadcast) {
    items.push_back(*node);
  }
  if (items.empty() || static_cast<int>(items.size()) > kMaxJoints) {
    ctx.diagnostics.error(node->mark(), node->path(),
                          fmt::format("expected {}a list of 1 to {} numbers (one per joint), found {}",
                                      broadcast ? "a number or " : "", kMaxJoints, node->describe()));
    return std::nullopt;
  }
  out.resize(static_cast<Eigen::Index>(items.size()));
  for (std::size_t i = 0; i < items.size(); ++i) {
    auto v = positive ? read_positive(items[i], ctx.diagnostics) : read_number(items[i], ctx.diagnostics);
    if (!v) return std::nullopt;
    out[static_cast<Eigen::Index>(i)] = *v;
  }
  return out;
}

// An error at `key` of the node's mapping (at the mapping when it is absent).
void report(const BuildContext& ctx, const char* key, std::string message) {
  if (const auto node = ctx.config.find(key)) ctx.diagnostics.error(node->mark(), node->path(), std::move(message));
  else ctx.diagnostics.error(ctx.config.mark(), ctx.config.child_path(key), std::move(message));
}

}  // namespace

void JointPositionCommand::reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const {
  const RobotState& robot = context.robot;
  const int joints = static_cast<int>(robot.q.size());
  check_joint_list(params_.lower, params_.marks[0], params_.paths[0], joints, false);
  check_joint_list(params_.upper, params_.marks[1], params_.paths[1], joints, false);
  check_joint_list(params_.max_speed, params_.marks[2], params_.paths[2], joints, true);
  for (int j = 0; j < params_.lower.size(); ++j) {
    if (robot.q[j] < params_.lower[j] || robot.q[j] > params_.upper[j]) {
      throw std::invalid_argument(
          fmt::format("the joint_position_command node starts with joint {} at {:g}, outside its limits [{:g}, {:g}]",
                      j + 1, robot.q[j], params_.lower[j], params_.upper[j]));
    }
  }
  std::fill(state.begin(), state.end(), 0.0);
  std::copy(robot.q.data(), robot.q.data() + joints, state.begin());
  self.x = context.tool_position;
  self.dx.setZero();
  self.ddx.setZero();
}

unsigned JointPositionCommand::joint_command(const CommandContext& context, std::span<double> state,
                                             JointVector& position, JointVector& velocity) const {
  const RobotState& robot = context.robot;
  const TaskJacobian& jacobian = context.jacobian;
  const int joints = static_cast<int>(robot.q.size());
  const Eigen::Map<const JointVector> commanded(state.data(), joints);
  // where the command puts the tool (first order about the measured q), and the task velocity
  // that moves it onto the reference
  AxisVector x_c = context.tool_position;
  x_c.noalias() += jacobian * (commanded - robot.q);
  const AxisVector v = context.reference.dx + params_.gain.cwiseProduct(context.reference.x - x_c);
  // damped least squares: dq = J^T (J J^T + lambda^2 I)^-1 v
  AxisMatrix jjt;
  jjt.noalias() = jacobian * jacobian.transpose();
  jjt.diagonal().array() += params_.dls_damping * params_.dls_damping;
  const Eigen::LDLT<AxisMatrix> ldlt(jjt);
  const AxisVector y = ldlt.solve(v);
  velocity.noalias() = jacobian.transpose() * y;

  unsigned acted = kNodeLimitNone;
  if (params_.max_speed.size() > 0) {
    double scale = 1.0;
    for (int j = 0; j < joints; ++j) {
      const double limit = params_.max_speed[params_.max_speed.size() == 1 ? 0 : j];
      if (std::abs(velocity[j]) > limit) scale = std::min(scale, limit / std::abs(velocity[j]));
    }
    if (scale < 1.0) {
      velocity *= scale;
      acted |= kNodeLimitJointSpeed;
    }
  }
  position = commanded + context.dt * velocity;
  for (int j = 0; j < params_.lower.size(); ++j) {
    if (position[j] < params_.lower[j] || position[j] > params_.upper[j]) {
      position[j] = std::clamp(position[j], params_.lower[j], params_.upper[j]);
      velocity[j] = 0.0;
      acted |= kNodeLimitJointPosition;
    }
  }
  // a non-finite command is not kept: the controller reports it and holds the last one
  if (position.allFinite() && velocity.allFinite()) std::copy(position.data(), position.data() + joints, state.begin());
  return acted;
}

std::optional<NodeLinearModel> JointPositionCommand::linear_model() const {
  NodeLinearModel m;
  m.kind = NodeLinearModel::Kind::kJointPositionCommand;
  m.command_gain = params_.gain;
  m.dls_damping = params_.dls_damping;
  if (params_.lower.size() > 0 || params_.max_speed.size() > 0)
    m.notes.push_back("its joint position and speed limits are clamps, outside the linear model (assumed not acting)");
  return m;
}

NodeType joint_position_command_type() {
  NodeType t;
  t.name = "joint_position_command";
  t.summary =
      "the command for a position-servoed arm: joint position and velocity by damped-least-squares differential IK "
      "toward the reference, with joint position and speed limits";
  t.role = NodeRole::kCommand;
  t.params = {
      with_default(non_negative(axis_vector_param(
                       "gain", "1/s", "k: pulls the integrated command onto the reference (k * control_period < 1)")),
                   200.0),
      with_default(non_negative(number_param("dls_damping", "m",
                                             "lambda of the damped least squares J^T (J J^T + lambda^2 I)^-1")),
                   0.01),
      custom_param("joint_lower", "list (one per joint)", "rad",
                   "lower joint limits (m for a prismatic joint): the command is clamped there; with joint_upper"),
      custom_param("joint_upper", "list (one per joint)", "rad", "upper joint limits; with joint_lower"),
      custom_param("max_joint_speed", "number or list (one per joint)", "rad/s",
                   "the joint velocity command is scaled down (its direction kept) to stay within it"),
  };
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<Node> {
    JointPositionCommand::Params p;
    p.gain = ctx.params.vector("gain");
    p.dls_damping = ctx.params.number("dls_damping");
    const auto lower = read_joint_list(ctx, "joint_lower", false, false);
    const auto upper = read_joint_list(ctx, "joint_upper", false, false);
    const auto speed = read_joint_list(ctx, "max_joint_speed", true, true);
    if (!lower || !upper || !speed) return nullptr;
    p.lower = *lower;
    p.upper = *upper;
    p.max_speed = *speed;
    const char* keys[3] = {"joint_lower", "joint_upper", "max_joint_speed"};
    for (int k = 0; k < 3; ++k) {
      const auto node = ctx.config.find(keys[k]);
      p.marks[k] = node ? node->mark() : ctx.config.mark();
      p.paths[k] = ctx.config.child_path(keys[k]);
    }
    if (p.lower.size() != p.upper.size()) {
      const char* given = p.lower.size() > 0 ? "joint_lower" : "joint_upper";
      if (p.lower.size() == 0 || p.upper.size() == 0) {
        report(ctx, given, "give joint_lower and joint_upper together");
      } else {
        report(ctx, "joint_upper", fmt::format("{} values, joint_lower has {}", p.upper.size(), p.lower.size()));
      }
      return nullptr;
    }
    for (int j = 0; j < p.lower.size(); ++j) {
      if (!(p.lower[j] < p.upper[j])) {
        report(ctx, "joint_upper",
               fmt::format("joint {}: the upper limit {:g} is not above the lower limit {:g}", j + 1, p.upper[j],
                           p.lower[j]));
        return nullptr;
      }
    }
    return std::make_unique<JointPositionCommand>(std::move(p));
  };
  return t;
}

}  // namespace mvdc
