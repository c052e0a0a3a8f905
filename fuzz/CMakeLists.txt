# SPDX-License-Identifier: BSD-3-Clause
# Fuzz targets: fuzz/<target>/<target>.cpp defines LLVMFuzzerTestOneInput; fuzz/<target>/corpus/ is its seed
# corpus (and crashing inputs found later, kept as regression cases); fuzz/<target>/dict is an optional dictionary.
# With MRS_BUILD_FUZZ (clang) each becomes a libFuzzer binary; otherwise it links replay_main.cpp and runs as an
# ordinary CTest test over its corpus, so the targets never rot.

# mrs_add_fuzz_target(<target> LIBS ...)
function(mrs_add_fuzz_target target)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  set(dir "${CMAKE_CURRENT_SOURCE_DIR}")  # called from fuzz/<target>/CMakeLists.txt
  if(MRS_BUILD_FUZZ)
    add_executable(fuzz_${target} ${dir}/${target}.cpp)
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_libraries(fuzz_${target} PRIVATE ${ARG_LIBS} mrs_warnings)
    add_dependencies(mrs_fuzz_targets fuzz_${target})
  elseif(MRS_BUILD_TESTS)
    add_executable(fuzz_${target}_replay ${dir}/${target}.cpp ${CMAKE_CURRENT_FUNCTION_LIST_DIR}/replay_main.cpp)
    target_link_libraries(fuzz_${target}_replay PRIVATE ${ARG_LIBS} mrs_warnings)
    add_test(NAME fuzz_replay.${target} COMMAND fuzz_${target}_replay ${dir}/corpus)
    set_tests_properties(fuzz_replay.${target} PROPERTIES LABELS fuzz)
  endif()
endfunction()

if(MRS_BUILD_FUZZ)
  # `cmake --build --preset fuzz --target mrs_fuzz_targets` builds the fuzzers and only what they need.
  add_custom_target(mrs_fuzz_targets)
  # The libraries must be instrumented for coverage too.
  foreach(lib IN ITEMS mrs_core mrs_graph mrs_proofs mrs_embedding mrs_decision mrs_planning mrs_clustering mrs_controller
                   mrs_render mrs_campaign)
    if(TARGET ${lib})
      target_compile_options(${lib} PRIVATE -fsanitize=fuzzer-no-link,address,undefined)
    endif()
  endforeach()
endif()

file(GLOB target_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*")
foreach(dir IN LISTS target_dirs)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
