mrs_add_test_suite(render LIBS mrs::render)
