mrs_add_fuzz_target(design_reader LIBS mrs::graph)
