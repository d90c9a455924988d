# Built-in node types (layers/): closed-form virtual dynamics, impedance, target, trajectory.
mvdc_add_test(layers_tests SOURCES virtual_dynamics_test.cc impedance_test.cc trajectory_test.cc LIBS mvdc_builtins)
mvdc_add_test(layers_realtime_tests SOURCES trajectory_realtime_test.cc LIBS mvdc_builtins mvdc_test_counting_allocator)
