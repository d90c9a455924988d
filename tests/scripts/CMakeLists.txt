# The scripts of the quick start: the main job builds only the mvdc tool and its libraries.
add_test(NAME main_job_builds_only_the_tool
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/main_job_targets_test.sh ${PROJECT_SOURCE_DIR} ${CMAKE_COMMAND})
set_tests_properties(main_job_builds_only_the_tool PROPERTIES LABELS scripts TIMEOUT 300)
