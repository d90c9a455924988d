# mvdc_design: `mvdc design` — a design spec (parameters, conditions, requirements, objective)
# read strictly and checked against its scenario; its grid screened by the analysis, simulated
# at the nominal conditions and certified by Monte Carlo (docs/design.md).
# mvdc_design_keys: the spec's keys for mvdc reference (also without the simulator).
add_library(mvdc_design_keys STATIC design_keys.cc)
target_link_libraries(mvdc_design_keys PUBLIC mvdc_core)
target_include_directories(mvdc_design_keys PUBLIC ${PROJECT_SOURCE_DIR})
mvdc_set_warnings(mvdc_design_keys)
if(NOT MVDC_SIMULATOR)
  return()
endif()

add_library(mvdc_design STATIC
  design_parameters.cc
  design_spec.cc
  design_spec_scenario.cc
  design_grid.cc
  design_evaluator.cc
  design_table.cc
  design_outputs.cc
  design_progress.cc
  design_study.cc
  design_command.cc
  study_kinds.cc
)
target_link_libraries(mvdc_design PUBLIC mvdc_design_keys mvdc_expect mvdc_analysis mvdc_runner mvdc_core)
target_include_directories(mvdc_design PUBLIC ${PROJECT_SOURCE_DIR})
find_package(Threads REQUIRED)
target_link_libraries(mvdc_design PRIVATE Threads::Threads)
mvdc_set_warnings(mvdc_design)
