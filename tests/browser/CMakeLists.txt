# SPDX-License-Identifier: BSD-3-Clause
# The viewer pages of `mrs view` loaded in headless Chromium (Debian's chromium): counts, final cells, console
# errors, screenshots (written to test-artifacts/ in the build folder) and a stepping benchmark. Skipped, with a
# message, only when chromium is not installed.
if(NOT TARGET mrs)
  return()
endif()
mrs_add_test_suite(browser LIBS mrs::graph nlohmann_json::nlohmann_json)
target_compile_definitions(mrs_browser_tests PRIVATE MRS_TOOL="$<TARGET_FILE:mrs>"
                           MRS_ARTIFACT_DIR="${PROJECT_BINARY_DIR}/test-artifacts")
target_include_directories(mrs_browser_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/cli)
add_dependencies(mrs_browser_tests mrs)
