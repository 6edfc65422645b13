# cmake --install: the public headers (include/gt/), gtshearband::model (gt_core, static,
# PIC) and gtshearband::capi (gt_capi, shared), and the package files that find_package reads.
include(CMakePackageConfigHelpers)
set(GT_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/gtshearband)

install(DIRECTORY ${PROJECT_SOURCE_DIR}/runtime/include/gt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        FILES_MATCHING PATTERN "*.hpp" PATTERN "*.h")
install(TARGETS gt_core gt_capi EXPORT gtshearbandTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT gtshearbandTargets NAMESPACE gtshearband:: DESTINATION ${GT_CMAKE_INSTALL_DIR})

configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/gtshearbandConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/gtshearbandConfig.cmake
  INSTALL_DESTINATION ${GT_CMAKE_INSTALL_DIR}
  PATH_VARS CMAKE_INSTALL_INCLUDEDIR)
# 0.x: a minor version may break the API, so only the same major.minor is compatible.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/gtshearbandConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/gtshearbandConfig.cmake
              ${PROJECT_BINARY_DIR}/package/gtshearbandConfigVersion.cmake
        DESTINATION ${GT_CMAKE_INSTALL_DIR})
