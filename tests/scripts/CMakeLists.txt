# The scripts of the quick start: the main job builds only the mvdc tool and its libraries.
add_test(NAME main_job_builds_only_the_tool
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/main_job_targets_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND})
set_tests_properties(main_job_builds_only_the_tool PROPERTIES LABELS scripts TIMEOUT 300)
# ... and validates every shipped graph and scenario (graphs/, graphs/paper/, graphs/tasks/).
if(MVDC_SIMULATOR)
  add_test(NAME main_job_validates_every_shipped_file
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/main_job_validates_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mvdc>)
  set_tests_properties(main_job_validates_every_shipped_file PROPERTIES LABELS scripts TIMEOUT 300)
endif()

# The core below everything: framework/ includes nothing of layers/, virtual_forces/, sim/, the outer wing or
# python/, sim/ (the plant) nothing of the outer wing, and libmvdc.so leaves no mvdc symbol undefined.
add_test(NAME core_includes_nothing_above_it
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/core_layering_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mvdc_core>)
set_tests_properties(core_includes_nothing_above_it PROPERTIES LABELS scripts TIMEOUT 60)

# The mvdc program links the C library only; its command module carries libmvdc and libmvdc_builtins
# (no RUNPATH, neither library loaded), exports what they export under libmvdc's soname, and a
# plugin loaded by it binds to that one copy.
if(TARGET mvdc AND TARGET deadband_external_force)
  add_test(NAME cli_carries_its_libraries
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_carries_its_libraries_test.sh $<TARGET_FILE:mvdc>
                   $<TARGET_FILE:mvdc_cli> $<TARGET_FILE:mvdc_core> $<TARGET_FILE:mvdc_builtins> $<TARGET_FILE:deadband_external_force>
                   ${PROJECT_SOURCE_DIR}/examples/plugins/deadband_admittance.yaml)
  set_tests_properties(cli_carries_its_libraries PROPERTIES LABELS scripts TIMEOUT 60
                       ENVIRONMENT MVDC_TRUSTED_DIRS=${PROJECT_BINARY_DIR})
endif()

# No RUNPATH of the build tree reaches the current directory, and `import mvdc` from a folder with
# a planted libfmt does not load it (docs/dependencies.md, "RUNPATH").
set(_mvdc_runpath_python - -)
if(TARGET mvdc_python)
  set(_mvdc_runpath_python ${Python3_EXECUTABLE} ${PROJECT_BINARY_DIR}/python)
endif()
set(_mvdc_runpath_files $<TARGET_FILE:mvdc_core> $<TARGET_FILE:mvdc_builtins>)
if(TARGET mvdc)
  list(APPEND _mvdc_runpath_files $<TARGET_FILE:mvdc> $<TARGET_FILE:mvdc_cli>)
endif()
if(TARGET mvdc_python)
  list(APPEND _mvdc_runpath_files $<TARGET_FILE:mvdc_python>)
endif()
add_test(NAME runpath_has_no_current_directory
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/runpath_has_no_current_directory_test.sh ${CMAKE_CXX_COMPILER}
                 ${_mvdc_runpath_python} ${_mvdc_runpath_files})
set_tests_properties(runpath_has_no_current_directory PROPERTIES LABELS scripts TIMEOUT 60)

# The tree follows .clang-format (scripts/format.sh rewrites what differs).
add_test(NAME sources_follow_clang_format COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/format.sh --check)
set_tests_properties(sources_follow_clang_format PROPERTIES LABELS scripts TIMEOUT 120)

# Without the simulator (MVDC_SIMULATOR=OFF): the tool's commands, refusals and replay.
if(NOT MVDC_SIMULATOR)
  add_test(NAME simulator_off_tool
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/simulator_off_test.sh ${PROJECT_SOURCE_DIR} $<TARGET_FILE:mvdc>)
  set_tests_properties(simulator_off_tool PROPERTIES LABELS scripts TIMEOUT 60)
endif()
