// Test plugin: registers `null_force`, whose factory makes nothing and reports nothing (a plugin's
// defect the graph builder turns into a located error rather than a force silently left out).
#include "framework/plugin_api.h"

MVDC_PLUGIN_ABI_EXPORT

MVDC_PLUGIN_REGISTER(mvdc::Registry& registry) {
  mvdc::VirtualForceType t;
  t.name = "null_force";
  t.summary = "makes nothing (test plugin)";
  t.make = [](const mvdc::BuildContext&) -> std::unique_ptr<mvdc::VirtualForce> { return nullptr; };
  registry.add_virtual_force_type(std::move(t));
}
