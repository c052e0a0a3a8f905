mrs_add_test_suite(decision LIBS mrs::decision)
