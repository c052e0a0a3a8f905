// SPDX-License-Identifier: BSD-3-Clause
// Readable and JSON views of a mission result. Nothing here computes: it prints what run_mission recorded.
#include <fmt/format.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "mrs/controller/mission.hpp"

namespace mrs::controller {

std::string format_period(const PeriodRecord& period) {
  std::vector<std::string> parts;
  if (period.readings > 0) {
    parts.push_back(fmt::format("{} readings, {} stored ({} of {} bits)", period.readings, period.stored,
                                period.bits.thesis, period.bits.raw));
  }
  if (period.decision) {
    std::string d = fmt::format("decision E{} (G", *period.decision + 1);
    for (const double g : period.strengths) d += fmt::format(" {:.3f}", g);
    parts.push_back(d + ")");
  }
  std::string shape = period.morphology;
  if (period.transition) {
    const TransitionRecord& t = *period.transition;
    shape += fmt::format(
        " [{} -> {}: embedding {}, {}{} moves (lower bound {}), {} cliques, {} packets, {} actions, "
        "{:.1f} units{}]",
        t.from, t.to, t.embedding_asked ? embedding::to_string(t.embedding_answer) : "not asked",
        t.formed_by_embedding ? "formed in place, " : (t.fewer ? "fewer modules, " : ""), t.moves, t.lower_bound,
        t.cliques, t.packets, t.actions, t.energy_consumed, t.executed ? "" : ", NOT EXECUTED");
  }
  parts.push_back(shape);
  parts.push_back(fmt::format("residual {:.1f} (min {:.2f})", period.residual_total, period.residual_min));
  std::string line = fmt::format("period {}: ", period.index);
  for (std::size_t i = 0; i < parts.size(); ++i) line += (i == 0 ? "" : ", ") + parts[i];
  return line;
}

namespace {

nlohmann::json bits_json(const decision::MethodBits& b) {
  return {{"raw", b.raw}, {"thesis", b.thesis}, {"lec", b.lec}, {"deadband", b.deadband}, {"pmc_mr", b.pmc_mr}};
}

nlohmann::json transition_json(const TransitionRecord& t, const std::vector<std::string>& labels) {
  nlohmann::json j{{"from", t.from},
                   {"to", t.to},
                   {"executed", t.executed},
                   {"assignment", t.assignment},
                   {"planner", t.planner},
                   {"moves", t.moves},
                   {"lower_bound", t.lower_bound},
                   {"plan_checked", t.plan_checked},
                   {"formed_by_embedding", t.formed_by_embedding},
                   {"fewer_modules", t.fewer},
                   {"target_witness", t.target_witness.has_value()},
                   {"cliques", t.cliques},
                   {"clique_fallback", t.clique_fallback},
                   {"clusters_checked", t.clusters_checked},
                   {"packets", t.packets},
                   {"actions", t.actions},
                   {"energy_consumed", t.energy_consumed}};
  if (t.embedding_asked) {
    j["embedding"] = {{"answer", embedding::to_string(t.embedding_answer)},
                      {"algorithm", t.embedding_algorithm},
                      {"checked", t.embedding_checked},
                      {"note", t.embedding_note},
                      {"nodes", t.embedding_stats.nodes},
                      {"seconds", t.embedding_stats.seconds}};
  } else {
    j["embedding"] = nullptr;
  }
  nlohmann::json modules = nlohmann::json::array();
  for (std::size_t i = 0; i < t.module_sent.size(); ++i) {
    modules.push_back({{"module", labels[i]},
                       {"sent", t.module_sent[i]},
                       {"actions", t.module_actions[i]},
                       {"consumed", t.module_consumed[i]}});
  }
  j["modules"] = std::move(modules);
  return j;
}

}  // namespace

std::string mission_json(const MissionResult& result) {
  nlohmann::json j{{"mission", result.mission},          {"modules", result.modules},
                   {"status", to_string(result.status)}, {"note", result.note},
                   {"verified", result.verified},        {"certificates_checked", result.certificates_checked},
                   {"failures", result.failures}};
  j["stopped_module"] = result.stopped_module ? nlohmann::json(*result.stopped_module) : nlohmann::json(nullptr);
  j["stopped_period"] = result.stopped_period ? nlohmann::json(*result.stopped_period) : nlohmann::json(nullptr);
  nlohmann::json periods = nlohmann::json::array();
  for (const PeriodRecord& p : result.periods) {
    nlohmann::json pj{{"period", p.index},
                      {"readings", p.readings},
                      {"stored", p.stored},
                      {"weight_sum", p.weight_sum},
                      {"bits", bits_json(p.bits)},
                      {"morphology", p.morphology},
                      {"residual_total", p.residual_total},
                      {"residual_min", p.residual_min}};
    pj["decision"] = p.decision ? nlohmann::json(*p.decision) : nlohmann::json(nullptr);
    pj["strengths"] = p.strengths;
    pj["event_votes"] = p.event_votes;
    pj["transition"] = p.transition ? transition_json(*p.transition, result.labels) : nlohmann::json(nullptr);
    periods.push_back(std::move(pj));
  }
  j["periods"] = std::move(periods);
  nlohmann::json energy = nlohmann::json::array();
  for (std::size_t i = 0; i < result.labels.size(); ++i) {
    energy.push_back(
        {{"module", result.labels[i]}, {"initial", result.initial_energy[i]}, {"residual", result.residual_energy[i]}});
  }
  j["energy"] = std::move(energy);
  return j.dump(2) + "\n";
}

}  // namespace mrs::controller
