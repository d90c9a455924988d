# mvdc_builtins (libmvdc_builtins.so, mvdc::builtins): the built-in node types (here), the built-in
# virtual forces (virtual_forces/CMakeLists.txt adds them) and their registration (builtins.cc),
# above mvdc_core. Shared, so that a host and the plugins it loads see one copy of each type.
# Every .cc of the folder is a source (CONFIGURE_DEPENDS: a new file is picked up by the next
# build), so a new built-in type touches its own two files and one line of builtins.cc.
file(GLOB _mvdc_layer_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
# Compiled once, into mvdc_builtins_objects (virtual_forces/ adds its sources there): the shared
# library and the mvdc tool's executable are linked from the same objects.
add_library(mvdc_builtins_objects OBJECT ${_mvdc_layer_sources})
target_link_libraries(mvdc_builtins_objects PUBLIC mvdc_core_objects)
mvdc_set_warnings(mvdc_builtins_objects)
add_library(mvdc_builtins SHARED $<TARGET_OBJECTS:mvdc_builtins_objects>)
add_library(mvdc::builtins ALIAS mvdc_builtins)
set_target_properties(mvdc_builtins PROPERTIES OUTPUT_NAME mvdc_builtins VERSION ${PROJECT_VERSION}
                                               SOVERSION ${PROJECT_VERSION_MAJOR} EXPORT_NAME builtins)
# Beside libmvdc in the build tree as installed, so that one RUNPATH, $ORIGIN, finds it in both and
# nothing is rewritten at install: CMake pads a RUNPATH it rewrites with an empty entry, which the
# loader reads as the current directory (docs/dependencies.md, "RUNPATH").
set_target_properties(mvdc_builtins PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/framework
                                               BUILD_WITH_INSTALL_RPATH ON INSTALL_RPATH "$ORIGIN")
target_link_libraries(mvdc_builtins PUBLIC mvdc_core)
