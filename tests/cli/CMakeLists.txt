# SPDX-License-Identifier: BSD-3-Clause
# Tests that run the built `mrs` tool as a user would: exit codes, messages, files.
mrs_add_test_suite(cli LIBS mrs::graph)
target_compile_definitions(mrs_cli_tests PRIVATE MRS_TOOL="$<TARGET_FILE:mrs>")
add_dependencies(mrs_cli_tests mrs)
