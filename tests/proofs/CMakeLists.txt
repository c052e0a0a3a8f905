mrs_add_test_suite(proofs LIBS mrs::proofs)
