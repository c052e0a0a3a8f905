// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The embedding as the backend of planning (docs/design/planning.md, docs/design/controller.md): form a goal
/// morphology from the current configuration by first asking the embedding layer whether the goal's design already
/// embeds in it (a topological minor, docs/design/embedding.md), then handing its witness to planning as data
/// (PlanParams::witness). Planning itself never calls the embedding layer; this is the layer above both, used by the
/// mission loop and by `mrs plan`. Nothing is decided twice: one embedding question per call, its witness reused.

#include <optional>
#include <string>

#include "mrs/embedding/embed.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/planning/fewer.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::controller {

/// Parameters; every field has a default.
struct FormParams {
  /// Ask the embedding question first. Off: equal-size goals are planned with the minimum-cost assignment (an
  /// Assignment::embedding request then falls back, said in the note) and fewer-module goals are always planned.
  bool ask_embedding = true;
  /// The limits of that question (200,000 nodes and embed_seconds keep it well under a second at thousands of
  /// modules). Its deadline is set by form(): see embed_seconds.
  embedding::EmbedParams embed;
  /// The question's time: at most this, and at most a tenth of what is left of plan.deadline.
  double embed_seconds = 0.5;
  /// The planner. Equal-size goals: plan() with these parameters, the witness given when assignment is
  /// Assignment::embedding. Fewer-module goals: plan_fewer(), which answers zero moves with the witness.
  planning::PlanParams plan;
};

/// What form() did: the embedding answer it asked for, and the plan.
struct FormResult {
  planning::Status status = planning::Status::failed;
  bool fewer = false;  ///< the goal has fewer modules than the current configuration (plan_fewer() ran)
  /// The answer to "does the goal's design embed in the current configuration?" (when asked); a yes's witness
  /// was accepted by proofs::check_embedding inside embedding::decide.
  std::optional<embedding::EmbedResult> embedding;
  /// Equal-size goals: plan()'s result. Fewer-module goals: the plan to the full goal (fewer->plan).
  planning::PlanResult plan;
  /// Fewer-module goals: placement, target assignment, the checked witness into the final configuration, the
  /// lower bound; already_embedded when the embedding's yes made it zero moves.
  std::optional<planning::FewerResult> fewer_result;
  std::string note;
};

/// Default limits of the embedding question asked before planning: 200,000 nodes (and FormParams::embed_seconds).
[[nodiscard]] embedding::EmbedParams default_form_embed_params();

/// Forms `goal` from `current`: the embedding question (when asked), then planning::plan (equal module counts)
/// or planning::plan_fewer (fewer modules in the goal), the witness passed as data. Throws what those throw
/// (mrs::InputError for a goal with more modules, disconnected inputs, links that are not face adjacencies).
[[nodiscard]] FormResult form(const graph::Configuration& current, const graph::Configuration& goal,
                              const FormParams& params = {});

}  // namespace mrs::controller
