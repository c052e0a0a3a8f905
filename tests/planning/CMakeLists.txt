mrs_add_test_suite(planning LIBS mrs::planning mrs::proofs mrs::graph mrs::core)
