# Hostile inputs, faults inside the loop, safety limits, misbehaving plugins (docs/reliability.md).
add_library(mvdc_test_misbehaving_plugin MODULE misbehaving_plugin.cc)
target_link_libraries(mvdc_test_misbehaving_plugin PRIVATE mvdc_core)
set_target_properties(mvdc_test_misbehaving_plugin PROPERTIES PREFIX "lib")

mvdc_add_test(reliability_tests SOURCES faults_test.cc safety_limits_test.cc fault_injection_test.cc wrong_force_sign_test.cc
             contact_force_cap_test.cc contact_force_cap_sim_test.cc LIBS mvdc_runner
              ENVIRONMENT MVDC_TRUSTED_DIRS=${PROJECT_BINARY_DIR})  # its plugin: the build tree's
target_compile_definitions(reliability_tests PRIVATE MVDC_MISBEHAVING_PLUGIN="$<TARGET_FILE:mvdc_test_misbehaving_plugin>")
add_dependencies(reliability_tests mvdc_test_misbehaving_plugin)

mvdc_add_test(interrupt_tests SOURCES interrupt_test.cc)
target_compile_definitions(interrupt_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(interrupt_tests mvdc)
