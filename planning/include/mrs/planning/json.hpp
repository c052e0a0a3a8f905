// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The one JSON form of a plan result (docs/cli.md, `mrs plan --json`), used by the tool and by the Python package
/// (`PlanResult.json()`). Opt-in, as graph/json.hpp and embedding/json.hpp: including it brings nlohmann/json in;
/// plan.hpp does not need it.

#include <string>

#include <nlohmann/json.hpp>

#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning {

/// Moves per lower-bound move of a solved result (1 for an empty plan against a bound of 0, 0 for a non-empty one
/// against a bound of 0, and 0 when unsolved).
[[nodiscard]] double plan_ratio(const PlanResult& result);

/// `result` as a JSON object: format_plan's keys (the plan's bound being the result's, stated when it was
/// computed), then "ratio" and, for a parallel plan with a positive makespan bound, "makespan_ratio" (solved only),
/// "status", "planner", "assignment_method", "placement_method" (`placement_method`, the name the caller asked
/// for), "seconds", "note", "answered_by" and "attempts" ([{"name", "outcome", "moves", "seconds", "note"}, ...]).
/// Preconditions: `start` (and `goal` when given) are the configurations `result` was planned on. O(moves).
[[nodiscard]] nlohmann::ordered_json to_json(const PlanResult& result, const graph::Configuration& start,
                                             const graph::Configuration* goal, const std::string& placement_method);

}  // namespace mrs::planning
