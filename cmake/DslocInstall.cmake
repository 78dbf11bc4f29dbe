# install(): the core libraries, their public headers (core/**/internal/ stays private) under
# include/dsloc, and a CMake package (find_package(dsloc), targets dsloc::core, dsloc::core_io).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)
set(dsloc_installed_libraries dsloc_common dsloc_map dsloc_features dsloc_raycast
    dsloc_sensor_model dsloc_filter dsloc_status dsloc_petri dsloc_matching dsloc_localizer dsloc_pose_graph dsloc_mapping
    dsloc_planning dsloc_core dsloc_core_io)
install(TARGETS ${dsloc_installed_libraries} EXPORT dslocTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dsloc)
install(DIRECTORY ${PROJECT_SOURCE_DIR}/core DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/dsloc
        FILES_MATCHING PATTERN "*.h" PATTERN "internal" EXCLUDE)
set(dsloc_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/dsloc)
install(EXPORT dslocTargets NAMESPACE dsloc:: DESTINATION ${dsloc_cmake_dir})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/dslocConfig.cmake.in
                              ${PROJECT_BINARY_DIR}/dslocConfig.cmake
                              INSTALL_DESTINATION ${dsloc_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/dslocConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/dslocConfig.cmake ${PROJECT_BINARY_DIR}/dslocConfigVersion.cmake
        DESTINATION ${dsloc_cmake_dir})
