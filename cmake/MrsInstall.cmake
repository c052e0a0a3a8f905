# SPDX-License-Identifier: BSD-3-Clause
# Installs the exported layers with a package config, so that another CMake project can
#   find_package(mrs 0.1 REQUIRED)
#   target_link_libraries(app PRIVATE mrs::embedding)
# mrsConfig.cmake finds what the layers' public headers and static libraries need (find_dependency).
include(CMakePackageConfigHelpers)
include(GNUInstallDirs)
set(MRS_CMAKE_INSTALL_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/mrs)
install(EXPORT mrsTargets NAMESPACE mrs:: DESTINATION ${MRS_CMAKE_INSTALL_DIR})
configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/mrsConfig.cmake.in ${PROJECT_BINARY_DIR}/mrsConfig.cmake
                              INSTALL_DESTINATION ${MRS_CMAKE_INSTALL_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/mrsConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/mrsConfig.cmake ${PROJECT_BINARY_DIR}/mrsConfigVersion.cmake
              ${CMAKE_CURRENT_LIST_DIR}/FindCaDiCaL.cmake DESTINATION ${MRS_CMAKE_INSTALL_DIR})
install(FILES ${PROJECT_SOURCE_DIR}/LICENSE DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/mrs)
