# mvdc_add_scenario_test(NAME SCENARIO [CASES CASE...]): adds a ctest test NAME that runs
# `mvdc test SCENARIO [--case CASE]...`. It passes when every `expect:` condition of the selected
# cases holds (docs/testing.md); a failed expectation (exit 1) or a bad scenario (exit 2) fails it.
# SCENARIO is relative to the calling CMakeLists.txt's folder, which is also the working directory.
# Defined by find_package(mvdc) (the installed package) and in the mvdc build itself.
function(mvdc_add_scenario_test name scenario)
  cmake_parse_arguments(ARG "" "" "CASES" ${ARGN})
  if(ARG_UNPARSED_ARGUMENTS)
    message(FATAL_ERROR "mvdc_add_scenario_test(${name}): unexpected arguments '${ARG_UNPARSED_ARGUMENTS}'; "
                        "usage: mvdc_add_scenario_test(NAME SCENARIO [CASES CASE...])")
  endif()
  if(NOT TARGET mvdc::mvdc)
    message(FATAL_ERROR "mvdc_add_scenario_test(${name}): this mvdc has no command line tool")
  endif()
  if(DEFINED MVDC_SIMULATOR AND NOT MVDC_SIMULATOR)  # in the mvdc build itself
    message(FATAL_ERROR "mvdc_add_scenario_test(${name}): mvdc test needs the simulator "
                        "(this mvdc is built with MVDC_SIMULATOR=OFF)")
  endif()
  get_filename_component(path "${scenario}" ABSOLUTE BASE_DIR "${CMAKE_CURRENT_SOURCE_DIR}")
  if(NOT EXISTS "${path}")
    message(FATAL_ERROR "mvdc_add_scenario_test(${name}): no scenario file '${path}'")
  endif()
  set(case_args)
  foreach(c IN LISTS ARG_CASES)
    list(APPEND case_args --case "${c}")
  endforeach()
  add_test(NAME ${name} COMMAND $<TARGET_FILE:mvdc::mvdc> test "${path}" ${case_args}
           WORKING_DIRECTORY "${CMAKE_CURRENT_SOURCE_DIR}")
endfunction()
