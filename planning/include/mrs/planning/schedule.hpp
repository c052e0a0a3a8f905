// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Parallel steps (docs/design/planning.md, "Parallel steps"): packing a checked sequential plan into steps of moves
/// executed at once, the makespan's lower bound (the bottleneck assignment), and plan_parallel(), which plans and
/// schedules. Every schedule returned has passed proofs::check_steps; see planning/README.md, "Parallel steps".

#include <chrono>
#include <cstddef>
#include <cstdint>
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
  mrs::Deadline deadline;  ///< when to give up (default: never)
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
  bool sequential = false;  ///< true when it fell back to one move a step (a limit, or a failed check)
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
                                                          const graph::Pose& placement = {});

/// How plan_fronts() steers its modules.
struct FrontParams {
  /// nearest: every module down the field of the nearest open hole of its kind; assigned: every step, the modules
  /// matched to the holes (per kind, least sum of distance^power over surface distances), each down its own hole's.
  /// claimed: every step, per kind, the holes claimed greedily by their nearest modules, in `claim_rounds` rounds of
  /// one field each (the holes still unclaimed), each claiming module down its round's field.
  enum class Targets { nearest, assigned, claimed };
  Targets targets = Targets::assigned;
  int power = 3;  ///< the matching's cost is distance^power + distance (clamped to 1..6)
  /// Ties among modules as far from their holes: by id (0), else by a hash of the id and this seed.
  std::uint64_t seed = 0;
  /// With assigned targets: a hole's field also starts from the other empty goal cells of its kind, each with its
  /// distance to the hole through empty goal cells as a head start, so that a module whose hole is in mid-air (not
  /// reachable until a neighbour is filled) heads for the fillable hole that leads to it, and fills it.
  bool through_holes = false;
  /// When nonzero: stop (walled in, the steps made returned for plan_parallel() to finish) once the last
  /// `stall_window` steps settled fewer than `stall_settled` modules together. The fronts settle most modules in their
  /// first steps, then a long tail moves modules round the few holes left (4000 modules, nearest holes: 540 of 1704
  /// left after 30 steps, 212 after 100, walled in at 121 with 192); the rest goes faster planned and packed.
  std::size_t stall_window = 0;
  std::size_t stall_settled = 0;
  std::size_t claim_rounds = 4;  ///< with claimed targets
  /// Per step, at most this many moves whose module's neighbours are not joined around it get a breadth-first
  /// search for the connectivity of the modules that stay (the others wait a step). At 4000 modules 16 left some 300
  /// such moves waiting every step (the fronts walled in after 301 steps with 192 modules to go); unbounded, 121.
  std::size_t connectivity_searches = 16;
};
struct FrontPlan {
  Plan plan;                  ///< the moves and steps made (all of them when `complete`)
  bool complete = false;      ///< true when every goal cell is filled: then `assignment` is set
  std::size_t unsettled = 0;  ///< modules not yet on a goal cell of their kind when it stopped
};
/// A native parallel planner that moves whole fronts: per step, every module not yet on a goal cell of its own
/// functions takes one move down a distance field towards its hole (with assigned targets, the default: the hole the
/// step's matching gives it, else the nearest unfilled goal cell of its kind), as many at once as the step rules allow
/// (planning/README.md, "Parallel steps"). Modules already placed never move, so it can be walled in: then it
/// returns the steps it made (`complete` false), which plan_parallel() finishes with plan() and schedule(). Past
/// `max_steps` steps (never more than 200 + 8n) or the deadline: nothing. Nothing when the start's and the goal's
/// function sets do not match one for one. The plan (moves in step order, steps, actions, placement, assignment) is
/// not checked here: plan_parallel() checks it. O(makespan · (volume of the box + n)) with nearest holes, times the
/// number of holes with assigned targets, times `claim_rounds` with claimed targets (plus the connectivity searches,
/// O(n) each). With `stall_window`, it also stops walled in when the fronts settle too few modules.
[[nodiscard]] std::optional<FrontPlan> plan_fronts(const graph::Configuration& start, const graph::Configuration& goal,
                                                   const graph::Pose& placement, const mrs::Deadline& deadline = {},
                                                   std::size_t max_steps = SIZE_MAX, const FrontParams& params = {});

/// plan(), then schedule() on a solved plan and plan_fronts() on its placement (up to 300 modules 16 variants, up to
/// 150 28, forwards and backwards from the placed goal, each complete one re-packed by schedule() when that takes
/// fewer steps, the best kept; up to 1000 one; up to 4000 one with claimed holes, stopped when it stalls; a walled-in
/// one finished by plan() and re-packed whole), keeping the
/// checked one with fewer steps (ties: fewer moves), and the bottleneck bound of its placement: the result's plan
/// carries `steps` and `makespan_lower_bound` (re-checked: verify_labelled() checks the steps too). With
/// Placement::overlap up to 150 modules, the fronts also run at up to 2 other best-overlap translations with fewer
/// layers (planning/README.md, "A placement for the fronts"); a plan kept there states both bounds (`lower_bound`,
/// `makespan_lower_bound`, and the result's `lower_bound`) for that placement.
[[nodiscard]] PlanResult plan_parallel(const graph::Configuration& start, const graph::Configuration& goal,
                                       const PlanParams& params = {});

}  // namespace mrs::planning
