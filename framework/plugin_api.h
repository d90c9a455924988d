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

#include "framework/plugin_abi_version.h"
#include "framework/registry.h"

/// Exports `mvdc_plugin_abi_version()`, returning the version the plugin was compiled against.
#define MVDC_PLUGIN_ABI_EXPORT                                                                \
  extern "C" __attribute__((visibility("default"))) std::uint32_t mvdc_plugin_abi_version() { \
    return ::mvdc::kPluginAbiVersion;                                                         \
  }

/// Name of the registration entry point: extern "C" void mvdc_register_plugin(mvdc::Registry&).
#define MVDC_PLUGIN_REGISTER extern "C" __attribute__((visibility("default"))) void mvdc_register_plugin
