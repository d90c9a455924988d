mvdc_add_test(runner_tests SOURCES scenario_test.cc declarations_test.cc run_test.cc sweep_test.cc cli_test.cc checks_test.cc trace_sink_test.cc plot_script_test.cc metrics_test.cc motion_metrics_test.cc closed_loop_test.cc ordered_jobs_test.cc study_engine_test.cc study_grid_test.cc LIBS mvdc_runner mvdc_design)
target_compile_definitions(runner_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(runner_tests mvdc)

# Studies beyond one machine: Monte Carlo draws, pass rates, shard metadata and mvdc merge (docs/cluster.md).
mvdc_add_test(study_tests SOURCES distribution_test.cc merge_test.cc study_cli_test.cc LIBS mvdc_design)
target_compile_definitions(study_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(study_tests mvdc)

# The sensors in the closed loop: proximity through contact, the force sample's timing (issue 18).
mvdc_add_test(runner_sensing_test SOURCES sensing_run_test.cc LIBS mvdc_runner mvdc_analysis)

# Environment objects of a scenario: every shape's keys, box orientations, friction defaults (issue 13).
mvdc_add_test(runner_objects_test SOURCES objects_test.cc LIBS mvdc_runner)

# graphs/tasks/retune.yaml: the ramped retune against the instant one (issue 12).
mvdc_add_test(runner_retune_test SOURCES retune_scenario_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(tasks_retune_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/retune.yaml)

# graphs/tasks/approach_press_wipe_lift.yaml: phases ended by conditions, at three workpiece heights.
mvdc_add_scenario_test(tasks_approach_press_wipe_lift_scenario
  ${PROJECT_SOURCE_DIR}/graphs/tasks/approach_press_wipe_lift.yaml)

# A target beyond the planar arm's reach: the command the arm does not deliver faults (issue 30).
mvdc_add_test(runner_undelivered_command_test SOURCES undelivered_command_run_test.cc LIBS mvdc_runner)

# A trajectory through the planar arm's stretched-out pose, with and without safety.min_manipulability.
mvdc_add_test(runner_singular_pose_test SOURCES singular_pose_run_test.cc LIBS mvdc_runner)

# Scenario set: events handing values to the graph's run-time inputs (issue 12).
add_library(mvdc_test_goal_source_plugin MODULE goal_source_plugin.cc)
target_link_libraries(mvdc_test_goal_source_plugin PRIVATE mvdc_core)
set_target_properties(mvdc_test_goal_source_plugin PROPERTIES PREFIX "" OUTPUT_NAME goal_source_plugin
                      CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
mvdc_set_warnings(mvdc_test_goal_source_plugin)
mvdc_add_test(runner_input_events_tests SOURCES input_events_test.cc LIBS mvdc_runner
              ENVIRONMENT MVDC_TRUSTED_DIRS=${PROJECT_BINARY_DIR})  # its plugin: the build tree's
target_compile_definitions(runner_input_events_tests PRIVATE
                           GOAL_SOURCE_PLUGIN_PATH="$<TARGET_FILE:mvdc_test_goal_source_plugin>")
add_dependencies(runner_input_events_tests mvdc_test_goal_source_plugin)

mvdc_add_test(cli_plugin_trust_tests SOURCES cli_plugin_trust_test.cc)
target_compile_definitions(cli_plugin_trust_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>"
                           EXAMPLE_PLUGIN_PATH="$<TARGET_FILE:deadband_external_force>"
                           NULL_FACTORY_PLUGIN_PATH="$<TARGET_FILE:mvdc_test_null_factory_plugin>")
add_dependencies(cli_plugin_trust_tests mvdc deadband_external_force mvdc_test_null_factory_plugin)

# Task frames with Bullet: graphs/tasks/inclined.yaml's claims, its task and world trace columns, the flat-plane twin.
mvdc_add_test(runner_inclined_test SOURCES inclined_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(runner_inclined_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/inclined.yaml)

# Moving references in the closed loop: task inertia of the simulated arms, tracking metrics,
# graphs/tasks/track_in_air.yaml (docs/tasks.md).
mvdc_add_test(runner_tracking_tests SOURCES tracking_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(runner_track_in_air_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/track_in_air.yaml)

# Contact tasks (issue 13, docs/tasks.md "Contact tasks"): graphs/tasks/wiping.yaml's three controllers
# against each other and closed forms, graphs/tasks/step_down.yaml's contact-loss rule over an edge.
mvdc_add_test(runner_wiping_test SOURCES wiping_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(runner_wiping_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/wiping.yaml)
mvdc_add_test(runner_step_down_test SOURCES step_down_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(runner_step_down_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/step_down.yaml)

# graphs/tasks/curved.yaml (issue 13): wiping over a cylinder's crest; the geometry of the contact
# and the arc reference against the straight one, and the scenario's expect: lines.
mvdc_add_test(runner_curved_test SOURCES curved_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(runner_curved_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/curved.yaml)

# mvdc replay (issue 14): a simulated run's trace replayed through its own graph reproduces its
# torques; every bad or truncated log of replay_logs/ is one located error (docs/replay.md).
# The declared metrics (runner/metric_schema.h) and docs/scenarios.md's metrics table generated from them.
mvdc_add_test(runner_metric_schema_tests SOURCES metric_schema_test.cc LIBS mvdc_runner)
# Regenerates that table: mvdc_print_metrics_table docs/scenarios.md > new && mv new docs/scenarios.md
add_executable(mvdc_print_metrics_table print_metrics_table.cc)
target_link_libraries(mvdc_print_metrics_table PRIVATE mvdc_runner)
target_compile_definitions(mvdc_print_metrics_table PRIVATE MVDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
mvdc_set_warnings(mvdc_print_metrics_table)
mvdc_add_test(runner_replay_tests SOURCES replay_test.cc replay_cli_test.cc LIBS mvdc_runner)
target_compile_definitions(runner_replay_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(runner_replay_tests mvdc)
# mvdc identify-tool (issue 32): the tool's mass, centre of mass and bias from the simulated wrist
# sensor at static orientations (docs/hardware.md, "Identifying the tool").
mvdc_add_test(runner_identify_tool_tests SOURCES identify_tool_test.cc LIBS mvdc_runner)
target_compile_definitions(runner_identify_tool_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(runner_identify_tool_tests mvdc)
# mvdc check-signs (issue 32): a push by hand replayed through graphs with the right sign, the
# wrong one and a turned sensor frame (docs/hardware.md, "Checking signs and frames").
mvdc_add_test(runner_check_signs_tests SOURCES check_signs_test.cc LIBS mvdc_runner)
target_compile_definitions(runner_check_signs_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(runner_check_signs_tests mvdc)
# graphs/paper/panda_wrist_sensor.yaml (issue 14): a wrist F/T sensor with a tool, bias, drift and
# noise; the conditioned case holds the true force, the raw one is off by the closed form.
mvdc_add_test(runner_wrist_sensor_test SOURCES wrist_sensor_scenario_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(runner_wrist_sensor_scenario ${PROJECT_SOURCE_DIR}/graphs/paper/panda_wrist_sensor.yaml)
# graphs/tasks/position_interface.yaml (issue 14): the MVDFC chain on a position-servoed arm.
mvdc_add_test(runner_position_interface_test SOURCES position_interface_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(runner_position_interface_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/position_interface.yaml)
mvdc_add_scenario_test(runner_panda_position_interface_scenario
                       ${PROJECT_SOURCE_DIR}/graphs/tasks/panda_position_interface.yaml)

# mvdc view's page: the embedded data, the arm's points, the refusals (docs/viewer.md).
mvdc_add_test(runner_view_page_test SOURCES view_page_test.cc LIBS mvdc_runner)
target_compile_definitions(runner_view_page_test PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(runner_view_page_test mvdc)

# trace.csv's header stays plain for PlotJuggler and the viewer (docs/viewer.md).
mvdc_add_test(runner_trace_header_test SOURCES trace_header_test.cc LIBS mvdc_runner)

# The motion metrics against the commanded force: a profile or a set: ramp (issue 34).
mvdc_add_test(runner_commanded_force_metrics_test SOURCES commanded_force_metrics_test.cc LIBS mvdc_runner)

# mvdc rt-check (tools/rt_check.h): a 2 s run of graphs/mvdfc.yaml, its JSON sane and no page
# fault after the warm-up, and its bad input. Timing and mlockall: left out of the sanitizer stage.
find_program(MVDC_PYTHON3 python3)
if(MVDC_PYTHON3)
  add_test(NAME rt_check_smoke COMMAND ${MVDC_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/rt_check_smoke.py $<TARGET_FILE:mvdc>
                                       ${PROJECT_SOURCE_DIR})
  set_tests_properties(rt_check_smoke PROPERTIES TIMEOUT 120)
endif()
