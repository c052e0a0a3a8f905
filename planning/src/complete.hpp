// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The complete fallback of planning/ (docs: planning/README.md, "Complete fallback"): both configurations are
// reshaped into one canonical flat slab, the modules are permuted inside the slab so that every slab cell holds
// a module of the colour the goal needs there, and the goal's reshaping is played in reverse.

#include <cstddef>
#include <vector>

#include "compaction.hpp"
#include "mrs/graph/cell.hpp"
#include "search.hpp"

namespace mrs::planning::detail {

// The canonical slab of n modules for a pair of configurations: rows of `width` cells along x, stacked along y,
// in the plane z = z0; the last row may be partial (never a lone cell: then the last full row lends it one).
// `cells` in fill order (row-major). width = max(3, ⌊√n⌋), so that the full rectangle has at least three rows
// and three columns (two holes in it cut off at most a corner).
struct Slab {
  std::vector<graph::Cell> cells;
  int width = 0;
  int rows = 0;  // full rows
  graph::Cell origin;
};

// The slab for n modules, centred on the centroid of `a` and `b` in x and y, in the plane of the higher of their
// lowest layers (so that both touch it, as connected configurations spanning it, whenever their heights overlap).
Slab canonical_slab(const std::vector<graph::Cell>& a, const std::vector<graph::Cell>& b);

// Reshapes `start` into the canonical slab, permutes the colours inside it, and plays the goal's reshaping in
// reverse. Every move of the result is a legal sliding-cube move keeping the structure connected (plan() still
// checks it with proofs/). Fails (no moves, a note) only when a reshaping or a swap finds no legal route, or when
// stop() says so.
SearchOutcome complete_search(const std::vector<graph::Cell>& start, const std::vector<graph::Cell>& goal,
                              const Colours& colours, const StopFn& stop);

// In-place compaction towards the corner of the bounding box (the task of Kostitsyna et al., SWAT 2024, by our
// own potential descent): while some module that is not an articulation point can reach a cell of lower
// coordinate sum x + y + z (relative to the box's low corner, inside its octant), the highest such module moves
// to the nearest one. Every round lowers the sum, so there are at most sum-of-coordinates rounds. The note says
// whether the end is xyz-monotone (a down-set of the corner).
SearchOutcome compact_monotone(const std::vector<graph::Cell>& cells, const StopFn& stop);
bool xyz_monotone(const std::vector<graph::Cell>& cells);

// The cells of the modules after `moves` (each the module on its `from` cell), from `cells`.
std::vector<graph::Cell> replay(std::vector<graph::Cell> cells, const std::vector<CellMove>& moves);

}  // namespace mrs::planning::detail
