// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The independent checker of parallel steps (docs/design/moves.md, "Parallel steps"). A step is a set of moves of
/// distinct modules executed at once; this checker replays the steps on the start configuration and judges each one
/// under the stated model. It shares no code with planning/ (docs/style.md rule 8) and none with the sequential checker
/// either, beyond the move type PlanStep: the sequential order of the same moves is judged by check_plan().

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "mrs/graph/configuration.hpp"
#include "mrs/proofs/plan_checker.hpp"

namespace mrs::proofs {

/// The verdict: ok, or the first violated condition with the 0-based index of the offending step (none when the
/// failure is about the step list as a whole: an index missing or repeated, a final cell).
struct StepCheckResult {
  bool ok = false;
  std::optional<std::size_t> failed_step;
  std::string reason;
  explicit operator bool() const { return ok; }
};

/// Checks `steps` (each a list of indices into `moves`) as a parallel execution of `moves` from `start`:
/// - every move index appears in exactly one step, and no step is empty;
/// - within a step the modules are distinct, and for every move, in the configuration at the step's start: the
///   module sits on `from`, `to` is empty, and the move is a legal slide or convex transition of the stated kind
///   whose supports (a slide's a + n and a + d + n) or pivot (a convex transition's a + n) hold modules that do not
///   move in this step;
/// - the cells a move uses (from, to, and for a convex transition the corner a + d, of every decomposition that
///   is legal) are disjoint from the cells of every other move of the step; two moves that exchange their cells
///   (a swap) are named as such;
/// - the modules that do not move are connected, and so is the whole configuration after the step;
/// - at the end every module stands where the moves, replayed in their listed order, leave it (so the steps and
///   the sequential plan agree on the final configuration; check_plan judges that order and the goal).
/// A convex transition whose two decompositions (d, n) and (n, d) are both legal counts both corners as used:
/// conservative, never accepting a step that could collide. Preconditions: none (bad indices are failures).
/// Complexity O(moves + steps · n) expected: two breadth-first searches over the modules per step.
[[nodiscard]] StepCheckResult check_steps(const graph::Configuration& start, const std::vector<PlanStep>& moves,
                                          const std::vector<std::vector<std::size_t>>& steps);

}  // namespace mrs::proofs
