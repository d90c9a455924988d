// Test plugin: exports the ABI version but no mvdc_register_plugin.
#include "framework/plugin_api.h"

MVDC_PLUGIN_ABI_EXPORT
