// SPDX-License-Identifier: BSD-3-Clause
// form(): the embedding question first, its witness to planning as data (controller/include/mrs/controller/form.hpp).
#include "mrs/controller/form.hpp"

namespace mrs::controller {

embedding::EmbedParams default_form_embed_params() {
  embedding::EmbedParams p;
  p.node_limit = 200'000;
  return p;
}

FormResult form(const graph::Configuration& current, const graph::Configuration& goal, const FormParams& params) {
  FormResult out;
  out.fewer = goal.module_count() < current.module_count();
  planning::PlanParams pp = params.plan;
  pp.witness.reset();
  // Equal sizes: the witness only matters when the caller asked for the embedding's roles.
  const bool wanted = out.fewer || pp.assignment == planning::Assignment::embedding;
  if (params.ask_embedding && wanted && goal.module_count() <= current.module_count()) {
    embedding::EmbedParams ep = params.embed;
    // The question gets at most embed_seconds and a tenth of what is left of the caller's deadline (planning
    // keeps the rest: the deadline is one point in time for both).
    ep.deadline = params.plan.deadline.share(0.1).capped(params.embed_seconds);
    out.embedding = embedding::decide(goal.design(), current.design(), ep);
    if (out.embedding->answer == embedding::Answer::yes) pp.witness = out.embedding->witness;
    out.note = "embedding " + embedding::to_string(out.embedding->answer) + " (" +
               embedding::to_string(out.embedding->algorithm) + ", " + embedding::to_string(out.embedding->stage) + ")";
  }
  const auto add = [&](const std::string& text) {
    if (!text.empty()) out.note += (out.note.empty() ? "" : "; ") + text;
  };
  if (out.fewer) {
    planning::FewerResult f = planning::plan_fewer(current, goal, pp);
    out.status = f.status;
    out.plan = f.plan;
    add(f.note);
    out.fewer_result = std::move(f);
  } else {
    out.plan = planning::plan(current, goal, pp);
    out.status = out.plan.status;
    add(out.plan.note);
  }
  return out;
}

}  // namespace mrs::controller
