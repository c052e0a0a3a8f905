# SPDX-License-Identifier: BSD-3-Clause
mrs_add_test_suite(embedding LIBS mrs::embedding mrs::proofs)
