# The built-in virtual forces, part of mvdc_builtins (layers/CMakeLists.txt): every .cc of the
# folder, compiled once in mvdc_builtins_objects.
file(GLOB _mvdc_force_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cc)
target_sources(mvdc_builtins_objects PRIVATE ${_mvdc_force_sources})
