# SPDX-License-Identifier: BSD-3-Clause
# mrs_add_layer(NAME <layer> [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds the library mrs_<layer> (alias mrs::<layer>) from <layer>/src/*.cpp with public headers in
# <layer>/include/mrs/<layer>/. One target per folder, as docs/style.md asks. A layer without sources is header-only.
# Every layer is installed and exported as mrs::<layer> (see cmake/MrsInstall.cmake); the warnings target is linked only
# inside the build tree, so it never appears in the export.
include(GNUInstallDirs)

function(mrs_add_layer)
  cmake_parse_arguments(ARG "" "NAME" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  set(target mrs_${ARG_NAME})
  if(NOT sources)
    add_library(${target} INTERFACE)
    target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
    target_link_libraries(${target} INTERFACE ${ARG_PUBLIC_DEPS})
  else()
    add_library(${target} STATIC ${sources})
    target_include_directories(${target}
      PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
      PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_compile_features(${target} PUBLIC cxx_std_20)
    target_link_libraries(${target} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE $<BUILD_INTERFACE:mrs_warnings> ${ARG_PRIVATE_DEPS})
    # The layer's private headers (src/), for its own tests only: mrs::<name>_internal, never installed or exported.
    add_library(${target}_internal INTERFACE)
    target_include_directories(${target}_internal INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/src)
    target_link_libraries(${target}_internal INTERFACE ${target})
    add_library(mrs::${ARG_NAME}_internal ALIAS ${target}_internal)
  endif()
  add_library(mrs::${ARG_NAME} ALIAS ${target})
  set_target_properties(${target} PROPERTIES EXPORT_NAME ${ARG_NAME})
  install(TARGETS ${target} EXPORT mrsTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
endfunction()
