# mvdc design: the spec reader (keys, grid values, every bad input located in the spec).
mvdc_add_test(design_spec_tests SOURCES design_spec_test.cc LIBS mvdc_design)
