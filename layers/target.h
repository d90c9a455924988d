// `target`: a point X0 in task space, the root of a chain of virtual objects. Its position is the
// run-time input `position` (Controller::set_input, scenario `set:` events): the node keeps its
// current value in its state, so reset() returns it to the YAML value. Between values it is at rest
// (x' = x'' = 0); a ramped value moves it one small step per period.
#pragma once

#include "framework/direct_kernels.h"
#include "framework/registry.h"

namespace mvdc {

class Target final : public Node, public DirectNode {
 public:
  explicit Target(AxisVector position) : position_(std::move(position)) {}
  std::size_t state_size() const override { return static_cast<std::size_t>(position_.size()); }
  void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const override;
  std::optional<NodeLinearModel> linear_model() const override;
  std::vector<InputDecl> inputs() const override;
  void read_input(int index, std::span<const double> state, std::span<double> out) const override;
  void write_input(int index, std::span<const double> values, NodeMotion& self, std::span<double> state) const override;
  /// advance() does nothing: the position changes only through the input.
  bool fixed() const override { return true; }

 private:
  AxisVector position_;  ///< m, node axes: the YAML value (the current one is the state)
};

NodeType target_type();

}  // namespace mvdc
