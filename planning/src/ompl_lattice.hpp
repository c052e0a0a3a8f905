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
// is legal under docs/design/moves.md: the target is empty, the sliding-cube move exists (support or pivot), the module
// is not an articulation point and the configuration stays connected. Nothing otherwise. O(n log n).
std::optional<CellMove> legal_control(const std::vector<graph::Cell>& cells, std::size_t module, int k);

// Every legal control of `cells` as module * kMoveOffsets + k, ascending. O(n² log n).
std::vector<int> legal_controls(const std::vector<graph::Cell>& cells);

// Helpers of the move model, shared with the OMPL problem (ompl_problem.hpp) and the surface planner.
// The 18 move offsets (move_offset(k)) and the index of one.
const std::vector<graph::Cell>& offsets();
int offset_index(graph::Cell d);
// Membership in a sorted cell set; the sorted copy of a set.
bool contains(const std::vector<graph::Cell>& sorted, graph::Cell c);
std::vector<graph::Cell> sorted_copy(const std::vector<graph::Cell>& cells);
// Is the sorted cell set connected once `skip` (if any) is removed?
bool connected_without(const std::vector<graph::Cell>& sorted, std::optional<graph::Cell> skip);
// The move kind of from -> to when legal for the module at `from` among `sorted` (which holds it).
std::optional<MoveKind> move_kind(const std::vector<graph::Cell>& sorted, graph::Cell from, graph::Cell to);
// Which modules of `cells` are articulation points of the face-adjacency graph (iterative Hopcroft–Tarjan over
// `sorted`, a sorted copy), by module index. O(n log n).
std::vector<char> articulation_by_module(const std::vector<graph::Cell>& cells, const std::vector<graph::Cell>& sorted);

}  // namespace mrs::planning::detail
