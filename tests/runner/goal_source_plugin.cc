// Test plugin for the input events (input_events_test.cc): `goal_source`, a source whose input
// `goal` ([position..., duration s]) is applied at once only, like a trajectory's goal. It moves
// to the goal's position at once.
#include <algorithm>

#include "framework/plugin_api.h"

namespace {

class GoalSource final : public mvdc::Node {
 public:
  explicit GoalSource(int axes) : axes_(axes) {}
  std::size_t state_size() const override { return static_cast<std::size_t>(axes_ + 1); }
  void reset(const mvdc::ResetContext& context, mvdc::NodeMotion& self, std::span<double> state) const override {
    std::fill(state.begin(), state.end(), 0.0);
    self.x = context.tool_position;
    self.dx.setZero();
    self.ddx.setZero();
  }
  std::vector<mvdc::InputDecl> inputs() const override {
    return {mvdc::InputDecl{"goal", axes_ + 1, "", "[position..., duration s]", false}};
  }
  void read_input(int, std::span<const double> state, std::span<double> out) const override {
    std::copy(state.begin(), state.end(), out.begin());
  }
  void write_input(int, std::span<const double> values, mvdc::NodeMotion& self,
                   std::span<double> state) const override {
    std::copy(values.begin(), values.end(), state.begin());
    for (int a = 0; a < axes_; ++a) self.x[a] = values[static_cast<std::size_t>(a)];
  }

 private:
  int axes_;
};

}  // namespace

MVDC_PLUGIN_ABI_EXPORT

MVDC_PLUGIN_REGISTER(mvdc::Registry& registry) {
  mvdc::NodeType t;
  t.name = "goal_source";
  t.summary = "a source with an input applied at once only (test plugin)";
  t.role = mvdc::NodeRole::kSource;
  t.make = [](const mvdc::BuildContext& ctx) -> std::unique_ptr<mvdc::Node> {
    return std::make_unique<GoalSource>(ctx.axes());
  };
  registry.add_node_type(std::move(t));
}
