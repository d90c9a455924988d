# Built-in node types (layers/): closed-form virtual dynamics, impedance, target.
mvdc_add_test(layers_tests SOURCES virtual_dynamics_test.cc impedance_test.cc LIBS mvdc_builtins)
