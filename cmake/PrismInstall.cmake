# `cmake --install` lays out Prism for host engines: headers, the static libraries and
# a CMake package (find_package(Prism) -> Prism::prism, which links every layer).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(PRISM_CMAKE_DIR "${CMAKE_INSTALL_LIBDIR}/cmake/Prism")
install(TARGETS prism prism_core prism_graph prism_passes prism_scene prism_render prism_shaders
        EXPORT PrismTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY engine/include/prism DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT PrismTargets NAMESPACE Prism:: DESTINATION ${PRISM_CMAKE_DIR})
configure_package_config_file(cmake/PrismConfig.cmake.in
  "${CMAKE_CURRENT_BINARY_DIR}/PrismConfig.cmake" INSTALL_DESTINATION ${PRISM_CMAKE_DIR})
write_basic_package_version_file("${CMAKE_CURRENT_BINARY_DIR}/PrismConfigVersion.cmake"
  COMPATIBILITY SameMinorVersion)
install(FILES "${CMAKE_CURRENT_BINARY_DIR}/PrismConfig.cmake"
              "${CMAKE_CURRENT_BINARY_DIR}/PrismConfigVersion.cmake"
        DESTINATION ${PRISM_CMAKE_DIR})
