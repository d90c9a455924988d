# mvdc test: expectations in scenarios, the command's lines, exit statuses and JUnit XML.
mvdc_add_test(expect_tests SOURCES expectations_test.cc test_command_test.cc LIBS mvdc_expect)
target_compile_definitions(expect_tests PRIVATE MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(expect_tests mvdc)

# The function downstream projects use (cmake/mvdcScenarioTest.cmake), on the fixture.
mvdc_add_scenario_test(expect_scenario_test_function scenarios/press.yaml CASES zeta_4)

# The paper's claims, written as expect: in graphs/paper/*.yaml, checked by the tool itself.
file(GLOB _mvdc_paper_scenarios RELATIVE ${PROJECT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/graphs/paper/*.yaml)
list(SORT _mvdc_paper_scenarios)
add_test(NAME paper_expectations
         COMMAND mvdc test ${_mvdc_paper_scenarios} --jobs 2 --junit ${CMAKE_CURRENT_BINARY_DIR}/paper_expectations.xml
         WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
set_tests_properties(paper_expectations PROPERTIES TIMEOUT 900)
