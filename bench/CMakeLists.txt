# SPDX-License-Identifier: BSD-3-Clause
# Google Benchmark programs, one per layer: bench/<layer>_bench.cpp -> mrs_<layer>_bench, built only with
# MRS_BUILD_BENCH (the release preset). They are never part of the default test run; the `bench_smoke` CTest
# label runs each for a tiny minimum time to catch bit-rot. Run them for real with scripts/bench.sh.

# mrs_add_benchmark(<layer> LIBS ...)
function(mrs_add_benchmark layer)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(mrs_${layer}_bench ${CMAKE_CURRENT_SOURCE_DIR}/${layer}_bench.cpp)
  target_link_libraries(mrs_${layer}_bench PRIVATE ${ARG_LIBS} benchmark::benchmark mrs_warnings)
  if(MRS_BUILD_TESTS)
    add_test(NAME bench_smoke.${layer}
             COMMAND mrs_${layer}_bench --benchmark_min_time=0.001 --benchmark_filter=${MRS_BENCH_SMOKE_FILTER_${layer}})
    set_tests_properties(bench_smoke.${layer} PROPERTIES LABELS bench_smoke)
  endif()
endfunction()

foreach(layer IN ITEMS graph embedding embedding_peer decision planning planning_parallel clustering controller)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/${layer}_bench.cpp" AND NOT layer IN_LIST MRS_SKIP_LAYERS)
    include(${CMAKE_CURRENT_SOURCE_DIR}/${layer}.cmake)
  endif()
endforeach()

# How late --time-limit ends, every algorithm and planner at 0.1 and 1 s, one run each: a smoke run that fails only
# when a run ends more than 2 s past its limit (the measured table is scripts/time_limits.sh with its defaults).
if(MRS_BUILD_TESTS AND TARGET mrs)
  add_test(NAME bench_smoke.time_limits
           COMMAND bash ${PROJECT_SOURCE_DIR}/scripts/time_limits.sh --mrs $<TARGET_FILE:mrs> --limits "0.1 1" --runs 1
                   --slack 2)
  set_tests_properties(bench_smoke.time_limits PROPERTIES LABELS bench_smoke TIMEOUT 600)
endif()
