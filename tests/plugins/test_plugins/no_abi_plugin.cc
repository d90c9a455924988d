// Test plugin: exports mvdc_register_plugin but no mvdc_plugin_abi_version.
#include "framework/plugin_api.h"

MVDC_PLUGIN_REGISTER(mvdc::Registry&) {}
