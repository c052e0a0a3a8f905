// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private: the front planner's variants run one after another, the best kept (front_portfolio.cpp).
#include <cstddef>
#include <optional>
#include <vector>

#include "mrs/planning/schedule.hpp"

namespace mrs::planning::detail {

// plan_fronts() in several variants (targets, powers; forwards and, reversed, backwards from the placed goal into
// the start), each capped one step below the best complete plan so far: the complete plan with the fewest steps,
// else the walled-in forward one with the fewest modules to go. Up to 300 modules; above, the nearest-hole variant
// forwards alone; above 1000, claimed holes with every connectivity search and the stall stop (front_portfolio.cpp,
// large_fronts).
// With `through_holes_only`, only the four variants through the holes (powers 3 and 6, forwards and backwards): what
// won at the shallower placements (chair <-> table), for a sixth of the portfolio's time.
[[nodiscard]] std::optional<FrontPlan> best_fronts(const graph::Configuration& start, const graph::Configuration& goal,
                                                   const graph::Pose& placement, const mrs::Deadline& deadline,
                                                   std::size_t cap, bool through_holes_only = false);

// The goal's depth in layers at a placement: the larger of the two breadth-first depths from the cells start and
// placed goal share, over the goal's cells (a hole is fillable once a neighbour is held) and over the start's
// (a protrusion is dismantled from its tip). Fronts build and take apart layer by layer, so this, not the
// bottleneck distance, sets their makespan on the catalogue (chair -> table: 13 layers, 47 steps, at the overlap
// placement; 10 layers, 34 steps, 3 cells over). SIZE_MAX when they share no cell.
[[nodiscard]] std::size_t layers(const graph::Configuration& start, const graph::Configuration& placed_goal);

// Among the `pool` best-overlap translations of the goal (identity rotation), up to `count` with fewer layers than
// `chosen`, fewest layers first (ties: the smaller bottleneck bound, then more overlap).
[[nodiscard]] std::vector<graph::Pose> shallower_placements(const graph::Configuration& start,
                                                            const graph::Configuration& goal, const graph::Pose& chosen,
                                                            std::size_t pool, std::size_t count);

}  // namespace mrs::planning::detail
