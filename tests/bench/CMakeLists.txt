# Benchmarks (Google Benchmark) and their assertions. Added by tests/CMakeLists.txt when
# MVDC_BUILD_BENCHMARKS. scripts/bench.sh builds them in Release and prints the table
# (docs/performance.md). CTest runs each benchmark once, briefly, to prove it works; only
# mvdc_bench_check asserts anything (zero allocations per step, bitwise-equal outputs).
find_package(benchmark REQUIRED)

# the counting allocator (tests/support) must be linked into each executable (it replaces operator new)
add_executable(mvdc_bench_check bench_check.cc)
target_link_libraries(mvdc_bench_check PRIVATE mvdc_builtins mvdc_test_counting_allocator)

add_executable(mvdc_bench_graph bench_graph.cc)
target_link_libraries(mvdc_bench_graph PRIVATE mvdc_builtins mvdc_test_counting_allocator benchmark::benchmark)

# Recorder::record's time per call with a normal and a stalled drain thread
add_executable(mvdc_bench_recorder bench_recorder.cc)
target_link_libraries(mvdc_bench_recorder PRIVATE mvdc_core benchmark::benchmark)

set(_mvdc_bench_targets mvdc_bench_check mvdc_bench_graph mvdc_bench_recorder)
if(MVDC_SIMULATOR)
  add_executable(mvdc_bench_sim bench_sim.cc)
  target_link_libraries(mvdc_bench_sim PRIVATE mvdc_runner mvdc_sim mvdc_builtins mvdc_test_counting_allocator benchmark::benchmark)
  list(APPEND _mvdc_bench_targets mvdc_bench_sim)
endif()

foreach(t IN LISTS _mvdc_bench_targets)
  target_compile_definitions(${t} PRIVATE MVDC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  target_include_directories(${t} PRIVATE ${PROJECT_SOURCE_DIR})
  mvdc_set_warnings(${t})
endforeach()

add_test(NAME bench_check COMMAND mvdc_bench_check)
# Google Benchmark 1.7.1: --benchmark_min_time is a plain number of seconds
add_test(NAME bench_graph_smoke COMMAND mvdc_bench_graph --benchmark_min_time=0.01)
if(MVDC_SIMULATOR)
  add_test(NAME bench_sim_smoke COMMAND mvdc_bench_sim --benchmark_min_time=0.01)
  set_tests_properties(bench_sim_smoke PROPERTIES TIMEOUT 300)
endif()
add_test(NAME bench_recorder_smoke COMMAND mvdc_bench_recorder --benchmark_min_time=0.05)
set_tests_properties(bench_graph_smoke bench_recorder_smoke PROPERTIES TIMEOUT 300)
