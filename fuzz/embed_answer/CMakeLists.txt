# SPDX-License-Identifier: BSD-3-Clause
mrs_add_fuzz_target(embed_answer LIBS mrs::proofs mrs::graph)
