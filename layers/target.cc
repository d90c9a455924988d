#include "layers/target.h"

namespace mvdc {

void Target::reset(const ResetContext&, NodeMotion& self, std::span<double>) const {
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

NodeType target_type() {
  NodeType t;
  t.name = "target";
  t.summary = "a fixed point X0 in task space (the paper's target position)";
  t.role = NodeRole::kSource;
  t.params = {required(axis_vector_param("position", "m", "the target position X0"))};
  t.make = [](const BuildContext& ctx) -> std::unique_ptr<Node> {
    return std::make_unique<Target>(ctx.params.vector("position"));
  };
  return t;
}

}  // namespace mvdc
