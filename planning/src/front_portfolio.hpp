// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private: the front planner's variants run one after another, the best kept (front_portfolio.cpp).
#include <cstddef>
#include <optional>

#include "mrs/planning/schedule.hpp"

namespace mrs::planning::detail {

// plan_fronts() in several variants (targets, powers; forwards and, reversed, backwards from the placed goal into
// the start), each capped one step below the best complete plan so far: the complete plan with the fewest steps,
// else the walled-in forward one with the fewest modules to go. Up to 300 modules; above, the nearest-hole variant
// forwards alone.
[[nodiscard]] std::optional<FrontPlan> best_fronts(const graph::Configuration& start, const graph::Configuration& goal,
                                                   const graph::Pose& placement, const mrs::Deadline& deadline,
                                                   std::size_t cap);

}  // namespace mrs::planning::detail
