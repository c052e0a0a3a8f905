// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/topological_signature.hpp  (private to embedding/)
// A static tie-break of the topological search's values on abstract pairs (topological.cpp): how far a super module's
// distances to the super's function modules are from a sub module's distances to the sub's (embedding/README.md,
// subdivisions).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "adjacency.hpp"

namespace mrs::embedding::detail {

/// Per (sub module u, super module v), row-major u · |M2| + v: for each function class c of the sub, the sorted
/// distances from u to the sub's modules of class c against the sorted distances from v to the super's modules
/// having c, the sum of |a_i − b_i| over the first of them, over all classes, capped at 255. Distances count modules
/// other than plain degree 2 (`chain1`, `plain2`: a step onto one costs 0), so that a subdivided link counts one step
/// like the link it subdivides: the copy of u in a subdivision is as far from each function module's copy as u is
/// from that module, up to the extra links. The grid-like catalogue shapes make the copies of a module's lattice
/// neighbours tie with it in the search's distances (wall 50's grips, rows of equal degrees); their distances to
/// the wheels and sensors differ. Empty when the sub has no functions or the pair is larger than `max_pairs`.
/// O(F2 · (|M2| + |L2|) + |M1| · (|M1| + |L1|) + |M1| · |M2| · F1), F1, F2 the function modules of each design.
[[nodiscard]] std::vector<std::uint8_t> signature_mismatch(const Adjacency& adj1, const Adjacency& adj2,
                                                           const std::vector<char>& chain1,
                                                           const std::vector<char>& plain2,
                                                           const std::vector<int>& class_of_sub,
                                                           const std::vector<std::vector<int>>& classes_of_super,
                                                           std::size_t class_count, std::size_t max_pairs);

}  // namespace mrs::embedding::detail
