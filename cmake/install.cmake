# install() + exported targets: an outside project does find_package(mvdc) and links mvdc::core.
include(CMakePackageConfigHelpers)

install(TARGETS mvdc_core EXPORT mvdcTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(dir framework layers virtual_forces)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/${dir}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/mvdc/${dir}
          FILES_MATCHING PATTERN "*.h")
endforeach()
install(EXPORT mvdcTargets NAMESPACE mvdc:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mvdc)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/mvdcConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/mvdcConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mvdc)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mvdcConfigVersion.cmake
                                 VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mvdcConfig.cmake ${PROJECT_BINARY_DIR}/mvdcConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/mvdc)
