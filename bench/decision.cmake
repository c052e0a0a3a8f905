# SPDX-License-Identifier: BSD-3-Clause
# Decision benchmarks (thesis chapter 3): the streaming pipeline and its parts, β = 3 as in the thesis.
set(MRS_BENCH_SMOKE_FILTER_decision "BM_(ReduceAndScore/100|Pipeline/periods:100/block:1000/baselines:[01]|PipelinePerSlot/100)$")
mrs_add_benchmark(decision LIBS mrs::decision)
