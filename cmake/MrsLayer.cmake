# mrs_add_layer(NAME <layer> [PUBLIC_DEPS ...] [PRIVATE_DEPS ...])
# Builds the library mrs_<layer> (alias mrs::<layer>) from <layer>/src/*.cpp with public headers in
# <layer>/include/mrs/<layer>/. One target per folder, as STYLE.md asks. A layer without sources is header-only.
function(mrs_add_layer)
  cmake_parse_arguments(ARG "" "NAME" "PUBLIC_DEPS;PRIVATE_DEPS" ${ARGN})
  file(GLOB_RECURSE sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp")
  if(NOT sources)
    add_library(mrs_${ARG_NAME} INTERFACE)
    add_library(mrs::${ARG_NAME} ALIAS mrs_${ARG_NAME})
    target_include_directories(mrs_${ARG_NAME} INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
    target_link_libraries(mrs_${ARG_NAME} INTERFACE ${ARG_PUBLIC_DEPS})
    return()
  endif()
  add_library(mrs_${ARG_NAME} STATIC ${sources})
  add_library(mrs::${ARG_NAME} ALIAS mrs_${ARG_NAME})
  target_include_directories(mrs_${ARG_NAME}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
  target_compile_features(mrs_${ARG_NAME} PUBLIC cxx_std_20)
  target_link_libraries(mrs_${ARG_NAME} PUBLIC ${ARG_PUBLIC_DEPS} PRIVATE mrs_warnings ${ARG_PRIVATE_DEPS})
endfunction()
