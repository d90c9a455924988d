# install() + exported targets: an outside project does find_package(mvdc) and links
# mvdc::builtins (a host that builds graphs of the built-in types; it brings mvdc::core) or only
# mvdc::core (a plugin, or a host with its own types).
#
# Layout under the prefix:
#   lib/libmvdc.so*                          the core library (framework: no type by name)
#   lib/libmvdc_builtins.so*                 the built-in types and their registration
#   include/mvdc/{framework,layers,virtual_forces}/*.h
#                                            mvdc::core's include dir is include/mvdc, so
#                                            `#include "framework/controller.h"` works as in-tree
#   lib/cmake/mvdc/mvdc{Config,ConfigVersion,Targets,ScenarioTest}.cmake
#   bin/mvdc                                 the command line tool, mvdc::mvdc (MVDC_SIMULATOR=OFF: its graph commands only):
#                                            links the C library only, answers --version, loads lib/mvdc/mvdc_cli.so
#   lib/mvdc/mvdc_cli.so                     the tool's commands; libmvdc and libmvdc_builtins are linked into it
# The build tree exports the same targets (build/mvdcTargets.cmake), so a plugin can also be built
# against an uninstalled build with -Dmvdc_DIR=<build>.
include(CMakePackageConfigHelpers)

# The public headers use C++20 (std::span): every consumer of mvdc::core compiles as C++20.
target_compile_features(mvdc_core PUBLIC cxx_std_20)

install(TARGETS mvdc_core mvdc_builtins EXPORT mvdcTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir framework layers virtual_forces)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mvdc/${dir}
          FILES_MATCHING PATTERN "*.h")
endforeach()
# The installed tool needs no RUNPATH: mvdc's own libraries are linked into its command module (tools/cli/CMakeLists.txt).

install(EXPORT mvdcTargets NAMESPACE mvdc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mvdc)
export(EXPORT mvdcTargets NAMESPACE mvdc:: FILE ${PROJECT_BINARY_DIR}/mvdcTargets.cmake)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mvdcConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/mvdcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mvdc)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mvdcConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
# mvdc_add_scenario_test(), next to the build tree's config too
configure_file(${PROJECT_SOURCE_DIR}/cmake/mvdcScenarioTest.cmake ${PROJECT_BINARY_DIR}/mvdcScenarioTest.cmake COPYONLY)
install(FILES ${PROJECT_BINARY_DIR}/mvdcConfig.cmake ${PROJECT_BINARY_DIR}/mvdcConfigVersion.cmake
              ${PROJECT_SOURCE_DIR}/cmake/mvdcScenarioTest.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mvdc)
