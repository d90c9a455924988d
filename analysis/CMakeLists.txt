# mvdc_analysis: linearization of a scenario's in-contact loop, delay margins, stability maps
# (docs/analysis.md).
add_library(mvdc_analysis STATIC
  analysis_point.cc
  analyze.cc
  arm_model.cc
  commands.cc
  delay_margin.cc
  contact_face.cc
  contact_friction.cc
  linearize.cc
  loop_matrices.cc
  loop_model.cc
  margin_warnings.cc
  oscillation_verdict.cc
  robot_at_point.cc
  sensor_chain.cc
  servo_model.cc
  static_equilibrium.cc
  stability_map.cc
)
target_link_libraries(mvdc_analysis PUBLIC mvdc_runner mvdc_sim mvdc_core)
target_include_directories(mvdc_analysis PUBLIC ${PROJECT_SOURCE_DIR})
mvdc_set_warnings(mvdc_analysis)
