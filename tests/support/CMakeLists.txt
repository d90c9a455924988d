# Helpers shared by the tests: controller_fixtures.h, metrics.h and scenario_run.h (headers), and the one counting
# allocator, an object library because its definitions must be the executable's own (link it into
# an executable of its own: it replaces operator new and malloc for the whole process).
add_library(mvdc_test_counting_allocator OBJECT counting_allocator.cc)
target_include_directories(mvdc_test_counting_allocator PUBLIC ${PROJECT_SOURCE_DIR})
mvdc_set_warnings(mvdc_test_counting_allocator)
