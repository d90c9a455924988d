# In-tree plugin loading: tiny MODULE plugins (one good, the others broken in one way each) and the
# example plugin, loaded through `plugins:` by plugin_tests.

# The example plugin (examples/plugins/), built in-tree at build/examples/plugins/, the path its
# example graph names.
add_subdirectory(${PROJECT_SOURCE_DIR}/examples/plugins ${PROJECT_BINARY_DIR}/examples/plugins)

set(_mvdc_test_plugins good_plugin no_register_plugin no_abi_plugin wrong_abi_plugin
    duplicate_builtin_plugin throwing_plugin undefined_symbol_plugin null_factory_plugin)
set(_mvdc_plugin_paths)
foreach(name IN LISTS _mvdc_test_plugins)
  add_library(mvdc_test_${name} MODULE test_plugins/${name}.cc)
  target_link_libraries(mvdc_test_${name} PRIVATE mvdc_core)
  set_target_properties(mvdc_test_${name} PROPERTIES
    PREFIX "" OUTPUT_NAME ${name}
    LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/test_plugins
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  mvdc_set_warnings(mvdc_test_${name})
  string(TOUPPER ${name} _upper)
  list(APPEND _mvdc_plugin_paths ${_upper}_PATH="$<TARGET_FILE:mvdc_test_${name}>")
endforeach()

# the build tree is trusted the documented way (docs/plugins.md, "Trust"); plugin_trust_test.cc
# passes its own policies
mvdc_add_test(plugin_tests SOURCES plugin_loading_test.cc plugin_trust_test.cc LIBS mvdc_builtins
              ENVIRONMENT MVDC_TRUSTED_DIRS=${PROJECT_BINARY_DIR})
target_compile_definitions(plugin_tests PRIVATE ${_mvdc_plugin_paths}
                           EXAMPLE_PLUGIN_PATH="$<TARGET_FILE:deadband_external_force>")
foreach(name IN LISTS _mvdc_test_plugins)
  add_dependencies(plugin_tests mvdc_test_${name})
endforeach()
add_dependencies(plugin_tests deadband_external_force)
