# SPDX-License-Identifier: BSD-3-Clause
set(MRS_BENCH_SMOKE_FILTER_planning_parallel "parallel/random/30$")
mrs_add_benchmark(planning_parallel LIBS mrs::planning mrs::proofs mrs::graph)
# The front planner alone on one pair, for development: makespan, moves, bound, seconds, whether it completed.
add_executable(mrs_planning_parallel_probe ${CMAKE_CURRENT_SOURCE_DIR}/planning_parallel_probe.cpp)
target_link_libraries(mrs_planning_parallel_probe PRIVATE mrs::planning mrs::proofs mrs::graph mrs_warnings)
