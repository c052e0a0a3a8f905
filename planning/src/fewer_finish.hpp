// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Goals with fewer modules (fewer.cpp): plans that end once the placed target is formed — a plan to a full goal cut
// there, a greedy run toward a full goal that forms the target on its way (its dead end finished as a target), and the
// target filled directly, cell by cell, without a full goal. Private to planning/.
#include <cstddef>
#include <optional>
#include <vector>

#include "mrs/graph/configuration.hpp"
#include "mrs/graph/module.hpp"
#include "mrs/planning/plan.hpp"

#include "search.hpp"

namespace mrs::planning::detail {

// One target cell and the functions its holder must have.
struct TargetCell {
  graph::Cell cell;
  graph::FunctionSet functions;
};

// From modules on `cells` (functions[i] those of module i), the moves that leave every target cell held by a module
// whose functions contain the cell's, or nullopt. The spare modules may end anywhere, which a full goal's endgame
// cannot use: each cell not held yet is first vacated (its module routed to the nearest empty cell off the target,
// over a bridge when it holds the rest together; an enclosed module leaves through a neighbour that must be vacated
// anyway, dug out first), then filled by the cheapest of a few ways, by route length plus an estimate of what the
// way leaves to refill: a module with its functions that stands off the target (`preferred[i]` first when given, e.g.
// the optimal assignment's holder of target[i], then the nearest, up to kFinishCandidates), a relay (a neighbour on
// the target with exactly its cell's functions steps in and its cell is filled later), or a module with the functions
// on a target cell needing fewer. Enclosed cells go first; cells that cannot be filled yet are tried again after the
// others, up to kFinishPasses passes. Each route moves one module over the fixed others, legal move by move, the
// others connected without it; each search stops after node_limit cells, and the whole after kFinishFailures failed
// searches. All or nothing: on failure nothing is returned.
inline constexpr std::size_t kFinishCandidates = 8;
inline constexpr std::size_t kFinishFailures = 32;
inline constexpr std::size_t kFinishPasses = 4;
std::optional<std::vector<CellMove>> finish_target(const std::vector<graph::Cell>& cells,
                                                   const std::vector<graph::FunctionSet>& functions,
                                                   const std::vector<TargetCell>& target, std::size_t node_limit,
                                                   const std::vector<std::size_t>& preferred = {});

// A plan that forms the target: the full goal planned (plan_fewer's index), the plan (ended once formed) and the full
// goal it reached.
struct Planned {
  std::size_t choice = 0;
  PlanResult plan;
  graph::Configuration full_goal;
  std::size_t cut = 0;  // moves after the target was formed, dropped
};

// The plan to the full goal may move spare modules after the target is formed: the first prefix after which every
// placed target cell holds a module with its functions ends there. The full goal becomes the configuration reached,
// with its assignment and bound, and the cut plan is checked by proofs::check_plan against it; on any failure the plan
// stays whole. Returns the moves cut. With `must_form` (moves that may stop short of the full goal: a greedy run's dead
// end) the plan is rewritten even when the target forms only at its last move, and nullopt says it never formed or the
// check failed; without, such cases return 0.
std::optional<std::size_t> cut_at_formed(const graph::Configuration& robot, const graph::Configuration& target,
                                         const graph::Pose& placement, graph::Configuration& full_goal, PlanResult& pr,
                                         bool must_form = false);

// The plan's detours cut (shorten.hpp), checked again, kept when shorter.
void shorten_formed(const graph::Configuration& robot, Planned& p, const StopFn& stop);

// The target filled cell by cell from the robot as it stands (finish_target), the placement's holders first.
std::optional<Planned> formed_directly(const graph::Configuration& robot, const graph::Configuration& target,
                                       const graph::Pose& placement, const std::vector<graph::ModuleId>& holder,
                                       const graph::Configuration& full_goal);

// The greedy's two base orders toward the full goal, each run's moves up to the target's forming (a dead end
// finished as a target first).
std::optional<Planned> formed_by_greedy(const graph::Configuration& robot, const graph::Configuration& target,
                                        const graph::Pose& placement, const graph::Configuration& full_goal,
                                        const StopFn& stop);

}  // namespace mrs::planning::detail
