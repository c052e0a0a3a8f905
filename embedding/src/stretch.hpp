// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/stretch.hpp  (private to embedding/)
// The stretched-placement stage for lattice designs: a placement whose three axes are stretched by strictly
// increasing maps, links becoming straight segments. Finds the "stretched copies" (a small wall in a larger wall
// with its function corners on the larger one's corners) that have no monomorphism.
#pragma once

#include "mrs/graph/design.hpp"
#include "stage.hpp"

namespace mrs::embedding::detail {

/// Searches the 48 lattice symmetries (24 rotations, each with or without a mirror: a mirror image is the same
/// graph) and, per symmetry, strictly increasing maps fx, fy, fz of the sub's coordinate values such that every
/// sub cell (x, y, z) lands on the super module at (fx(x), fy(y), fz(z)) with its functions, and every sub link
/// becomes the straight segment of super modules and links between its ends' images. It applies when both designs
/// have a cell on every module (otherwise undecided). Limits: deadline, node_limit (coordinate values tried).
/// Stage::stretch: yes with a witness (one straight path per link) or undecided, never no. Backtracking over the
/// coordinate values; exponential in the worst case, bounded by the limits.
[[nodiscard]] StageOutcome find_stretched_placement(const graph::Design& sub, const graph::Design& super,
                                                    const StageLimits& limits);

}  // namespace mrs::embedding::detail
