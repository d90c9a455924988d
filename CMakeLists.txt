cmake_minimum_required(VERSION 3.25)
project(mvdc VERSION 0.1.0 DESCRIPTION "Force control with multiple virtual dynamics" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# Calls inside one of mvdc's shared libraries go straight to the function (no PLT stub, and the
# compiler may inline them): nothing interposes mvdc's own symbols (docs/performance.md).
add_compile_options($<$<COMPILE_LANG_AND_ID:CXX,GNU,Clang>:-fno-semantic-interposition>)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# OFF: no Bullet, no urdfdom; framework/, layers/, virtual_forces/ and the mvdc tool's graph
# commands (validate, graph, reference, replay, identify-tool, check-signs, rt-check) only.
option(MVDC_SIMULATOR "Build the Bullet simulator and what needs it (mvdc run, sweep, analyze, design, test, ...)" ON)
option(MVDC_BUILD_TESTS "Build the GoogleTest suite" ON)
option(MVDC_BUILD_BENCHMARKS "Build the Google Benchmark programs" ON)
option(MVDC_WERROR "Treat compiler warnings as errors" OFF)
option(MVDC_FUZZ "Build the libFuzzer harnesses (clang)" OFF)
option(MVDC_PYTHON "Build the Python module mvdc when pybind11 is found (without MVDC_SIMULATOR: its graph and controller part)" ON)

include(GNUInstallDirs)
include(cmake/warnings.cmake)

# framework/ depends on these three only (never on Bullet or sim/).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp 0.7 REQUIRED)
find_package(fmt 9 REQUIRED)

add_subdirectory(framework)       # defines mvdc_core (libmvdc.so)
add_subdirectory(layers)          # defines mvdc_builtins: the built-in node types and their registration
add_subdirectory(virtual_forces)  # adds the built-in virtual forces to mvdc_builtins
if(MVDC_SIMULATOR)
  add_subdirectory(sim)           # the plant: world, robots, environment, sensors (Bullet)
  add_subdirectory(viewer)        # the page of mvdc view, bundled by esbuild
endif()
# The outer wing, one folder per job; runner/ defines its two libraries, the others add to them.
add_subdirectory(runner)          # one run: the closed loop, traces, metrics, plots (OFF: traces, plots)
add_subdirectory(scenario)        # the scenario model: keys, cases, robot types, shapes, checks (OFF: keys)
add_subdirectory(studies)         # the study engine (executor, progress), sweeps, shards, merge
if(MVDC_SIMULATOR)
  add_subdirectory(analysis)      # linearized loop, delay margins, stability maps
  add_subdirectory(expect)        # mvdc test: scenario expectations checked against runs
endif()
add_subdirectory(design)          # mvdc design: parameter design from requirements (OFF: its keys only)
add_subdirectory(tools)           # logs, replay, hardware checks, rt-check; the mvdc command line tool (tools/cli)
if(MVDC_PYTHON)
  add_subdirectory(python)        # the Python module mvdc (pybind11)
endif()

include(cmake/mvdcScenarioTest.cmake)  # mvdc_add_scenario_test(), also exported (install.cmake)

if(MVDC_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

include(cmake/install.cmake)
