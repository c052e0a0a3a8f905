# SPDX-License-Identifier: BSD-3-Clause
# mrs::clustering: RUN (thesis chapter 4) — clique selection, clusters, inter- and intra-cluster trees, and a
# message-level simulation of one transition for RUN, VP and a centralised baseline on one energy model.
mrs_add_layer(NAME clustering PUBLIC_DEPS mrs::graph mrs::core PRIVATE_DEPS mrs::proofs)
