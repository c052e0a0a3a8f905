mrs_add_test_suite(graph LIBS mrs::graph)
