mvdc_add_test(framework_tests SOURCES config_node_test.cc LIBS mvdc_core)
