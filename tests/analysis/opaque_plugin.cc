// Test plugin for the analysis: registers `opaque_force`, a force the analysis cannot see into
// (F = gain * sensed force, but the analysis only knows built-in types).
#include "framework/plugin_api.h"

namespace {

class OpaqueForce final : public mvdc::VirtualForce {
 public:
  explicit OpaqueForce(double gain) : gain_(gain) {}

 protected:
  void do_compute(const mvdc::ForceContext& context, std::span<double>, mvdc::AxisVector& force) const override {
    force = gain_ * context.sensed_force;
  }

 private:
  double gain_;
};

}  // namespace

MVDC_PLUGIN_ABI_EXPORT

MVDC_PLUGIN_REGISTER(mvdc::Registry& registry) {
  mvdc::VirtualForceType t;
  t.name = "opaque_force";
  t.summary = "gain times the sensed force (analysis test plugin)";
  t.params = {mvdc::with_default(mvdc::number_param("gain", "", "gain"), 1.0)};
  t.make = [](const mvdc::BuildContext& ctx) -> std::unique_ptr<mvdc::VirtualForce> {
    return std::make_unique<OpaqueForce>(ctx.params.number("gain"));
  };
  registry.add_virtual_force_type(std::move(t));
}
