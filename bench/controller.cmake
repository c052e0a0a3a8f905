# SPDX-License-Identifier: BSD-3-Clause
set(MRS_BENCH_SMOKE_FILTER_controller "Roombots/30$")
mrs_add_benchmark(controller LIBS mrs::controller)
