// Test plugin: needs a symbol nothing defines, so dlopen(RTLD_NOW) fails.
#include "framework/plugin_api.h"

extern "C" void mvdc_test_symbol_nobody_defines();

MVDC_PLUGIN_ABI_EXPORT

MVDC_PLUGIN_REGISTER(mvdc::Registry&) { mvdc_test_symbol_nobody_defines(); }
