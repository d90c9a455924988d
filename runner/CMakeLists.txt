# The outer wing's two libraries. Their sources live in the folders named for their jobs, each of
# which adds its files here (target_sources): runner/ (one run: the closed loop, traces, metrics,
# plots), scenario/ (the scenario model), studies/ (sweeps, shards, merge), tools/ (logs, replay,
# the hardware checks, rt-check).
#
# mvdc_runner_base: what the tools need without the simulator (MVDC_SIMULATOR=OFF): logs and their
# replay, the hardware checks from logs, trace files, rt-check, the scenario keys' reference and
# whether a file is a scenario. No Bullet.
add_library(mvdc_runner_base STATIC
  csv_fields.cc
  plot.cc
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
  metric_recorder.cc
  metric_schema.cc
  metrics.cc
  plot_queue.cc
  run_outputs.cc
  runner.cc
  view_page.cc
  ${_mvdc_robot_sources}
  ${_mvdc_shape_sources}
)
target_link_libraries(mvdc_runner PUBLIC mvdc_runner_base mvdc_sim mvdc_builtins mvdc_studies)
target_include_directories(mvdc_runner PUBLIC ${PROJECT_SOURCE_DIR})
mvdc_set_warnings(mvdc_runner)
# only this file knows where the build put the viewer bundle (the other files' flags stay as they are)
set_source_files_properties(view_page.cc PROPERTIES COMPILE_DEFINITIONS "MVDC_VIEWER_DIR=\"${MVDC_VIEWER_DIR}\"")
