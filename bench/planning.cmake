# SPDX-License-Identifier: BSD-3-Clause
set(MRS_BENCH_SMOKE_FILTER_planning "random/greedy/10$|catalogue/chair-table/30$")
mrs_add_benchmark(planning LIBS mrs::planning mrs::graph)
# Goals with fewer modules (planning::plan_fewer): 30/100, 100/500, 300/4000, moves beside the bound and time.
set(MRS_BENCH_SMOKE_FILTER_planning_fewer "fewer/polycube/30/100/1$")
mrs_add_benchmark(planning_fewer LIBS mrs::planning mrs::graph)

# ompl::tools::Benchmark over OMPL's planners and ours (its own main: OMPL's harness, not Google Benchmark).
add_executable(mrs_planning_ompl_bench ${CMAKE_CURRENT_SOURCE_DIR}/planning_ompl_bench.cpp)
target_link_libraries(mrs_planning_ompl_bench PRIVATE mrs::planning mrs::graph fmt::fmt mrs_warnings)
if(MRS_BUILD_TESTS)
  add_test(NAME bench_smoke.planning_ompl
           COMMAND mrs_planning_ompl_bench --sizes 6 --seeds 1 --catalogue none --time 5
                   --planners LatticeGreedy,RRT,RRTConnect --logs ${CMAKE_CURRENT_BINARY_DIR}/ompl-smoke-logs)
  set_tests_properties(bench_smoke.planning_ompl PROPERTIES LABELS bench_smoke)
endif()
