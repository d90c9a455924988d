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
target_sources(mvdc_runner PRIVATE
  expectations.cc
  robot_spec.cc
  robots/planar_2link.cc
  robots/robot_types.cc
  robots/urdf.cc
  scenario.cc
  scenario_checks.cc
  scenario_events.cc
  scenario_objects.cc
  scenario_sensors.cc
  shapes/box.cc
  shapes/cylinder.cc
  shapes/plane.cc
  shapes/shape_types.cc
  shapes/sphere.cc
)
