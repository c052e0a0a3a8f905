// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The independent checker of reconfiguration plans (docs/design/moves.md). It replays a move list on the start
/// configuration in the sliding-cube model and checks every step; it shares no code with planning/ (docs/style.md rule
/// 8), so that a planner bug cannot hide behind a checker bug.

#include <chrono>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mrs/core/deadline.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/graph/rotation.hpp"

namespace mrs::proofs {

/// The two moves of the sliding-cube model. With unit lattice vectors d ⊥ n and the module at a:
/// a slide goes to a + d when a + d is empty and a + n and a + d + n hold modules; a convex transition goes to
/// a + d + n when a + n holds a module (the pivot) and a + d and a + d + n are empty.
enum class StepKind { slide, convex };

/// One stated move: module (an id of the start configuration) from cell `from` to cell `to`.
struct PlanStep {
  graph::ModuleId module;
  graph::Cell from;
  graph::Cell to;
  StepKind kind = StepKind::slide;
  friend bool operator==(const PlanStep&, const PlanStep&) = default;
};

/// The verdict: ok, or the first violated condition, with the 0-based index of the offending step (none when
/// the failure is about the whole plan: final cells, action counts).
struct PlanCheckResult {
  bool ok = false;
  std::optional<std::size_t> failed_step;
  std::string reason;
  /// True when a deadline stopped the check before it decided (ok is false then, and nothing is claimed).
  bool stopped = false;
  explicit operator bool() const { return ok; }
};

/// Checks a plan against the original start and goal configurations:
/// - start and goal have the same module count, and each is connected;
/// - for every step in order: the module exists and sits on `from`; `to` is empty; the step is a legal slide or
///   convex transition of the stated kind (the moving module itself never counts as a support); the other modules
///   are connected without the moving one (it is not an articulation point); the configuration is connected
///   after the step;
/// - the final set of occupied cells equals the goal's set of cells (which module ends where is free);
/// - `stated_actions`, when given, has one entry per start module, equal to the number of its steps.
/// Complexity O(n + steps · n) worst case: each step's articulation test is local (the 3×3×3 block around the
/// moving module) when that decides it and a breadth-first search over all modules otherwise; exact either way.
[[nodiscard]] PlanCheckResult check_plan(const graph::Configuration& start, const graph::Configuration& goal,
                                         const std::vector<PlanStep>& steps,
                                         const std::optional<std::vector<std::size_t>>& stated_actions = std::nullopt);

/// The labelled check (docs/design/planning.md): as above, with the goal given as designed (unplaced) and where it is
/// built:
/// - `placement` maps every goal cell c to placement.apply(c); its rotation must be one of the 24 proper lattice
///   rotations (checked: a signed permutation matrix of determinant +1);
/// - `assignment` names, per goal module id, the start module that takes its place: a bijection onto the start's
///   modules;
/// - at the end, every goal module's placed cell holds exactly the module assigned to it, and that module's
///   functions subsume the goal module's (functions are hardware: a plain module on a `sense` cell is rejected).
/// The step checks are those of the unlabelled check. Complexity O(n + steps · n).
[[nodiscard]] PlanCheckResult check_plan(const graph::Configuration& start, const graph::Configuration& goal,
                                         const graph::Pose& placement, const std::vector<graph::ModuleId>& assignment,
                                         const std::vector<PlanStep>& steps,
                                         const std::optional<std::vector<std::size_t>>& stated_actions = std::nullopt);

/// The labelled check, giving up once `deadline` expires (polled every few hundred steps): then ok is false and
/// `stopped` is set. A check that finishes in time is the same as above.
[[nodiscard]] PlanCheckResult check_plan(const graph::Configuration& start, const graph::Configuration& goal,
                                         const graph::Pose& placement, const std::vector<graph::ModuleId>& assignment,
                                         const std::vector<PlanStep>& steps,
                                         const std::optional<std::vector<std::size_t>>& stated_actions,
                                         const mrs::Deadline& deadline);

}  // namespace mrs::proofs
