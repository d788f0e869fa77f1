# cmake --install: headers, libraries, the swath program and an exported CMake package, so that
# another project can find_package(swath CONFIG REQUIRED) and link swath::kernels, swath::io,
# swath::engine.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS swath_kernels swath_io swath_engine EXPORT swathTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS swath RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
foreach(layer kernels io engine)
  install(DIRECTORY ${CMAKE_SOURCE_DIR}/${layer}/include/swath
          DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endforeach()

set(swath_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/swath)
install(EXPORT swathTargets NAMESPACE swath:: DESTINATION ${swath_cmake_dir})
configure_package_config_file(${CMAKE_SOURCE_DIR}/cmake/swathConfig.cmake.in
  ${CMAKE_BINARY_DIR}/swathConfig.cmake INSTALL_DESTINATION ${swath_cmake_dir})
write_basic_package_version_file(${CMAKE_BINARY_DIR}/swathConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_BINARY_DIR}/swathConfig.cmake ${CMAKE_BINARY_DIR}/swathConfigVersion.cmake
        DESTINATION ${swath_cmake_dir})
