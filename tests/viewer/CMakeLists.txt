# mvdc view in headless Chromium (docs/viewer.md): the pages of three shipped runs, each page's
# self-check against the run's traces and a screenshot that must show the arm. Registered where the
# viewer bundle is built (esbuild and viewer/node_modules, scripts/setup.sh).
if(MVDC_VIEWER_BUILT)
  add_test(NAME viewer_pages_in_chromium
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.sh $<TARGET_FILE:mvdc> ${PROJECT_SOURCE_DIR})
  set_tests_properties(viewer_pages_in_chromium PROPERTIES TIMEOUT 600)
endif()
