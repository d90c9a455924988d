# mvdc_runner_base: what the tools need without the simulator (MVDC_SIMULATOR=OFF): logs and their
# replay, the hardware checks from logs, trace files, rt-check, the scenario keys' reference and
# whether a file is a scenario. No Bullet.
add_library(mvdc_runner_base STATIC
  check_signs.cc
  csv_fields.cc
  identify_tool.cc
  plot.cc
  replay.cc
  replay_log.cc
  rt_check.cc
  rt_host.cc
  scenario_keys.cc
  scenario_root.cc
  static_poses.cc
  trace_writer.cc
)
target_link_libraries(mvdc_runner_base PUBLIC mvdc_builtins)
target_include_directories(mvdc_runner_base PUBLIC ${PROJECT_SOURCE_DIR})
mvdc_set_warnings(mvdc_runner_base)
if(NOT MVDC_SIMULATOR)
  return()
endif()

# every robot type and shape of its folder (each one file, registered in robots/robot_list.h and
# shapes/shape_geometry.h)
file(GLOB _mvdc_robot_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/robots/*.cc)
file(GLOB _mvdc_shape_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/shapes/*.cc)
# mvdc_runner: scenario files, the closed loop of graph + simulation, traces, metrics, plots, sweeps.
add_library(mvdc_runner STATIC
  closed_loop.cc
  expectations.cc
  distribution.cc
  merge.cc
  ordered_jobs.cc
  metric_schema.cc
  metrics.cc
  pass_rate.cc
  plot_queue.cc
  robot_spec.cc
  run_outputs.cc
  runner.cc
  scenario.cc
  scenario_checks.cc
  scenario_events.cc
  scenario_objects.cc
  scenario_sensors.cc
  shard_file.cc
  sweep.cc
  view_page.cc
  ${_mvdc_robot_sources}
  ${_mvdc_shape_sources}
)
target_link_libraries(mvdc_runner PUBLIC mvdc_runner_base mvdc_sim mvdc_builtins mvdc_studies)
target_include_directories(mvdc_runner PUBLIC ${PROJECT_SOURCE_DIR})
mvdc_set_warnings(mvdc_runner)
# only this file knows where the build put the viewer bundle (the other files' flags stay as they are)
set_source_files_properties(view_page.cc PROPERTIES COMPILE_DEFINITIONS "MVDC_VIEWER_DIR=\"${MVDC_VIEWER_DIR}\"")
