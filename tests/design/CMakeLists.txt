# mvdc design: the spec reader (keys, grid values, every bad input located in the spec).
mvdc_add_test(design_spec_tests SOURCES design_spec_test.cc LIBS mvdc_design)
# mvdc design: the study engine, its outputs, shards and merge (tests/design/design_study_test.cc).
mvdc_add_test(design_study_tests SOURCES design_study_test.cc LIBS mvdc_design)
target_compile_definitions(design_study_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(design_study_tests mvdc)
