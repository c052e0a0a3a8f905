// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Parallel steps (SPEC §5, "Parallel steps"): packing a checked sequential plan into steps of moves executed at
/// once, the makespan's lower bound (the bottleneck assignment), and plan_parallel(), which plans and schedules.
/// Every schedule returned has passed proofs::check_steps; see planning/README.md, "Parallel steps".

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>

#include "mrs/graph/configuration.hpp"
#include "mrs/graph/rotation.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning {

/// Parameters of schedule(); every field has a default.
struct ScheduleParams {
  /// Times the packing may start over after a dead end (a pending move whose module became an articulation point
  /// because later moves ran early); each restart orders the culprits after that move. Beyond it: one move a step.
  std::size_t max_restarts = 64;
  /// Breadth-first searches a step may spend on modules whose removal the local test cannot clear.
  std::size_t searches_per_step = 16;
  std::optional<std::chrono::steady_clock::time_point> deadline;  ///< none: unbounded
};

/// What schedule() did.
struct ScheduleResult {
  /// The input plan with its moves reordered into step order and `steps` set (step k = a run of consecutive move
  /// indices), `makespan_lower_bound` untouched. The reordered move list is itself a valid sequential plan.
  Plan plan;
  std::size_t restarts = 0;  ///< dead ends met and started over from
  /// The longest chain of the dependency graph (before any restart): no packing of this move list takes fewer
  /// steps, whatever connectivity allows. With `makespan` the gap says what connectivity cost.
  std::size_t critical_path = 0;
  bool sequential = false;   ///< true when it fell back to one move a step (a limit, or a failed check)
  double seconds = 0.0;
  std::string note;  ///< why it fell back, if it did
};

/// Packs a sequential plan into parallel steps. Dependencies: a move waits for every earlier move that uses a cell
/// it uses (start, target, a convex transition's corners) or a cell it leans on (its supports or pivot as they are
/// in the sequential replay), and for every earlier move leaning on a cell it uses. A step takes ready moves in
/// list order while the modules that stay remain connected (a local 3×3×3 test, else a breadth-first search).
/// Precondition: `plan` is valid for `start` (e.g. verified). Result checked by proofs::check_steps; on a failed
/// check (a bug) or past the limits, one move a step. Complexity about O(moves + makespan · n).
[[nodiscard]] ScheduleResult schedule(const graph::Configuration& start, const Plan& plan,
                                      const ScheduleParams& params = {});

/// The makespan's lower bound: the bottleneck assignment, the least t such that every goal module (placed by
/// `placement`) can be matched with a distinct function-compatible start module within move_distance t. A module
/// moves at most one cell of move distance per step, so no plan with these placed cells finishes in fewer steps.
/// Nothing when no compatible assignment exists or the module counts differ. Exponential then binary search on t
/// from max(Σ-free row/column minima), each probe a Hopcroft–Karp matching: O(log D · n² ) worst case.
[[nodiscard]] std::optional<std::size_t> bottleneck_bound(const graph::Configuration& start,
                                                          const graph::Configuration& goal,
                                                          const graph::Placement& placement = {});

/// plan(), then schedule() on a solved plan and the bottleneck bound of its placement: the result's plan carries
/// `steps` and `makespan_lower_bound` (both re-checked: verify_labelled() checks the steps too).
[[nodiscard]] PlanResult plan_parallel(const graph::Configuration& start, const graph::Configuration& goal,
                                       const PlanParams& params = {});

}  // namespace mrs::planning
