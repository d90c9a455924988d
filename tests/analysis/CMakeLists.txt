# The stability analysis: closed-form delay margins, the paper scenario against simulation, bad input.
add_library(mvdc_test_opaque_plugin MODULE opaque_plugin.cc)
target_link_libraries(mvdc_test_opaque_plugin PRIVATE mvdc_core)
set_target_properties(mvdc_test_opaque_plugin PROPERTIES
  PREFIX "" OUTPUT_NAME opaque_plugin LIBRARY_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
mvdc_set_warnings(mvdc_test_opaque_plugin)

mvdc_add_test(analysis_tests SOURCES delay_margin_test.cc analyze_test.cc margin_warnings_test.cc sensor_frame_test.cc
              contact_friction_test.cc
              LIBS mvdc_analysis
              ENVIRONMENT MVDC_TRUSTED_DIRS=${PROJECT_BINARY_DIR})  # its plugins: the build tree's
target_compile_definitions(analysis_tests PRIVATE OPAQUE_PLUGIN_PATH="$<TARGET_FILE:mvdc_test_opaque_plugin>"
                                                  EXAMPLE_PLUGIN_PATH="$<TARGET_FILE:deadband_external_force>"
                                                  MVDC_CLI="$<TARGET_FILE:mvdc>")
add_dependencies(analysis_tests mvdc_test_opaque_plugin deadband_external_force mvdc)

# The shipped task on the proximity graph: its expect: claims, analysis included.
mvdc_add_scenario_test(analysis_approach_proximity_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/approach_proximity.yaml)
# The shipped stick-slip task: the sticking loop's predicted limit cycle and the stable case's stillness.
mvdc_add_scenario_test(analysis_incline_stick_slip_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/incline_stick_slip.yaml)

# The paper scenario's predicted margins against simulated boundaries (bisection, ~30 runs of 3 s).
mvdc_add_test(analysis_validation_tests SOURCES validation_test.cc LIBS mvdc_analysis)

# The simulated verdict of stability-map --simulate: known series, the paper scenarios against the prediction.
mvdc_add_test(stability_verdict_tests SOURCES stability_verdict_test.cc LIBS mvdc_analysis)

# The joint-space arm model against the task-space one (closed form: a square J, no joint terms).
mvdc_add_test(analysis_arm_model_tests SOURCES arm_model_test.cc LIBS mvdc_analysis)

# The Panda damping scenario's predicted margins against its simulated boundaries (7 runs of 12 s).
mvdc_add_test(analysis_panda_margin_tests SOURCES panda_margin_test.cc LIBS mvdc_analysis)

# Free modes (roots at rest): closed forms beside a first-order loop, and the Panda without posture
# or orientation terms against its simulation (3 runs of 12 s).
mvdc_add_test(analysis_free_modes_tests SOURCES free_modes_test.cc LIBS mvdc_analysis)

# The position interface: the joint position command and the arm's servo in joint space, statics
# and free-space poles in closed form, margins against the simulated boundaries (9 runs of 3 s).
mvdc_add_test(analysis_position_servo_tests SOURCES position_servo_test.cc LIBS mvdc_analysis)

# `mvdc analyze` on every case of every shipped scenario: each analyses, or refuses with one
# located error that docs/analysis.md lists.
add_test(NAME analysis_covers_every_scenario
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/analysis_covers_every_scenario.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mvdc>)
set_tests_properties(analysis_covers_every_scenario PROPERTIES LABELS analysis TIMEOUT 300)

# docs/analysis.md's agreement table (predicted margins against the simulated boundaries cached in
# docs/data/analysis_agreement.json) is the one this build predicts: scripts/analysis_agreement.py
# --predict-only --check, which fails with the table to commit when a model change moved a number.
find_program(MVDC_PYTHON3 python3)
if(MVDC_PYTHON3)
  add_test(NAME analysis_agreement_table_is_current
           COMMAND ${MVDC_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/analysis_agreement.py --mvdc $<TARGET_FILE:mvdc>
                   --predict-only --check)
  set_tests_properties(analysis_agreement_table_is_current PROPERTIES LABELS "analysis;docs" TIMEOUT 300)
endif()
