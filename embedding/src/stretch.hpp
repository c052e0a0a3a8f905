// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/stretch.hpp  (private to embedding/)
// The stretched-placement stage for lattice designs: a placement whose three axes are stretched by strictly
// increasing maps, links becoming straight segments. Finds the "stretched copies" (a small wall in a larger wall
// with its function corners on the larger one's corners) that have no monomorphism.
#pragma once

#include <chrono>
#include <cstdint>
#include <optional>
#include <string>

#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::embedding::detail {

struct StretchOutcome {
  std::optional<proofs::EmbeddingWitness> witness;  ///< mapping and one straight path per link
  std::uint64_t nodes = 0;                          ///< coordinate values tried
  bool complete = true;                             ///< false when a limit stopped the search
  std::string note;
};

/// Searches the 48 lattice symmetries (24 rotations, each with or without a mirror: a mirror image is the same
/// graph) and, per symmetry, strictly increasing maps fx, fy, fz of the sub's coordinate values such that every
/// sub cell (x, y, z) lands on the super module at (fx(x), fy(y), fz(z)) with its functions, and every sub link
/// becomes the straight segment of super modules and links between its ends' images. Precondition: both designs
/// have a cell on every module. Backtracking over the coordinate values; exponential in the worst case, bounded by
/// `node_limit` and the deadline.
[[nodiscard]] StretchOutcome find_stretched_placement(const graph::Design& sub, const graph::Design& super,
                                                      std::optional<std::chrono::steady_clock::time_point> deadline,
                                                      std::uint64_t node_limit);

}  // namespace mrs::embedding::detail
