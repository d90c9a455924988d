# The page of `mvdc view` (docs/viewer.md): viewer/src bundled by esbuild into <build>/viewer/
# (viewer.js, viewer.css and the page template page.html), which the mvdc command inlines into one
# self-contained HTML file. Needs esbuild and the npm packages of package-lock.json in
# viewer/node_modules (scripts/setup.sh installs both); without them mvdc view says so.
set(MVDC_VIEWER_DIR ${CMAKE_CURRENT_BINARY_DIR} CACHE INTERNAL "the built viewer bundle")
find_program(MVDC_ESBUILD esbuild)
set(_modules ${CMAKE_CURRENT_SOURCE_DIR}/node_modules)
if(MVDC_ESBUILD AND EXISTS ${_modules}/three/package.json AND EXISTS ${_modules}/uplot/package.json
   AND EXISTS ${_modules}/urdf-loader/package.json)
  set(_sources src/main.js src/viewer.css src/page.html package-lock.json)
  add_custom_command(
    OUTPUT ${MVDC_VIEWER_DIR}/viewer.js ${MVDC_VIEWER_DIR}/viewer.css ${MVDC_VIEWER_DIR}/page.html
    COMMAND ${MVDC_ESBUILD} src/main.js --bundle --minify --format=iife --log-level=warning
            --outfile=${MVDC_VIEWER_DIR}/viewer.js
    COMMAND ${CMAKE_COMMAND} -E copy src/page.html ${MVDC_VIEWER_DIR}/page.html
    DEPENDS ${_sources}
    WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}
    COMMENT "Bundling the viewer page (esbuild)")
  add_custom_target(mvdc_viewer ALL DEPENDS ${MVDC_VIEWER_DIR}/viewer.js)
  set(MVDC_VIEWER_BUILT ON CACHE INTERNAL "the viewer bundle is built")
else()
  message(STATUS "viewer: esbuild or viewer/node_modules missing (scripts/setup.sh installs them): "
                 "mvdc view will say that the bundle was not built")
  set(MVDC_VIEWER_BUILT OFF CACHE INTERNAL "the viewer bundle is built")
endif()
