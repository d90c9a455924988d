# Built-in virtual forces (virtual_forces/): delayed external force, force-error integral, proximity.
mvdc_add_test(virtual_forces_tests
  SOURCES delayed_external_force_test.cc force_error_integral_test.cc linear_model_test.cc proximity_force_test.cc
  LIBS mvdc_builtins)
