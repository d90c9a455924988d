# An outside project using an installed mvdc: find_package(mvdc) and link mvdc::core.
cmake_minimum_required(VERSION 3.25)
project(mvdc_consumer LANGUAGES CXX)

find_package(mvdc 0.1 REQUIRED)

add_executable(mvdc_consumer consumer.cc)
target_link_libraries(mvdc_consumer PRIVATE mvdc::core)
