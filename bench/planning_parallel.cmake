# SPDX-License-Identifier: BSD-3-Clause
set(MRS_BENCH_SMOKE_FILTER_planning_parallel "parallel/random/30$")
mrs_add_benchmark(planning_parallel LIBS mrs::planning mrs::proofs mrs::graph)
