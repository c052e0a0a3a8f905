# SPDX-License-Identifier: BSD-3-Clause
# The CLI-level target drives the built tool: in the test build through the `mrs` target, in the fuzz preset (which
# builds no tool) through the release build's binary, or MRS_FUZZ_TOOL when set (scripts/fuzz.sh sets the sanitizer
# build's). The libraries need not be linked: the tool runs in its own process.
if(MRS_BUILD_FUZZ)
  mrs_add_fuzz_target(cli LIBS)
  target_compile_definitions(fuzz_cli PRIVATE MRS_TOOL="${PROJECT_SOURCE_DIR}/build/release/cli/mrs")
elseif(MRS_BUILD_TESTS AND TARGET mrs)
  mrs_add_fuzz_target(cli LIBS)
  target_compile_definitions(fuzz_cli_replay PRIVATE MRS_TOOL="$<TARGET_FILE:mrs>")
  add_dependencies(fuzz_cli_replay mrs)
endif()
