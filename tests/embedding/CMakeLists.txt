# SPDX-License-Identifier: BSD-3-Clause
# mrs::embedding_internal: some tests reach the stages' private headers (embedding/src).
mrs_add_test_suite(embedding LIBS mrs::embedding mrs::embedding_internal mrs::proofs)
