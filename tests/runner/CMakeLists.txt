mvdc_add_test(runner_tests SOURCES scenario_test.cc run_test.cc sweep_test.cc cli_test.cc checks_test.cc trace_sink_test.cc LIBS mvdc_runner)
target_compile_definitions(runner_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(runner_tests mvdc)
