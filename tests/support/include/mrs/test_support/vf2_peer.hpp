// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The peer of the complete search, for tests and benchmarks: Boost.Graph's vf2_subgraph_mono decides the special
/// case of embedding where every link of the sub-design maps to one link (subgraph monomorphism, with function
/// subsumption as the vertex predicate). Every monomorphism is an embedding, so its yes must be the search's yes.
/// Header-only; including it brings Boost.Graph in.

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/vf2_sub_graph_iso.hpp>

#include <cstddef>

#include "mrs/graph/design.hpp"

namespace mrs::test_support {

/// A design's links as the peer's graph (vertex i is module id i).
using Vf2Graph = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;

/// The peer's graph of `design`. O(modules + links).
inline Vf2Graph to_vf2_graph(const graph::Design& design) {
  Vf2Graph g(design.module_count());
  for (const auto& link : design.links()) boost::add_edge(link.a.index(), link.b.index(), g);
  return g;
}

/// True when a function-subsuming subgraph monomorphism of `sub` into `super` exists; `small` and `large` are
/// their graphs (to_vf2_graph), for callers that time the search without building them. Exponential.
inline bool vf2_monomorphism_exists(const graph::Design& sub, const graph::Design& super, const Vf2Graph& small,
                                    const Vf2Graph& large) {
  if (sub.module_count() > super.module_count()) return false;
  bool found = false;
  const auto stop_at_first = [&found](const auto&, const auto&) {
    found = true;
    return false;
  };
  const auto subsumed = [&](std::size_t s, std::size_t l) {
    return sub.modules()[s].functions.subset_of(super.modules()[l].functions);
  };
  boost::vf2_subgraph_mono(small, large, stop_at_first, boost::vertex_order_by_mult(small),
                           boost::vertices_equivalent(subsumed));
  return found;
}

/// The same, building both graphs (only when `sub` is not larger than `super`).
inline bool vf2_monomorphism_exists(const graph::Design& sub, const graph::Design& super) {
  if (sub.module_count() > super.module_count()) return false;
  return vf2_monomorphism_exists(sub, super, to_vf2_graph(sub), to_vf2_graph(super));
}

}  // namespace mrs::test_support
