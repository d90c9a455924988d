# mvdc_design: `mvdc design` — a design spec (parameters, conditions, requirements, objective)
# read strictly and checked against its scenario (docs/design.md).
add_library(mvdc_design STATIC
  design_keys.cc
  design_parameters.cc
  design_spec.cc
  design_spec_scenario.cc
)
target_link_libraries(mvdc_design PUBLIC mvdc_analysis mvdc_runner mvdc_core)
target_include_directories(mvdc_design PUBLIC ${PROJECT_SOURCE_DIR})
mvdc_set_warnings(mvdc_design)
