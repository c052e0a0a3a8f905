// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/topological.hpp  (private to embedding/)
// The topological search of `auto` (docs/design/embedding.md "Lattice designs"): an incomplete, randomised, restarting
// search that maps every sub module and lets a link become a path when no direct link is free. Its yes is a witness
// like any other; it never says no.
#pragma once

#include "mrs/graph/design.hpp"
#include "stage.hpp"

namespace mrs::embedding::detail {

/// Searches for an embedding of `sub` in `super` (Def. 3). Plain degree-2 sub modules form chains, each routed
/// as one path between its two branch modules; branch modules are placed one at a time in connected order (the
/// one with most placed neighbours next, rare functions first), each on a free compatible super module, direct
/// links preferred, then the nearest (sum of free distances to the placed neighbours' images), then, on even runs
/// of lattice pairs, the nearest to a bounding-box-stretched target cell; every arc to a placed neighbour is
/// routed at once as a shortest path through free modules. Backtracking with Luby restarts and seeded random
/// tie-breaks. Incomplete (one path per arc, not all): no result is not a no. Worst case exponential, bounded by
/// the node limit and the deadline. Declines pairs with |M1|·|M2| above 64 M. Limits: deadline, node_limit
/// (placements tried over all restarts; without it or a deadline the restarts never end on a pair that has no
/// embedding), seed (the restarts' random keys). Stage::topological: yes with a witness, or undecided, never no.
[[nodiscard]] StageOutcome find_topological_embedding(const graph::Design& sub, const graph::Design& super,
                                                      const StageLimits& limits);

}  // namespace mrs::embedding::detail
