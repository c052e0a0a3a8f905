// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/topological_arcs.hpp  (private to embedding/)
// The chains of the topological search (topological.cpp): plain degree-2 sub modules are not placed but routed, each
// maximal chain between two branch modules as one arc.
#pragma once

#include <array>
#include <utility>
#include <vector>

#include "adjacency.hpp"
#include "mrs/graph/design.hpp"
#include "mrs/graph/rotation.hpp"

namespace mrs::embedding::detail {

/// Per sub module: (neighbour, link index) for each of its links.
using LinkIndex = std::vector<std::vector<std::pair<int, int>>>;

/// The links of `sub` per module, in link order. O(|M1| + |L1|).
[[nodiscard]] LinkIndex link_index_of(const graph::Design& sub);

/// One maximal chain a - c1 - ... - ck - b between two distinct branch modules.
struct ChainArc {
  int a = -1;
  int b = -1;
  std::vector<int> inner;  // chain modules from a to b
  std::vector<int> links;  // the links from a to b, in order
};

/// The arcs of a sub design and which modules are chain modules.
struct ChainArcs {
  std::vector<char> chain;                                // per sub module: 1 for a chain module
  std::vector<ChainArc> arcs;                             // every link of the sub lies on exactly one arc
  std::vector<std::vector<std::pair<int, int>>> arcs_of;  // per branch module: (other end, arc)
};

/// Plain modules of degree 2 are chain modules: a maximal chain a - c1 - ... - ck - b between two branch modules
/// (every other module) becomes one arc, routed as one path with at least k interior modules (c1..ck take the
/// first k of them; the rest of the path is interior of the last link). A chain that would close on its own
/// start (a == b, or a cycle of chain modules only) keeps its first module as a branch module, so every arc joins
/// two distinct branch modules. `adj` and `links` are `sub`'s (adjacency_of, link_index_of). O(|M1|·(|M1| + |L1|))
/// in the worst case (one pass per demoted module), O(|M1| + |L1|) when nothing is demoted.
[[nodiscard]] ChainArcs build_arcs(const graph::Design& sub, const Adjacency& adj, const LinkIndex& links);

/// The witness of a found embedding: chain modules take the first interior modules of their arc's path (paths[i] for
/// arcs[i], from either end), and each link gets its piece of the path. `image` holds the branch modules' images.
[[nodiscard]] proofs::EmbeddingWitness witness_of_arcs(const graph::Design& sub, const std::vector<int>& image,
                                                       const std::vector<ChainArc>& arcs,
                                                       const std::vector<std::vector<int>>& paths);

/// Per sub module a target point in the super's box: the sub's cells turned by `rotation` and their bounding box
/// stretched onto the super's, axis by axis (the lattice runs of the topological search aim at them).
[[nodiscard]] std::vector<std::array<double, 3>> stretched_targets(const std::vector<graph::Cell>& sub_cells,
                                                                   const std::vector<graph::Cell>& super_cells,
                                                                   const graph::Rotation& rotation);

}  // namespace mrs::embedding::detail
