// Node types for the run-time input tests (inputs_test.cc, inputs_realtime_test.cc): a source with
// an input that cannot be ramped, a command node without inputs, and a registry of only these and
// `target`, so that the graph's input list is known exactly.
#pragma once

#include <algorithm>
#include <stdexcept>

#include "framework/registry.h"
#include "layers/target.h"

namespace mvdc::test {

// `goal`: [position..., duration], applied at once only (like a trajectory's goal); a negative
// duration makes write_input throw (a plugin's error).
class GoalSource final : public Node {
 public:
  explicit GoalSource(int axes) : axes_(axes) {}
  std::size_t state_size() const override { return static_cast<std::size_t>(axes_ + 1); }
  void reset(const ResetContext& context, NodeMotion& self, std::span<double> state) const override {
    std::fill(state.begin(), state.end(), 0.0);
    self.x = context.tool_position;
    self.dx.setZero();
    self.ddx.setZero();
  }
  std::vector<InputDecl> inputs() const override {
    return {InputDecl{"goal", axes_ + 1, "", "[position..., duration s]", false}};
  }
  void read_input(int, std::span<const double> state, std::span<double> out) const override {
    std::copy(state.begin(), state.end(), out.begin());
  }
  void write_input(int, std::span<const double> values, NodeMotion& self, std::span<double> state) const override {
    if (values[static_cast<std::size_t>(axes_)] < 0.0) throw std::runtime_error("negative duration");
    std::copy(values.begin(), values.end(), state.begin());
    for (int a = 0; a < axes_; ++a) self.x[a] = values[static_cast<std::size_t>(a)];
  }

 private:
  int axes_;
};

class ZeroCommand final : public Node {
 public:
  void reset(const ResetContext&, NodeMotion& self, std::span<double>) const override { self.x.setZero(); }
};

inline Registry input_test_registry() {
  Registry r;
  r.add_node_type(target_type());
  NodeType goal;
  goal.name = "goal_source";
  goal.summary = "test: a source with a non-rampable input";
  goal.role = NodeRole::kSource;
  goal.make = [](const BuildContext& ctx) -> std::unique_ptr<Node> { return std::make_unique<GoalSource>(ctx.axes()); };
  r.add_node_type(goal);
  NodeType command;
  command.name = "zero_command";
  command.summary = "test: a command node that commands nothing";
  command.role = NodeRole::kCommand;
  command.make = [](const BuildContext&) -> std::unique_ptr<Node> { return std::make_unique<ZeroCommand>(); };
  r.add_node_type(command);
  return r;
}

inline const char* kInputTestGraph = R"(
axes: [x, z]
control_period: 0.001
nodes:
  target:
    type: target
    position: [0.5, -0.505]
  follow_target:
    type: zero_command
    reference: target
  goal:
    type: goal_source
  follow_goal:
    type: zero_command
    reference: goal
)";

}  // namespace mvdc::test
