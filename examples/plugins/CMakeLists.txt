# Example mvdc plugin, built on its own against an installed mvdc (or a build tree):
#
#   cmake -S examples/plugins -B build/examples/plugins -DCMAKE_PREFIX_PATH=/path/to/mvdc/prefix
#   cmake --build build/examples/plugins
#
# (Release unless -DCMAKE_BUILD_TYPE says otherwise.)
# gives build/examples/plugins/deadband_external_force.so, which
# examples/plugins/deadband_admittance.yaml loads through `plugins:`. The main build also builds it
# (tests/plugins), at the same place, when the tests are on.
cmake_minimum_required(VERSION 3.25)
project(mvdc_example_plugin LANGUAGES CXX)

# Without a build type CMake passes no optimization flag at all (-O0), and a plugin's force runs
# in every 1 kHz step: built on its own, default to Release. Inside the main build its type wins.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type (default Release)" FORCE)
endif()

if(NOT TARGET mvdc::core)
  find_package(mvdc 0.1 REQUIRED)
endif()

# MODULE: a library to dlopen, never to link against.
add_library(deadband_external_force MODULE deadband_external_force.cc)
target_link_libraries(deadband_external_force PRIVATE mvdc::core)
target_compile_features(deadband_external_force PRIVATE cxx_std_20)
# Only the two entry points need to be visible (the macros mark them); the file name carries no
# "lib" prefix.
set_target_properties(deadband_external_force PROPERTIES
  PREFIX ""
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
