# The `mvdc` command line tool: main.cc dispatches to one file per group of subcommands. Without
# the simulator (MVDC_SIMULATOR=OFF) it has the commands that need no Bullet world only.
find_package(CLI11 REQUIRED)
set(_mvdc_cli_sources main.cc cli_common.cc graph_commands.cc log_commands.cc)
if(MVDC_SIMULATOR)
  list(APPEND _mvdc_cli_sources run_command.cc study_commands.cc)
endif()
# The commands are a module (mvdc_cli.so) that the `mvdc` program (launcher.cc, linked against the C
# library only) loads for every command but `--version` (docs/performance.md). Its path relative to
# the program is the install layout's, bin/ to lib/mvdc/, and the build tree keeps the same layout.
file(RELATIVE_PATH _mvdc_cli_module ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR}/mvdc/mvdc_cli.so)
get_filename_component(_mvdc_cli_module_dir ${CMAKE_CURRENT_BINARY_DIR}/${_mvdc_cli_module} DIRECTORY)
add_library(mvdc_cli MODULE ${_mvdc_cli_sources})
# mvdc's own libraries are linked in: the objects of libmvdc and libmvdc_builtins (compiled once,
# for the shared libraries too) come first on the link line, so they define every mvdc symbol and
# the two shared libraries are not needed (--as-needed drops them) and not searched for at start.
# The module exports its symbols and answers to libmvdc's soname, so that a plugin, linked against
# libmvdc.so.0, binds to the module's copy and the loader maps no second one (docs/plugins.md);
# -Bsymbolic binds the module's references to its own functions and data at link time, as in a
# program (no symbol lookup at load for its vtables and typeinfo; a plugin still binds to them).
# Nothing of the build tree is loaded at run time: no RUNPATH (CMake's would end in an empty entry,
# the current directory, room it keeps to rewrite the path at install).
if(MVDC_SIMULATOR)
  target_link_libraries(mvdc_cli PRIVATE mvdc_core_objects mvdc_builtins_objects mvdc_design mvdc_expect mvdc_analysis
                                         mvdc_runner mvdc_builtins CLI11::CLI11)
else()
  target_link_libraries(mvdc_cli PRIVATE mvdc_core_objects mvdc_builtins_objects mvdc_design_keys mvdc_runner_base
                                         mvdc_builtins CLI11::CLI11)
endif()
target_link_options(mvdc_cli PRIVATE LINKER:--as-needed LINKER:-soname,$<TARGET_SONAME_FILE_NAME:mvdc_core>
                                     LINKER:-Bsymbolic)
# every symbol defined at link time (a sanitizer's runtime comes with the program, so not there)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  target_link_options(mvdc_cli PRIVATE LINKER:--no-undefined)
endif()
set_target_properties(mvdc_cli PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${_mvdc_cli_module_dir}
                                          SKIP_BUILD_RPATH ON INSTALL_RPATH "")
target_include_directories(mvdc_cli PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(mvdc_cli PRIVATE MVDC_VERSION="${PROJECT_VERSION}"
                                            MVDC_WITH_SIMULATOR=$<BOOL:${MVDC_SIMULATOR}>)
mvdc_set_warnings(mvdc_cli)
install(TARGETS mvdc_cli LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/mvdc)

add_executable(mvdc launcher.cc)
target_link_libraries(mvdc PRIVATE ${CMAKE_DL_LIBS})
target_link_options(mvdc PRIVATE LINKER:--as-needed)
set_target_properties(mvdc PROPERTIES SKIP_BUILD_RPATH ON INSTALL_RPATH "")
target_include_directories(mvdc PRIVATE ${PROJECT_SOURCE_DIR})
target_compile_definitions(mvdc PRIVATE MVDC_VERSION="${PROJECT_VERSION}" MVDC_CLI_MODULE="${_mvdc_cli_module}")
mvdc_set_warnings(mvdc)
add_dependencies(mvdc mvdc_cli)
add_executable(mvdc::mvdc ALIAS mvdc)
# exported as mvdc::mvdc, so that mvdc_add_scenario_test() finds the installed tool
install(TARGETS mvdc EXPORT mvdcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# mvdc view inlines the viewer bundle: built with the tool when esbuild and the npm packages are there
if(TARGET mvdc_viewer)
  add_dependencies(mvdc_cli mvdc_viewer)
endif()
