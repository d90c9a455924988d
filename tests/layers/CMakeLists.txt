# Built-in node types (layers/): closed-form virtual dynamics, impedance, target, trajectory.
mvdc_add_test(layers_tests SOURCES virtual_dynamics_test.cc impedance_test.cc retune_test.cc trajectory_test.cc
              trajectory_orientation_test.cc
              joint_position_command_test.cc LIBS mvdc_builtins)
# In real time (allocation counts): their own executables, because the counting allocator replaces the global
# allocation functions.
mvdc_add_test(layers_retune_realtime_tests SOURCES retune_realtime_test.cc LIBS mvdc_builtins mvdc_test_counting_allocator)
mvdc_add_test(layers_realtime_tests SOURCES trajectory_realtime_test.cc LIBS mvdc_builtins mvdc_test_counting_allocator)
mvdc_add_test(layers_position_realtime_tests SOURCES joint_position_command_realtime_test.cc LIBS mvdc_builtins
              mvdc_test_counting_allocator)
