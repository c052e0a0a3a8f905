# SPDX-License-Identifier: BSD-3-Clause
# The complete search beside Boost.Graph's vf2_subgraph_mono. Needs the shared test support (generators), which exists
# when tests are built (the release preset builds both).
if(TARGET mrs_test_support)
  set(MRS_BENCH_SMOKE_FILTER_embedding_peer "/10$")
  mrs_add_benchmark(embedding_peer LIBS mrs::embedding mrs_test_support Boost::graph)
endif()
# The lattice families beside vf2 (needs the shared test support for the family generator).
if(TARGET mrs_test_support)
  set(MRS_BENCH_SMOKE_FILTER_embedding_lattice "embed_lattice/planted-100-placed")
  mrs_add_benchmark(embedding_lattice LIBS mrs::embedding mrs_test_support Boost::graph)
endif()
