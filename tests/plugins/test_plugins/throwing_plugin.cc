// Test plugin: its registration throws.
#include <stdexcept>

#include "framework/plugin_api.h"

MVDC_PLUGIN_ABI_EXPORT

MVDC_PLUGIN_REGISTER(mvdc::Registry&) { throw std::runtime_error("the test plugin refuses to register"); }
