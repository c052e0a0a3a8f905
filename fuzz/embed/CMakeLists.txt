# SPDX-License-Identifier: BSD-3-Clause
# The brute-force oracle is part of mrs::proofs (proofs/embedding_oracle.hpp), so nothing is compiled here twice.
mrs_add_fuzz_target(embed LIBS mrs::embedding mrs::proofs)
