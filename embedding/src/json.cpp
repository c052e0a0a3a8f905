// SPDX-License-Identifier: BSD-3-Clause
// EmbedResult -> JSON. Labels go through graph's own conversion, so designs and results spell ids alike.
#include "mrs/embedding/json.hpp"

#include "mrs/graph/json.hpp"
#include "mrs/proofs/answer_json.hpp"

namespace mrs::embedding {
namespace {

using nlohmann::ordered_json;

ordered_json label(const graph::Design& design, graph::ModuleId id) {
  return ordered_json(graph::to_json(design.module(id).label));
}

ordered_json fset_json(const FsetStageStats& f) {
  return {{"sample", f.sample},
          {"training_sub_modules", f.training_sub_modules},
          {"training_super_modules", f.training_super_modules},
          {"training_messages", f.training_messages},
          {"training_seconds", f.training_seconds},
          {"candidates", f.candidates},
          {"first_candidate_succeeded", f.first_candidate_succeeded},
          {"formation_iterations", f.formation_iterations},
          {"formation_messages", f.formation_messages},
          {"formation_seconds", f.formation_seconds}};
}

}  // namespace

ordered_json to_json(const graph::Design& sub, const graph::Design& super, const EmbedResult& r) {
  ordered_json out;
  out["embeds"] = r.answer == Answer::yes  ? ordered_json(true)
                  : r.answer == Answer::no ? ordered_json(false)
                                           : ordered_json(nullptr);
  out["algorithm"] = to_string(r.algorithm);
  out["stage"] = to_string(r.stage);
  ordered_json mapping = ordered_json::array();
  ordered_json paths = ordered_json::array();
  if (r.witness) {
    for (std::size_t i = 0; i < r.witness->image.size(); ++i) {
      const graph::ModuleId m{static_cast<std::uint32_t>(i)};
      mapping.push_back({label(sub, m), label(super, r.witness->image[i])});
    }
    for (const auto& lp : r.witness->paths) {
      ordered_json along = ordered_json::array();
      for (const auto v : lp.path) along.push_back(label(super, v));
      paths.push_back({label(sub, lp.sub_a), label(sub, lp.sub_b), along});
    }
  }
  out["mapping"] = mapping;
  out["paths"] = paths;
  out["verified"] = r.witness.has_value();  // decide() returns a witness only after the checker accepted it
  out["stats"] = {{"iterations", r.stats.iterations}, {"messages", r.stats.messages},
                  {"energy", r.stats.energy},         {"seconds", r.stats.seconds},
                  {"nodes", r.stats.nodes},           {"placement_trials", r.stats.placement_trials},
                  {"stage", to_string(r.stage)}};
  if (r.stats.fset) out["stats"]["fset"] = fset_json(*r.stats.fset);
  out["exact"] = r.exact;
  out["note"] = r.note;
  if (r.answer == Answer::no) {
    // Every no names its refutation (docs/design/embedding.md, "Certificates of no"), or says why it has none.
    if (r.certificate) {
      out["certificate"] = proofs::to_json(sub, super, *r.certificate);
    } else {
      out["certificate"] = nullptr;
      out["certificate_missing"] = r.certificate_missing;
    }
  }
  return out;
}

}  // namespace mrs::embedding
