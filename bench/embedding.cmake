# SPDX-License-Identifier: BSD-3-Clause
# SET, naive SET, FSET and ranked FSET on the thesis' grid (docs/design/embedding.md). The smoke run takes the smallest
# grid point.
set(MRS_BENCH_SMOKE_FILTER_embedding "^embed/(set|set-naive|fset|fset-ranked)/yes/m1=100/m2=500/")
mrs_add_benchmark(embedding LIBS mrs::embedding mrs::graph)
