// `target`: a fixed point X0 in task space, the root of a chain of virtual objects.
#pragma once

#include "framework/registry.h"

namespace mvdc {

class Target final : public Node {
 public:
  explicit Target(AxisVector position) : position_(std::move(position)) {}
  void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const override;
  std::optional<NodeLinearModel> linear_model() const override;

 private:
  AxisVector position_;  ///< m, node axes
};

NodeType target_type();

}  // namespace mvdc
