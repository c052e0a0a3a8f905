mrs_add_test_suite(core LIBS mrs::core)
