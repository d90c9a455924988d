// A plugin whose virtual forces misbehave on purpose: `throwing_force` throws from its 3rd
// compute on, `nan_force` returns NaN from its 3rd compute on.
#include <stdexcept>

#include "framework/plugin_api.h"

namespace {

class Misbehaving final : public mvdc::VirtualForce {
 public:
  explicit Misbehaving(bool throws) : throws_(throws) {}
  std::size_t state_size() const override { return 1; }  // calls so far

 protected:
  void do_compute(const mvdc::ForceContext&, std::span<double> state, mvdc::AxisVector& force) const override {
    if (++state[0] < 3) return;
    if (throws_) throw std::runtime_error("misbehaving plugin");
    force.setConstant(std::numeric_limits<double>::quiet_NaN());
  }

 private:
  bool throws_;
};

mvdc::VirtualForceType make(const char* name, bool throws) {
  mvdc::VirtualForceType t;
  t.name = name;
  t.summary = "misbehaves from its third call (tests only)";
  t.make = [throws](const mvdc::BuildContext&) -> std::unique_ptr<mvdc::VirtualForce> {
    return std::make_unique<Misbehaving>(throws);
  };
  return t;
}

}  // namespace

MVDC_PLUGIN_ABI_EXPORT
MVDC_PLUGIN_REGISTER(mvdc::Registry& registry) {
  registry.add_virtual_force_type(make("throwing_force", true));
  registry.add_virtual_force_type(make("nan_force", false));
}
