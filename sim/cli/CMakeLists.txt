# The `mvdc` command line tool: main.cc dispatches to one file per group of subcommands. Without
# the simulator (MVDC_SIMULATOR=OFF) it has the commands that need no Bullet world only.
find_package(CLI11 REQUIRED)
set(_mvdc_cli_sources main.cc cli_common.cc graph_commands.cc log_commands.cc)
if(MVDC_SIMULATOR)
  list(APPEND _mvdc_cli_sources run_command.cc study_commands.cc)
endif()
add_executable(mvdc ${_mvdc_cli_sources})
if(MVDC_SIMULATOR)
target_link_libraries(mvdc PRIVATE mvdc_design mvdc_expect mvdc_analysis mvdc_runner mvdc_builtins CLI11::CLI11)
else()
  target_link_libraries(mvdc PRIVATE mvdc_design_keys mvdc_runner_base mvdc_builtins CLI11::CLI11)
endif()
target_include_directories(mvdc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(mvdc PRIVATE MVDC_VERSION="${PROJECT_VERSION}" MVDC_WITH_SIMULATOR=$<BOOL:${MVDC_SIMULATOR}>)
mvdc_set_warnings(mvdc)
add_executable(mvdc::mvdc ALIAS mvdc)
# exported as mvdc::mvdc, so that mvdc_add_scenario_test() finds the installed tool
install(TARGETS mvdc EXPORT mvdcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# mvdc view inlines the viewer bundle: built with the tool when esbuild and the npm packages are there
if(TARGET mvdc_viewer)
  add_dependencies(mvdc mvdc_viewer)
endif()
