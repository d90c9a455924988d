# The `mvdc` command line tool.
find_package(CLI11 REQUIRED)
add_executable(mvdc main.cc)
target_link_libraries(mvdc PRIVATE mvdc_design mvdc_expect mvdc_analysis mvdc_runner mvdc_builtins CLI11::CLI11)
target_compile_definitions(mvdc PRIVATE MVDC_VERSION="${PROJECT_VERSION}")
mvdc_set_warnings(mvdc)
add_executable(mvdc::mvdc ALIAS mvdc)
# exported as mvdc::mvdc, so that mvdc_add_scenario_test() finds the installed tool
install(TARGETS mvdc EXPORT mvdcTargets RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# mvdc view inlines the viewer bundle: built with the tool when esbuild and the npm packages are there
if(TARGET mvdc_viewer)
  add_dependencies(mvdc mvdc_viewer)
endif()
