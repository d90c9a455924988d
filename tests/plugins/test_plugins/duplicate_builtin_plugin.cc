// Test plugin: registers a virtual force type under a built-in's name, `proximity`.
#include "framework/plugin_api.h"

MVDC_PLUGIN_ABI_EXPORT

MVDC_PLUGIN_REGISTER(mvdc::Registry& registry) {
  mvdc::VirtualForceType t;
  t.name = "proximity";
  t.summary = "clashes with the built-in (test plugin)";
  t.make = [](const mvdc::BuildContext&) -> std::unique_ptr<mvdc::VirtualForce> { return nullptr; };
  registry.add_virtual_force_type(std::move(t));
}
