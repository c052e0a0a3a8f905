# SPDX-License-Identifier: BSD-3-Clause
set(MRS_BENCH_SMOKE_FILTER_graph "/100$")
mrs_add_benchmark(graph LIBS mrs::graph)
