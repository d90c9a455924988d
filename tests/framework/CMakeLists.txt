# Framework: YAML reading, registry, reference doc, graph files and the bad-input corpus, Controller.
mvdc_add_test(framework_tests
  SOURCES config_node_test.cc expression_test.cc registry_test.cc reference_doc_test.cc graph_files_test.cc controller_test.cc
  LIBS mvdc_builtins)

# Real-time: its own executable, because the counting allocator replaces the global allocation functions.
mvdc_add_test(framework_realtime_tests SOURCES realtime_test.cc LIBS mvdc_builtins mvdc_test_counting_allocator)

# Prints the YAML reference without the simulator: mvdc_print_reference > docs/yaml-reference.md
add_executable(mvdc_print_reference print_reference.cc)
target_link_libraries(mvdc_print_reference PRIVATE mvdc_builtins)
mvdc_set_warnings(mvdc_print_reference)

# Run-time inputs (Controller::set_input) and the command thread's InputChannel.
mvdc_add_test(framework_input_tests SOURCES inputs_test.cc LIBS mvdc_builtins)
