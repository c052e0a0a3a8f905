# SPDX-License-Identifier: BSD-3-Clause
# One test executable per layer: tests/<layer>/*_test.cpp -> mrs_<layer>_tests, registered with CTest.
# RC_PARAMS (rapidcheck) comes from the environment; scripts/test.sh sets a fixed max_success for CI.
include(GoogleTest)

# Shared test support: rapidcheck generators and brute-force helpers used by several layers' tests.
file(GLOB support_sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/support/src/*.cpp")
if(support_sources)
  add_library(mrs_test_support STATIC ${support_sources})
  target_include_directories(mrs_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support/include)
  target_link_libraries(mrs_test_support PUBLIC mrs::graph mrs::proofs rapidcheck GTest::gtest PRIVATE mrs_warnings)
else()
  add_library(mrs_test_support INTERFACE)
  target_include_directories(mrs_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support/include)
  target_link_libraries(mrs_test_support INTERFACE mrs::graph rapidcheck GTest::gtest)
endif()

# mrs_add_test_suite(<layer> LIBS ...): every *_test.cpp in tests/<layer>/ becomes one executable.
function(mrs_add_test_suite layer)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  file(GLOB sources CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*_test.cpp")  # called from tests/<layer>/
  add_executable(mrs_${layer}_tests ${sources})
  target_link_libraries(mrs_${layer}_tests PRIVATE ${ARG_LIBS} mrs_test_support GTest::gtest_main rapidcheck mrs_warnings)
  target_compile_definitions(mrs_${layer}_tests PRIVATE
    MRS_SOURCE_DIR="${PROJECT_SOURCE_DIR}" MRS_SHARED_DATA_DIR="${PROJECT_SOURCE_DIR}/../shared/data")
  gtest_discover_tests(mrs_${layer}_tests DISCOVERY_TIMEOUT 60 PROPERTIES LABELS ${layer})
endfunction()

# Each tests/<layer>/CMakeLists.txt calls mrs_add_test_suite; layers that do not exist yet are skipped.
foreach(layer IN ITEMS core graph render proofs embedding decision planning clustering controller cli campaign browser)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}/CMakeLists.txt" AND NOT layer IN_LIST MRS_SKIP_LAYERS)
    add_subdirectory(${layer})
  endif()
endforeach()

# Project hygiene: every source, CMake and script file carries its SPDX licence line (LICENSE).
add_test(NAME project.spdx_lines COMMAND bash "${PROJECT_SOURCE_DIR}/scripts/spdx.sh")
set_tests_properties(project.spdx_lines PROPERTIES LABELS project WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}")
