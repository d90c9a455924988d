# The scenario model: the file's keys and readers, cases and overrides, the robot types (robots/)
# and object shapes (shapes/) as tables, the checks, and the expect: claims. The keys' declarations
# and whether a file is a scenario need no simulator (mvdc_runner_base); the rest is mvdc_runner's.
target_sources(mvdc_runner_base PRIVATE
  scenario_keys.cc
  scenario_root.cc
)
if(NOT MVDC_SIMULATOR)
  return()
endif()
# every robot type and shape of its folder (each one file, registered in robots/robot_list.h and
# shapes/shape_geometry.h)
file(GLOB _mvdc_robot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robots/*.cc)
file(GLOB _mvdc_shape_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*.cc)
target_sources(mvdc_runner PRIVATE
  expectations.cc
  robot_spec.cc
  scenario.cc
  scenario_checks.cc
  scenario_events.cc
  scenario_objects.cc
  scenario_sensors.cc
  source_points.cc
  ${_mvdc_robot_sources}
  ${_mvdc_shape_sources}
)
