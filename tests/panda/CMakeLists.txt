# The Panda scenarios' claims (graphs/paper/panda_*.yaml, docs/reproduction.md "Panda").
# Added by tests/CMakeLists.txt when MVDC_SIMULATOR.
mvdc_add_test(panda_claims_test SOURCES panda_claims_test.cc LIBS mvdc_runner)

# graphs/tasks/panda_wiping.yaml (issue 13): a 5 cm circle drawn while pressing 10 N, its geometry,
# and the scenario's expect: lines.
mvdc_add_test(panda_wiping_test SOURCES panda_wiping_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(panda_wiping_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/panda_wiping.yaml)

# graphs/tasks/panda_pad.yaml: a disc tool pressed onto a tilted workpiece, its moment balanced by
# the orientation hold; and the scenario's expect: lines.
mvdc_add_test(panda_pad_test SOURCES panda_pad_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(panda_pad_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/panda_pad.yaml)

# A ball tip (robot.tool shape sphere): the point tool against the workpiece grown by its radius, in
# the simulation and in the stability analysis.
mvdc_add_test(panda_ball_tip_test SOURCES ball_tip_test.cc LIBS mvdc_runner mvdc_analysis)

# graphs/tasks/panda_orientation_track.yaml: the tool turned by a trajectory's orientations in mid-air,
# followed without a torque step through the hemisphere crossing; and the scenario's expect: lines.
mvdc_add_test(panda_orientation_track_test SOURCES panda_orientation_track_test.cc LIBS mvdc_runner)
mvdc_add_scenario_test(panda_orientation_track_scenario ${PROJECT_SOURCE_DIR}/graphs/tasks/panda_orientation_track.yaml)

# graphs/tasks/approach_press_wipe_lift_panda.yaml: the Panda twin of the planar task, phases ended by
# conditions at three workpiece heights.
mvdc_add_scenario_test(tasks_approach_press_wipe_lift_panda_scenario
  ${PROJECT_SOURCE_DIR}/graphs/tasks/approach_press_wipe_lift_panda.yaml)

# The Panda simulation's closed-loop step allocates nothing after warm-up (an executable of its
# own: it links the counting allocator).
mvdc_add_test(panda_realtime_test SOURCES panda_realtime_test.cc LIBS mvdc_runner mvdc_test_counting_allocator)
