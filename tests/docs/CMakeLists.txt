# The docs stand on their own (issue 18.6): README.md and docs/ name no path outside the
# repository and no note users do not have, and every repository path they name exists.
add_test(NAME docs_name_no_path_outside_the_repository
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths_check.sh ${PROJECT_SOURCE_DIR})
add_test(NAME docs_path_check_reports_bad_docs COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_paths_self_test.sh)
set_tests_properties(docs_name_no_path_outside_the_repository docs_path_check_reports_bad_docs PROPERTIES LABELS docs)
