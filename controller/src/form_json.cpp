// SPDX-License-Identifier: BSD-3-Clause
// The JSON of a fewer-module form() (controller/include/mrs/controller/form_json.hpp).
#include "mrs/controller/form_json.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <utility>

namespace mrs::controller {

namespace {

nlohmann::ordered_json label(const graph::Configuration& c, graph::ModuleId id) {
  const auto& l = c.design().module(id).label;
  return l.is_number() ? nlohmann::ordered_json(l.number()) : nlohmann::ordered_json(l.to_string());
}

graph::ModuleId nth(std::size_t i) { return graph::ModuleId{static_cast<std::uint32_t>(i)}; }

// The witness of a solved result: target labels to robot labels, and each link's path by robot labels.
nlohmann::ordered_json witness_json(const planning::FewerResult& f, const graph::Configuration& robot,
                                    const graph::Configuration& target) {
  nlohmann::ordered_json mapping = nlohmann::ordered_json::array(), paths = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < f.witness->image.size(); ++i) {
    mapping.push_back({label(target, nth(i)), label(robot, f.witness->image[i])});
  }
  for (const auto& lp : f.witness->paths) {
    nlohmann::ordered_json path = nlohmann::ordered_json::array();
    for (const auto id : lp.path) path.push_back(label(robot, id));
    paths.push_back({label(target, lp.sub_a), label(target, lp.sub_b), std::move(path)});
  }
  return {{"mapping", std::move(mapping)}, {"paths", std::move(paths)}, {"checked", f.witness_checked}};
}

}  // namespace

FormParams form_params_for(const planning::PlanParams& plan) {
  FormParams fp;
  fp.embed = default_form_embed_params();
  fp.embed.seed = plan.seed;
  fp.plan = plan;
  return fp;
}

nlohmann::ordered_json fewer_json(const FormResult& result, const graph::Configuration& robot,
                                  const graph::Configuration& target) {
  if (!result.fewer_result) throw std::logic_error("controller::fewer_json: not a fewer-module result");
  const planning::FewerResult& f = *result.fewer_result;
  const bool solved = f.status == planning::Status::solved;
  const std::size_t moves = f.plan.plan.moves.size();
  planning::Plan shown = f.plan.plan;
  shown.placement = f.placement;
  nlohmann::ordered_json out = nlohmann::ordered_json::parse(planning::format_plan(shown, robot, nullptr, false));
  out.erase("assignment");
  out.erase("lower_bound");
  out.erase("verified");
  nlohmann::ordered_json assignment = nlohmann::ordered_json::array();
  if (solved) {
    for (std::size_t i = 0; i < f.target_assignment.size(); ++i) {
      assignment.push_back({label(target, nth(i)), label(robot, f.target_assignment[i])});
    }
  }
  out["assignment"] = std::move(assignment);
  if (f.lower_bound) out["lower_bound"] = *f.lower_bound;
  out["verified"] = solved && f.plan.plan.verified && f.witness_checked;
  if (solved) {
    const double ratio = *f.lower_bound == 0 ? (moves == 0 ? 1.0 : 0.0)
                                             : static_cast<double>(moves) / static_cast<double>(*f.lower_bound);
    out["ratio"] = ratio;
    out["embedding"] = witness_json(f, robot, target);
  }
  out["status"] = planning::to_string(f.status);
  out["fewer_modules"] = {{"robot", robot.module_count()},
                          {"target", target.module_count()},
                          {"already_embedded", f.already_embedded},
                          {"placements_tried", f.placements_tried}};
  out["embedding_answer"] = result.embedding ? nlohmann::ordered_json(embedding::to_string(result.embedding->answer))
                                             : nlohmann::ordered_json();
  out["planner"] = planning::to_string(f.plan.planner);
  out["seconds"] = f.seconds + (result.embedding ? result.embedding->stats.seconds : 0.0);
  out["note"] = result.note;
  out["answered_by"] = f.already_embedded ? std::string("embedding") : f.plan.answered_by;
  return out;
}

}  // namespace mrs::controller
