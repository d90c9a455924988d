# Install test: `cmake --install` into a temporary prefix, then an outside consumer program
# (consumer/) and the example plugin (examples/plugins/) are configured and built against that
# prefix only, and run (run_install_test.sh; one unique temporary directory, removed afterwards).
set(_mvdc_install_test_type "${CMAKE_BUILD_TYPE}")
if(NOT _mvdc_install_test_type)
  set(_mvdc_install_test_type RelWithDebInfo)
endif()
add_test(NAME install_consumer_and_plugin
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/run_install_test.sh
                 ${PROJECT_BINARY_DIR} ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND} ${CMAKE_CXX_COMPILER}
                 ${_mvdc_install_test_type}
                 "$<$<TARGET_EXISTS:mvdc_python>:${Python3_EXECUTABLE}>" "${MVDC_PYTHON_INSTALL_DIR}")
set_tests_properties(install_consumer_and_plugin PROPERTIES TIMEOUT 900 LABELS install)
