# SPDX-License-Identifier: BSD-3-Clause
# mrs::proofs: independent checkers of every certificate mrs outputs. Uses graph only, never an algorithm it checks.
mrs_add_layer(NAME proofs PUBLIC_DEPS mrs::graph)
