#include "layers/target.h"

#include <algorithm>

namespace mvdc {

// state: the current position, m, node axes

void Target::reset(const ResetContext&, NodeMotion& self, std::span<double> state) const {
  std::copy(position_.data(), position_.data() + position_.size(), state.begin());
  self.x = position_;
  self.dx.setZero();
  self.ddx.setZero();
}

std::optional<NodeLinearModel> Target::linear_model() const {
  NodeLinearModel m;
  m.kind = NodeLinearModel::Kind::kFixedPoint;
  m.position = position_;
  return m;
}

std::vector<InputDecl> Target::inputs() const {
  return {InputDecl{"position", static_cast<int>(position_.size()), "m", "the target position X0, node axes", true}};
}

void Target::read_input(int, std::span<const double> state, std::span<double> out) const {
  std::copy(state.begin(), state.begin() + static_cast<std::ptrdiff_t>(out.size()), out.begin());
}

void Target::write_input(int, std::span<const double> values, NodeMotion& self, std::span<double> state) const {
  std::copy(values.begin(), values.end(), state.begin());
  for (std::size_t a = 0; a < values.size(); ++a) self.x[static_cast<Eigen::Index>(a)] = values[a];
}

NodeType target_type() {
  NodeType t;
  t.name = "target";
  t.summary = "a point X0 in task space (the paper's target position); run-time input `position`";
  t.params = {required(axis_vector_param("position", "m", "the target position X0"))};
  t.role = NodeRole::kSource;
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<Node> {
    return std::make_unique<Target>(ctx.params.vector("position"));
  };
  return t;
}

}  // namespace mvdc
