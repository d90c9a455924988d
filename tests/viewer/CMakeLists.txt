# mvdc view in headless Chromium (docs/viewer.md): the pages of three shipped runs, each page's
# self-check against the run's traces and a screenshot that must show the arm. Without the viewer
# bundle (esbuild and viewer/node_modules, scripts/setup.sh) the test is registered as SKIPPED.
if(MVDC_VIEWER_BUILT)
  add_test(NAME viewer_pages_in_chromium
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.sh $<TARGET_FILE:mvdc> ${PROJECT_SOURCE_DIR})
else()
  add_test(NAME viewer_pages_in_chromium COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/view_browser_test.sh --skip)
endif()
set_tests_properties(viewer_pages_in_chromium PROPERTIES TIMEOUT 300 SKIP_RETURN_CODE 77)
