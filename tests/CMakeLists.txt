find_package(GTest REQUIRED)
include(GoogleTest)

# mvdc_add_test(name SOURCES ... [LIBS ...]): one GoogleTest executable, discovered by CTest.
function(mvdc_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MVDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MVDC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  mvdc_set_warnings(${name})
  gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
endfunction()

add_subdirectory(framework)
add_subdirectory(layers)
add_subdirectory(virtual_forces)
if(MVDC_BUILD_SIM)
  add_subdirectory(sim)
endif()
