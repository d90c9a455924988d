mvdc_add_test(runner_tests SOURCES scenario_test.cc declarations_test.cc run_test.cc sweep_test.cc cli_test.cc checks_test.cc trace_sink_test.cc plot_script_test.cc metrics_test.cc closed_loop_test.cc LIBS mvdc_runner)
target_compile_definitions(runner_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(runner_tests mvdc)

# Studies beyond one machine: Monte Carlo draws, pass rates, shard metadata and mvdc merge (docs/cluster.md).
mvdc_add_test(study_tests SOURCES distribution_test.cc merge_test.cc study_cli_test.cc LIBS mvdc_analysis)
target_compile_definitions(study_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(study_tests mvdc)

# The sensors in the closed loop: proximity through contact, the force sample's timing (issue 18).
mvdc_add_test(runner_sensing_test SOURCES sensing_run_test.cc LIBS mvdc_runner mvdc_analysis)

# Scenario set: events handing values to the graph's run-time inputs (issue 12).
mvdc_add_test(runner_input_events_tests SOURCES input_events_test.cc LIBS mvdc_runner)
