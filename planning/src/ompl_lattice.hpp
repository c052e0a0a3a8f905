// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private: the control model behind OMPL's planners (ompl_planner.cpp), without OMPL types so that tests can
// reach it. A control is (module, offset): module i tries to move to cells[i] + move_offset(k), where the 18
// offsets are the 6 unit vectors (slides) and the 12 sums d + n of perpendicular unit vectors (convex
// transitions). In a given configuration at most one move reaches a target (lattice.hpp's for_each_move), so a
// control names at most one legal move. The OMPL control space names these moves by their rank among a state's
// legal moves (ompl_planner.cpp, rank_moves); this header is the move model itself.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mrs/graph/cell.hpp"
#include "search.hpp"

namespace mrs::planning::detail {

inline constexpr int kMoveOffsets = 18;

// Offset k in [0, kMoveOffsets): 0..5 the unit vectors, 6..17 the diagonals d + n (d ⊥ n).
graph::Cell move_offset(int k);

// The move of control (module, k) on the labelled configuration `cells` (cells[i]: where module i is) when it
// is legal under SPEC §5: the target is empty, the sliding-cube move exists (support or pivot), the module is
// not an articulation point and the configuration stays connected. Nothing otherwise. O(n log n).
std::optional<CellMove> legal_control(const std::vector<graph::Cell>& cells, std::size_t module, int k);

// Every legal control of `cells` as module * kMoveOffsets + k, ascending. O(n² log n).
std::vector<int> legal_controls(const std::vector<graph::Cell>& cells);

// The OMPL planners of ompl_search besides "auto": ours behind OMPL's Planner API, OMPL's control-based
// planners, and OMPL's geometric planners routing one module at a time over the surface.
const std::vector<std::string>& ompl_search_planner_names();

}  // namespace mrs::planning::detail
