# mvdc_expect: `mvdc test` — a scenario's expectations checked against its runs and analysis,
# with a PASS/FAIL line each and JUnit XML (docs/testing.md).
add_library(mvdc_expect STATIC
  case_check.cc
  junit_report.cc
  test_command.cc
)
target_link_libraries(mvdc_expect PUBLIC mvdc_analysis mvdc_runner mvdc_core)
target_include_directories(mvdc_expect PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(mvdc_expect PRIVATE Threads::Threads)
mvdc_set_warnings(mvdc_expect)
