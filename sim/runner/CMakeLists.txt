# mvdc_runner: scenario files, the closed loop of graph + simulation, traces, metrics, plots, sweeps.
add_library(mvdc_runner STATIC
  check_signs.cc
  closed_loop.cc
  csv_fields.cc
  expectations.cc
  distribution.cc
  identify_tool.cc
  merge.cc
  ordered_jobs.cc
  metrics.cc
  pass_rate.cc
  plot.cc
  plot_queue.cc
  replay.cc
  replay_log.cc
  robot_spec.cc
  rt_check.cc
  rt_host.cc
  run_outputs.cc
  runner.cc
  scenario.cc
  scenario_checks.cc
  scenario_keys.cc
  shard_file.cc
  static_poses.cc
  sweep.cc
  trace_writer.cc
  view_page.cc
)
target_link_libraries(mvdc_runner PUBLIC mvdc_sim mvdc_builtins)
target_include_directories(mvdc_runner PUBLIC ${PROJECT_SOURCE_DIR})
mvdc_set_warnings(mvdc_runner)
# only this file knows where the build put the viewer bundle (the other files' flags stay as they are)
set_source_files_properties(view_page.cc PROPERTIES COMPILE_DEFINITIONS "MVDC_VIEWER_DIR=\"${MVDC_VIEWER_DIR}\"")
