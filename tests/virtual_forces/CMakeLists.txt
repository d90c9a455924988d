# Built-in virtual forces (virtual_forces/): delayed external force, force-error integral, proximity.
mvdc_add_test(virtual_forces_tests
  SOURCES delayed_external_force_test.cc force_error_integral_test.cc force_profile_test.cc linear_model_test.cc proximity_force_test.cc
  LIBS mvdc_builtins)
# Its own executable: the counting allocator replaces operator new for the whole binary.
mvdc_add_test(virtual_forces_profile_realtime_tests
  SOURCES force_profile_realtime_test.cc
  LIBS mvdc_builtins mvdc_test_counting_allocator)
# The force-profile task (graphs/tasks/force_profile.yaml): its expect: claims, 10 N -> 20 N -> 10 N.
if(MVDC_SIMULATOR)
  mvdc_add_scenario_test(virtual_forces_force_profile_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/force_profile.yaml)
endif()
