# Framework: YAML reading, registry, reference doc, graph files and the bad-input corpus, Controller.
mvdc_add_test(framework_tests
  SOURCES config_node_test.cc expression_test.cc registry_test.cc reference_doc_test.cc graph_files_test.cc controller_test.cc
          tool_identification_test.cc
  LIBS mvdc_builtins)

# The size-specialised kernels of the step against the Eigen expressions they replace, bit for bit.
mvdc_add_test(framework_kernel_tests SOURCES axis_kernels_test.cc LIBS mvdc_builtins)

# A command the robot at rest does not deliver (kFaultCommandNotDelivered): the count, the latch, the reset.
mvdc_add_test(framework_undelivered_command_tests SOURCES undelivered_command_test.cc LIBS mvdc_builtins)

# Singular poses: the damped task inertia, the manipulability, kFaultSingularPose (safety.min_manipulability).
mvdc_add_test(framework_singularity_tests SOURCES singularity_test.cc LIBS mvdc_builtins)

# Task frames: reading, the rotation, the rotated-setup equivalence with a point-mass robot.
mvdc_add_test(framework_task_frame_tests SOURCES task_frame_test.cc LIBS mvdc_builtins)

# Real-time: its own executable, because the counting allocator replaces the global allocation functions.
mvdc_add_test(framework_realtime_tests SOURCES realtime_test.cc LIBS mvdc_builtins mvdc_test_counting_allocator)
mvdc_add_test(framework_task_frame_realtime_tests SOURCES task_frame_realtime_test.cc
  LIBS mvdc_builtins mvdc_test_counting_allocator)

# The declared log columns (framework/log_schema.h) and docs/scenarios.md's tables generated from them.
mvdc_add_test(framework_log_schema_tests SOURCES log_schema_test.cc LIBS mvdc_core)
# Regenerates those tables: mvdc_print_log_columns docs/scenarios.md > new && mv new docs/scenarios.md
add_executable(mvdc_print_log_columns print_log_columns.cc)
target_link_libraries(mvdc_print_log_columns PRIVATE mvdc_core)
mvdc_set_warnings(mvdc_print_log_columns)

# Prints the YAML reference without the simulator: mvdc_print_reference > docs/yaml-reference.md
add_executable(mvdc_print_reference print_reference.cc)
target_link_libraries(mvdc_print_reference PRIVATE mvdc_builtins)
mvdc_set_warnings(mvdc_print_reference)

# Phases (`phases:`): compiled conditions, entry values, debounce, timeouts, refusals.
mvdc_add_test(framework_phase_tests SOURCES phases_test.cc LIBS mvdc_builtins)

# Run-time inputs (Controller::set_input) and the command thread's InputChannel.
mvdc_add_test(framework_input_tests SOURCES inputs_test.cc input_channel_test.cc realtime_api_example_test.cc LIBS mvdc_builtins)
# ... and their allocations: its own executable (the counting allocator), suite Realtime.
mvdc_add_test(framework_input_realtime_tests SOURCES inputs_realtime_test.cc LIBS mvdc_builtins mvdc_test_counting_allocator)

# The Recorder and its drain thread (framework/recorder.h, recorder_drain.h) and LoopRow: about 7 s
# (a 6 s no-loss run at 10 kHz, a 1 s slowed drain).
mvdc_add_test(framework_recorder_tests SOURCES recorder_test.cc loop_row_test.cc LIBS mvdc_core)
# ... its allocations: its own executable (the counting allocator), suite Realtime.
mvdc_add_test(framework_recorder_realtime_tests SOURCES recorder_realtime_test.cc
  LIBS mvdc_builtins mvdc_test_counting_allocator)
# ... and its CSV against trace.csv's TraceWriter (runner/)
if(MVDC_SIMULATOR)
  mvdc_add_test(framework_recorder_trace_tests SOURCES recorder_trace_test.cc LIBS mvdc_runner)
endif()

# Wrist force/torque conditioning (`sensor:`): closed forms in the Controller; and its allocations
# (its own executable: the counting allocator).
mvdc_add_test(framework_wrench_conditioning_tests SOURCES wrench_conditioning_test.cc LIBS mvdc_builtins)
mvdc_add_test(framework_wrench_conditioning_realtime_tests SOURCES wrench_conditioning_realtime_test.cc
  LIBS mvdc_builtins mvdc_test_counting_allocator)

# The real-time loop harness (framework/rt_loop.h) and its latency histogram: about 1 s of loops.
mvdc_add_test(framework_rt_loop_tests SOURCES latency_histogram_test.cc rt_loop_test.cc LIBS mvdc_core)
# ... its allocations: its own executable (the counting allocator), suite Realtime.
mvdc_add_test(framework_rt_loop_realtime_tests SOURCES rt_loop_realtime_test.cc
  LIBS mvdc_builtins mvdc_test_counting_allocator)
