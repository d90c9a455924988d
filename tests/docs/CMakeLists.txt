# The docs stand on their own (issue 18.6): README.md and docs/ name no path outside the
# repository and no note users do not have, and every repository path they name exists.
add_test(NAME docs_name_no_path_outside_the_repository
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths_check.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs_path_check_reports_bad_docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths_self_test.sh)
set_tests_properties(docs_name_no_path_outside_the_repository docs_path_check_reports_bad_docs PROPERTIES LABELS docs)

# docs/hardware.md cannot rot: its ```cpp blocks are extracted when the project is configured
# (tests/docs/doc_blocks.cmake; the page is a configure dependency, so an edit re-extracts them at
# the next build), each compiled with tests/docs/hardware_example_main.cc against the FAKE robot
# interfaces (tests/docs/hardware_fakes.h, included as <franka/robot.h> etc. from fake_include/)
# and run for 3000 cycles of the fake arm; its ```yaml blocks are loaded by the graph loader.
set(_hw_md ${PROJECT_SOURCE_DIR}/docs/hardware.md)
set(_hw_dir ${CMAKE_CURRENT_BINARY_DIR}/hardware)
include(${CMAKE_CURRENT_SOURCE_DIR}/doc_blocks.cmake)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${_hw_md})
mvdc_extract_doc_blocks(${_hw_md} ${_hw_dir} _hw_examples _hw_graphs)

# How each example is run: the harness's options, then -- and the example's own arguments. An
# example of the page without an entry here stops the configure step.
set(_hw_run_franka_torque_loop --force 10 --tolerance 0.05 --log franka_loop.csv --
    172.16.0.2 ${_hw_dir}/wrist_mvdfc.yaml franka_loop.csv)
set(_hw_run_position_servo_loop --force 10 --tolerance 0.05 -- 192.168.1.10 ${_hw_dir}/position_mvdfc.yaml)
set(_hw_run_ros2_control_controller --force 10 --tolerance 0.05 --param graph_file=${_hw_dir}/wrist_mvdfc.yaml)

function(mvdc_hardware_example name)
  add_executable(docs_hardware_${name} ${_hw_dir}/${name}.cc hardware_example_main.cc)
  target_link_libraries(docs_hardware_${name} PRIVATE mvdc_builtins)
  target_include_directories(docs_hardware_${name} PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/fake_include)
  mvdc_set_warnings(docs_hardware_${name})
endfunction()

foreach(name IN LISTS _hw_examples)
  if(NOT DEFINED _hw_run_${name})
    message(FATAL_ERROR "docs/hardware.md: the example ${name}.cc has no run in tests/docs/CMakeLists.txt (_hw_run_${name})")
  endif()
  mvdc_hardware_example(${name})
  add_test(NAME docs_hardware_example_${name} COMMAND docs_hardware_${name} ${_hw_run_${name}}
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(docs_hardware_example_${name} PROPERTIES LABELS docs)
endforeach()
# the same torque loop on the graph without `sensor:` (the robot's own force estimate)
if(TARGET docs_hardware_franka_torque_loop)
  add_test(NAME docs_hardware_example_franka_torque_loop_estimate
           COMMAND docs_hardware_franka_torque_loop --force 10 --tolerance 0.05 -- 172.16.0.2
                   ${_hw_dir}/estimate_mvdfc.yaml franka_estimate_loop.csv
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(docs_hardware_example_franka_torque_loop_estimate PROPERTIES LABELS docs)
endif()

# every ```yaml block is a graph the loader accepts
list(LENGTH _hw_graphs _hw_graph_count)
add_executable(docs_hardware_graphs_test hardware_graphs_test.cc)
target_link_libraries(docs_hardware_graphs_test PRIVATE mvdc_builtins)
target_include_directories(docs_hardware_graphs_test PRIVATE ${PROJECT_SOURCE_DIR})
string(REPLACE ";" "," _hw_graph_list "${_hw_graphs}")
target_compile_definitions(docs_hardware_graphs_test PRIVATE MVDC_HW_DIR="${_hw_dir}" MVDC_HW_GRAPHS="${_hw_graph_list}")
mvdc_set_warnings(docs_hardware_graphs_test)
add_test(NAME docs_hardware_graphs_load COMMAND docs_hardware_graphs_test)
set_tests_properties(docs_hardware_graphs_load PROPERTIES LABELS docs)

# The extraction itself (cheap): on tests/docs/bad_hardware/*.md it stops with the page's line.
add_test(NAME docs_blocks_unnamed_block_is_located
         COMMAND ${CMAKE_COMMAND} -DMD=${CMAKE_CURRENT_SOURCE_DIR}/bad_hardware/unnamed.md
                 -DOUT_DIR=${CMAKE_CURRENT_BINARY_DIR}/bad_hardware -P ${CMAKE_CURRENT_SOURCE_DIR}/doc_blocks.cmake)
set_tests_properties(docs_blocks_unnamed_block_is_located PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_hardware/unnamed.md:6: error: a ```cpp block must start with '// NAME.cc: ...'"
  LABELS docs)
# ... and a block that does not compile fails its build, the compiler naming the page's line
# (a target outside `all`, built by the test).
mvdc_extract_doc_blocks(${CMAKE_CURRENT_SOURCE_DIR}/bad_hardware/does_not_compile.md
                        ${CMAKE_CURRENT_BINARY_DIR}/bad_hardware _bad_examples _bad_graphs)
add_executable(docs_bad_hardware_example EXCLUDE_FROM_ALL ${CMAKE_CURRENT_BINARY_DIR}/bad_hardware/bad_example.cc
                                                        hardware_example_main.cc)
target_link_libraries(docs_bad_hardware_example PRIVATE mvdc_builtins)
target_include_directories(docs_bad_hardware_example PRIVATE ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/fake_include)
add_test(NAME docs_block_that_does_not_compile_fails
         COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target docs_bad_hardware_example)
set_tests_properties(docs_block_that_does_not_compile_fails PROPERTIES
  PASS_REGULAR_EXPRESSION "bad_hardware/does_not_compile.md:10:[0-9]+: error: [^\n]*stepp"
  LABELS docs TIMEOUT 300)

# The dry run of docs/hardware.md section 6: the franka example's log (a LoopRow per cycle through
# the Recorder) replayed through its own graph by `mvdc replay` gives back its torques.
if(TARGET mvdc AND TARGET docs_hardware_franka_torque_loop)
  set_tests_properties(docs_hardware_example_franka_torque_loop PROPERTIES FIXTURES_SETUP docs_franka_log)
  add_test(NAME docs_hardware_dry_run_replays_the_franka_log
           COMMAND mvdc replay franka_loop.csv --graph ${_hw_dir}/wrist_mvdfc.yaml --out replay_dry_run --tolerance 1e-9
           WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
  set_tests_properties(docs_hardware_dry_run_replays_the_franka_log PROPERTIES FIXTURES_REQUIRED docs_franka_log
    PASS_REGULAR_EXPRESSION "replay: 3000 steps; largest \\|tau - tau_log\\| = 0 N\\*m" LABELS docs)
endif()
