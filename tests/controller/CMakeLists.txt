mrs_add_test_suite(controller LIBS mrs::controller)
