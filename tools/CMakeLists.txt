# The tools that work from logs and on the host, none of them needs the simulator: mvdc replay's log
# reader and replay, identify-tool's static poses, check-signs, rt-check. The mvdc command itself
# is cli/.
target_sources(mvdc_runner_base PRIVATE
  check_signs.cc
  identify_tool.cc
  replay.cc
  replay_log.cc
  rt_check.cc
  rt_host.cc
  static_poses.cc
)
add_subdirectory(cli)  # the mvdc command line tool
