# SPDX-License-Identifier: BSD-3-Clause
mrs_add_test_suite(controller LIBS mrs::controller nlohmann_json::nlohmann_json)
# The command-line tests run the built `mrs` binary (mrs scenario mtran, mrs mission) to check output and exit codes.
if(TARGET mrs)
  target_compile_definitions(mrs_controller_tests PRIVATE MRS_CLI_BINARY="$<TARGET_FILE:mrs>")
  add_dependencies(mrs_controller_tests mrs)
endif()
