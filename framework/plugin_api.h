// The entry points a plugin shared library exports (docs/plugins.md).
//
//   #include "framework/plugin_api.h"
//   MVDC_PLUGIN_ABI_EXPORT
//   extern "C" void mvdc_register_plugin(mvdc::Registry& registry) {
//     registry.add_virtual_force_type({...});
//   }
//
// The host refuses a plugin whose mvdc_plugin_abi_version() differs from its own kPluginAbiVersion:
// the C++ types crossing the boundary (Registry, ParamDecl, Eigen types) must have the same layout.
#pragma once

#include <cstdint>

#include "framework/registry.h"

namespace mvdc {

/// Bumped whenever a type crossing the plugin boundary changes layout or meaning.
inline constexpr std::uint32_t kPluginAbiVersion =
    5;  // 2: linear_model, regulation; 3: run-time inputs, RobotState::task_inertia;
        // 4: SensorSignals::wrench, joint position commands (ControlOutput, Node); 5: Node::waypoints

}  // namespace mvdc

/// Exports `mvdc_plugin_abi_version()`, returning the version the plugin was compiled against.
#define MVDC_PLUGIN_ABI_EXPORT                                                                \
  extern "C" __attribute__((visibility("default"))) std::uint32_t mvdc_plugin_abi_version() { \
    return ::mvdc::kPluginAbiVersion;                                                         \
  }

/// Name of the registration entry point: extern "C" void mvdc_register_plugin(mvdc::Registry&).
#define MVDC_PLUGIN_REGISTER extern "C" __attribute__((visibility("default"))) void mvdc_register_plugin
