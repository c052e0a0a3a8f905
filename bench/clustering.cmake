# SPDX-License-Identifier: BSD-3-Clause
set(MRS_BENCH_SMOKE_FILTER_clustering "/30$")
mrs_add_benchmark(clustering LIBS mrs::clustering mrs::graph)
