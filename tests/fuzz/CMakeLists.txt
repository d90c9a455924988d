# Fuzzing (docs/reliability.md, "Fuzzing and sanitizers"). Always: the fuzz targets as a library
# and the regression test that replays every committed reproducer in regressions/. With
# MVDC_FUZZ=ON and clang only: the libFuzzer harnesses (scripts/fuzz.sh configures the whole tree
# with -fsanitize=fuzzer-no-link,address,undefined so that the libraries are instrumented too).
add_library(mvdc_fuzz_targets STATIC targets.cc)
target_link_libraries(mvdc_fuzz_targets PUBLIC mvdc_builtins)
target_include_directories(mvdc_fuzz_targets PUBLIC ${PROJECT_SOURCE_DIR})
if(MVDC_SIMULATOR)
  target_link_libraries(mvdc_fuzz_targets PUBLIC mvdc_runner)
  target_compile_definitions(mvdc_fuzz_targets PUBLIC MVDC_FUZZ_WITH_SIM)
endif()
mvdc_set_warnings(mvdc_fuzz_targets)

mvdc_add_test(fuzz_regression_tests SOURCES regression_test.cc LIBS mvdc_fuzz_targets)
target_compile_definitions(fuzz_regression_tests PRIVATE
                           MVDC_FUZZ_REGRESSIONS="${CMAKE_CURRENT_SOURCE_DIR}/regressions")

if(MVDC_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(WARNING "MVDC_FUZZ needs clang (libFuzzer); the fuzz harnesses are not built with ${CMAKE_CXX_COMPILER_ID}")
  else()
    set(_mvdc_fuzzers graph)
    if(MVDC_SIMULATOR)
      list(APPEND _mvdc_fuzzers scenario arguments)
    endif()
    foreach(name IN LISTS _mvdc_fuzzers)
      add_executable(mvdc_fuzz_${name} fuzz_${name}.cc)
      target_link_libraries(mvdc_fuzz_${name} PRIVATE mvdc_fuzz_targets)
      target_compile_definitions(mvdc_fuzz_${name} PRIVATE MVDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
      target_compile_options(mvdc_fuzz_${name} PRIVATE -fsanitize=fuzzer)
      target_link_options(mvdc_fuzz_${name} PRIVATE -fsanitize=fuzzer)
      mvdc_set_warnings(mvdc_fuzz_${name})
    endforeach()
    add_custom_target(mvdc_fuzzers)
    foreach(name IN LISTS _mvdc_fuzzers)
      add_dependencies(mvdc_fuzzers mvdc_fuzz_${name})
    endforeach()
  endif()
endif()
