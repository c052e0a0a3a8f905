// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// In-place compaction into an xyz-monotone shape (planning/README.md, "Compaction"), after the method of
// Kostitsyna, Ophelders, Parada, Peters, Sonke and Speckmann, "Optimal in-place compaction of sliding cubes"
// (SWAT 2024), written here from the paper's idea (not from its implementation).

#include <cstddef>
#include <vector>

#include "mrs/graph/cell.hpp"
#include "search.hpp"

namespace mrs::planning::detail {

// What the gathering did, per kind of step (a step is one round of the loop in compaction.cpp).
struct GatherCounts {
  std::size_t single = 0;   // one module, one move
  std::size_t chain = 0;    // a module steps aside and the one beside it takes its cell (two moves)
  std::size_t routed = 0;   // one module travels (breadth-first) to the nearest cell of lower potential
  std::size_t descent = 0;  // moves of the plain descent that finished a gathering stuck off monotone
};

// Gathers `cells` towards the low corner of their bounding box, inside the box, until the shape is xyz-monotone:
// every step lowers the sum over the modules of a potential that weighs height most, then depth, then width
// (the paper's potential), so the number of steps is at most the start's potential. A step is the cheapest that
// exists for the highest module that has one: a single move, a two-module chain move, or a route. `counts`, if
// given, receives the steps taken. Deterministic; every move legal with the rest connected.
SearchOutcome compact_gather(const std::vector<graph::Cell>& cells, const StopFn& stop, GatherCounts* counts = nullptr);

// The gathering into a given goal (planning/README.md, "Gathering into a goal"): the same steps as
// compact_gather, the highest module first, over a potential that puts every goal cell below every other cell
// (goal cells by the paper's potential from the pair's low corner, so the goal fills from its lowest layer up;
// other cells by their move distance to the goal, then that potential), falls first: a module that can lower
// itself (z) by a single move to a cell of lower potential does so before any module moves sideways. Routes
// from off the goal end on its nearest empty cell. Succeeds when every module stands on a goal cell; fails (the
// moves so far in `partial`) when no step lowers the potential, after `max_moves` moves, or when the pair's box
// holds more than kGatherVolume cells. Unlabelled; deterministic; every step lowers the sum of the potential.
inline constexpr std::size_t kGatherVolume = std::size_t{1} << 21;
SearchOutcome gather_into(const std::vector<graph::Cell>& cells, const std::vector<graph::Cell>& goal,
                          const StopFn& stop, std::size_t max_moves, GatherCounts* counts = nullptr);

}  // namespace mrs::planning::detail
