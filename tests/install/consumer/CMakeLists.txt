# An outside project using an installed mvdc: find_package(mvdc) and link mvdc::builtins (the
# built-in types, with mvdc::core).
cmake_minimum_required(VERSION 3.25)
project(mvdc_consumer LANGUAGES CXX)

find_package(mvdc 0.1 REQUIRED)

add_executable(mvdc_consumer consumer.cc)
target_link_libraries(mvdc_consumer PRIVATE mvdc::builtins)

# Its graph-configuration test: `ctest` runs the installed `mvdc test` on press.yaml through the
# exported function (when the installed mvdc has its command line tool).
if(TARGET mvdc::mvdc)
  enable_testing()
  mvdc_add_scenario_test(consumer_press press.yaml)
endif()
