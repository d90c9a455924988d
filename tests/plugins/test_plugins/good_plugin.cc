// Test plugin: registers `constant_force`, F = value (per axis, N). No state.
#include "framework/plugin_api.h"

namespace {

class ConstantForce final : public mvdc::VirtualForce {
 public:
  explicit ConstantForce(mvdc::AxisVector value) : value_(std::move(value)) {}

 protected:
  void do_compute(const mvdc::ForceContext&, std::span<double>, mvdc::AxisVector& force) const override {
    force = value_;
  }

 private:
  mvdc::AxisVector value_;
};

}  // namespace

MVDC_PLUGIN_ABI_EXPORT

MVDC_PLUGIN_REGISTER(mvdc::Registry& registry) {
  mvdc::VirtualForceType t;
  t.name = "constant_force";
  t.summary = "a constant force (test plugin)";
  t.params = {mvdc::required(mvdc::axis_vector_param("value", "N", "the force"))};
  t.make = [](const mvdc::BuildContext& ctx) -> std::unique_ptr<mvdc::VirtualForce> {
    return std::make_unique<ConstantForce>(ctx.params.vector("value"));
  };
  registry.add_virtual_force_type(std::move(t));
}
