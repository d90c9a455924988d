find_package(GTest REQUIRED)
include(GoogleTest)

# mvdc_add_test(name SOURCES ... [LIBS ...] [ENVIRONMENT VAR=VALUE ...]): one GoogleTest
# executable, discovered by CTest; ENVIRONMENT is set for each of its tests.
function(mvdc_add_test name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;ENVIRONMENT" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_compile_definitions(${name} PRIVATE MVDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                             MVDC_BINARY_DIR="${PROJECT_BINARY_DIR}")
  mvdc_set_warnings(${name})
  if(ARG_ENVIRONMENT)
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60
                         PROPERTIES ENVIRONMENT "${ARG_ENVIRONMENT}")
  else()
    gtest_discover_tests(${name} WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} DISCOVERY_TIMEOUT 60)
  endif()
endfunction()

add_subdirectory(support)  # shared helpers: fixtures, metric(), the counting allocator
add_subdirectory(framework)
add_subdirectory(layers)
add_subdirectory(virtual_forces)
add_subdirectory(plugins)
if(MVDC_SIMULATOR)
  add_subdirectory(install)  # its consumer runs a scenario test (mvdc test)
endif()
if(MVDC_SIMULATOR)
  add_subdirectory(sim)
  add_subdirectory(analysis)
  add_subdirectory(panda)
  add_subdirectory(runner)
  add_subdirectory(reproduction)
  add_subdirectory(reliability)
  add_subdirectory(expect)
  add_subdirectory(design)
  add_subdirectory(cluster)
  add_subdirectory(viewer)  # mvdc view in headless Chromium
endif()
if(MVDC_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(TARGET mvdc_python)
  add_subdirectory(python)  # pytest, the notebook and the Python benchmark
endif()
add_subdirectory(fuzz)
add_subdirectory(docs)
add_subdirectory(scripts)
