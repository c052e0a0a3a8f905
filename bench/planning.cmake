set(MRS_BENCH_SMOKE_FILTER_planning "random/greedy/10$|catalogue/chair-table/30$")
mrs_add_benchmark(planning LIBS mrs::planning mrs::graph)
