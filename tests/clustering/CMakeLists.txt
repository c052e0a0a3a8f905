# SPDX-License-Identifier: BSD-3-Clause
mrs_add_test_suite(clustering LIBS mrs::clustering mrs::proofs)
# The command-line tests run the built `mrs` binary to check exit codes.
if(TARGET mrs)
  target_compile_definitions(mrs_clustering_tests PRIVATE MRS_CLI_BINARY="$<TARGET_FILE:mrs>")
  add_dependencies(mrs_clustering_tests mrs)
endif()
