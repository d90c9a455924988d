// Test plugin: reports a plugin ABI version 41 above the host's; its registration must never run.
#include <stdexcept>

#include "framework/plugin_api.h"

extern "C" __attribute__((visibility("default"))) std::uint32_t mvdc_plugin_abi_version() {
  return mvdc::kPluginAbiVersion + 41;
}

MVDC_PLUGIN_REGISTER(mvdc::Registry&) { throw std::logic_error("registration of a wrong-ABI plugin ran"); }
