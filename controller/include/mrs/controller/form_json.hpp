// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The JSON of a form() into a goal with fewer modules (docs/design/planning.md "Goals with fewer modules"): what
/// `mrs plan ROBOT TARGET --json` prints and `mrs.plan(robot, target).json()` returns, written once here.

#include <nlohmann/json.hpp>

#include "mrs/controller/form.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::controller {

/// The FormParams `mrs plan` uses for `plan`: the default embedding limits (default_form_embed_params) with the
/// plan's seed, and the plan's parameters (its deadline included).
[[nodiscard]] FormParams form_params_for(const planning::PlanParams& plan);

/// The plan JSON of docs/design/formats.md for a fewer-module form() (`result.fewer_result` present): the robot's
/// moves and the target's placement, then `assignment` (target label -> robot label, when solved), `lower_bound`
/// (when computed), `verified` (the plan checked and the witness checked), `ratio`, `embedding` (the witness into
/// the final configuration: mapping, paths, checked; when solved), `status`, `fewer_modules` (robot, target,
/// already_embedded, placements_tried), `embedding_answer` (null when not asked), `planner`, `seconds` (plan and
/// embedding question), `note`, `answered_by` ("embedding" when already embedded). Modules are named by their labels.
/// Throws std::logic_error when `result` is not a fewer-module result.
[[nodiscard]] nlohmann::ordered_json fewer_json(const FormResult& result, const graph::Configuration& robot,
                                                const graph::Configuration& target);

}  // namespace mrs::controller
