// SPDX-License-Identifier: BSD-3-Clause
// The plan JSON of docs/design/formats.md, and the one JSON form of a plan result (json.hpp). Modules are named by the
// start configuration's labels.
#include <cstdint>
#include <string>
#include <vector>

#include "mrs/core/json_reader.hpp"
#include "mrs/graph/json.hpp"
#include "mrs/planning/json.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning {

std::string format_plan(const Plan& plan, const graph::Configuration& start, const graph::Configuration* goal,
                        bool with_bound) {
  const auto label = [&](graph::ModuleId id) { return graph::to_json(start.design().module(id).label).dump(); };
  const auto cell = [](graph::Cell c) { return graph::to_json(c).dump(); };
  // Written by hand so that the key order is that of docs/design/formats.md and each move sits on its own line.
  std::string out = "{\n  \"moves\": [";
  for (std::size_t k = 0; k < plan.moves.size(); ++k) {
    const Move& m = plan.moves[k];
    out += (k == 0 ? "\n    " : ",\n    ");
    out += "{\"module\": " + label(m.module) + ", \"from\": " + cell(m.from) + ", \"to\": " + cell(m.to) +
           ", \"kind\": \"" + to_string(m.kind) + "\"}";
  }
  out += plan.moves.empty() ? "],\n" : "\n  ],\n";
  out += "  \"actions\": [";
  for (std::size_t i = 0; i < plan.actions.size(); ++i) {
    out += (i == 0 ? "" : ", ");
    out += '[';
    out += label(graph::ModuleId{static_cast<std::uint32_t>(i)});
    out += ", ";
    out += std::to_string(plan.actions[i]);
    out += ']';
  }
  out += "],\n  \"placement\": {\"rotation\": [";
  for (std::size_t r = 0; r < 3; ++r) {
    const auto& row = plan.placement.rotation.m[r];
    out += r == 0 ? "[" : ", [";
    out += std::to_string(row[0]);
    out += ", ";
    out += std::to_string(row[1]);
    out += ", ";
    out += std::to_string(row[2]);
    out += "]";
  }
  out += "], \"translation\": ";
  out += cell(plan.placement.translation);
  out += "},\n";
  if (goal != nullptr && plan.assignment.size() == goal->module_count()) {
    out += "  \"assignment\": [";
    for (std::size_t j = 0; j < plan.assignment.size(); ++j) {
      out += j == 0 ? "[" : ", [";
      out += graph::to_json(goal->design().module(graph::ModuleId{static_cast<std::uint32_t>(j)}).label).dump();
      out += ", ";
      out += label(plan.assignment[j]);
      out += "]";
    }
    out += "],\n";
  }
  if (with_bound) out += "  \"lower_bound\": " + std::to_string(plan.lower_bound) + ",\n";
  if (plan.steps) {
    out += "  \"steps\": [";
    for (std::size_t s = 0; s < plan.steps->size(); ++s) {
      out += s == 0 ? "\n    [" : ",\n    [";
      const std::vector<std::size_t>& step = (*plan.steps)[s];
      for (std::size_t j = 0; j < step.size(); ++j) {
        out += j == 0 ? "" : ", ";
        out += std::to_string(step[j]);
      }
      out += "]";
    }
    out += plan.steps->empty() ? "],\n" : "\n  ],\n";
    out += "  \"makespan\": " + std::to_string(plan.steps->size()) + ",\n";
  }
  if (plan.makespan_lower_bound) {
    out += "  \"makespan_lower_bound\": " + std::to_string(*plan.makespan_lower_bound) + ",\n";
  }
  out += std::string("  \"verified\": ") + (plan.verified ? "true" : "false") + "\n}\n";
  return out;
}

Plan parse_plan(std::string_view text, const graph::Configuration& start, const std::string& source,
                const graph::Configuration* goal) {
  const nlohmann::json doc = parse_json(text, source);
  const JsonCursor root(doc, source);
  // The keys of docs/design/formats.md, plus those `mrs plan --json` adds around them (so that its output reads back).
  root.expect_object({"moves", "actions", "placement", "assignment", "lower_bound", "verified", "ratio", "planner",
                      "assignment_method", "placement_method", "seconds", "note", "status", "answered_by", "attempts",
                      // a goal with fewer modules (fewer.hpp): the target's witness and sizes
                      "embedding", "embedding_answer", "fewer_modules",
                      // parallel steps (schedule.hpp)
                      "steps", "makespan", "makespan_lower_bound", "makespan_ratio"});
  const auto find_module = [&](const JsonCursor& c) {
    const graph::ModuleLabel l = graph::label_from_json(c);
    const auto id = start.design().find(l);
    if (!id) c.fail("expected a module id of the start configuration, found " + l.to_string());
    return *id;
  };
  Plan plan;
  const JsonCursor moves = root.at("moves");
  const std::size_t count = moves.expect_array();
  plan.moves.reserve(count);
  for (std::size_t k = 0; k < count; ++k) {
    const JsonCursor m = moves.at(k);
    m.expect_object({"module", "from", "to", "kind"});
    Move move;
    move.module = find_module(m.at("module"));
    move.from = graph::cell_from_json(m.at("from"));
    move.to = graph::cell_from_json(m.at("to"));
    const JsonCursor kind = m.at("kind");
    const std::string k_text = kind.as_string();
    if (k_text == "slide") {
      move.kind = MoveKind::slide;
    } else if (k_text == "convex") {
      move.kind = MoveKind::convex;
    } else {
      kind.fail("expected \"slide\" or \"convex\", found \"" + k_text + "\"");
    }
    plan.moves.push_back(move);
  }
  plan.actions.assign(start.module_count(), 0);
  if (const auto actions = root.find("actions")) {
    std::vector<char> seen(start.module_count(), 0);
    const std::size_t n = actions->expect_array();
    for (std::size_t i = 0; i < n; ++i) {
      const JsonCursor pair = actions->at(i);
      pair.expect_array(2);
      const graph::ModuleId id = find_module(pair.at(std::size_t{0}));
      if (seen[id.index()]) pair.fail("expected each module once in actions");
      seen[id.index()] = 1;
      plan.actions[id.index()] = static_cast<std::size_t>(pair.at(std::size_t{1}).as_integer(0, 1'000'000'000));
    }
  }
  if (const auto lb = root.find("lower_bound")) {
    plan.lower_bound = static_cast<std::size_t>(lb->as_integer(0, 1'000'000'000'000));
  }
  if (const auto pl = root.find("placement")) {
    pl->expect_object({"rotation", "translation"});
    const JsonCursor rot = pl->at("rotation");
    rot.expect_array(3);
    for (std::size_t r = 0; r < 3; ++r) {
      const JsonCursor row = rot.at(r);
      row.expect_array(3);
      for (std::size_t c = 0; c < 3; ++c) {
        plan.placement.rotation.m[r][c] = static_cast<int>(row.at(c).as_integer(-1, 1));
      }
    }
    plan.placement.translation = graph::cell_from_json(pl->at("translation"));
  }
  if (const auto as = root.find("assignment"); as && goal != nullptr && !as->value().is_string()) {
    const std::size_t n = as->expect_array();
    plan.assignment.assign(goal->module_count(), graph::ModuleId{0});
    std::vector<char> seen(goal->module_count(), 0);
    for (std::size_t i = 0; i < n; ++i) {
      const JsonCursor pair = as->at(i);
      pair.expect_array(2);
      const graph::ModuleLabel gl = graph::label_from_json(pair.at(std::size_t{0}));
      const auto gid = goal->design().find(gl);
      if (!gid) pair.at(std::size_t{0}).fail("expected a module id of the goal configuration, found " + gl.to_string());
      if (seen[gid->index()]) pair.fail("expected each goal module once in assignment");
      seen[gid->index()] = 1;
      plan.assignment[gid->index()] = find_module(pair.at(std::size_t{1}));
    }
  }
  // Parallel steps: indices into the moves (each once, no step empty: the step checker judges that), and a stated
  // makespan that must be their count.
  if (const auto st = root.find("steps")) {
    const std::size_t n_steps = st->expect_array();
    plan.steps.emplace();
    plan.steps->reserve(n_steps);
    for (std::size_t s = 0; s < n_steps; ++s) {
      const JsonCursor step = st->at(s);
      const std::size_t size = step.expect_array();
      std::vector<std::size_t> indices;
      indices.reserve(size);
      for (std::size_t j = 0; j < size; ++j) {
        const JsonCursor index = step.at(j);
        if (plan.moves.empty()) index.fail("expected no move index: the plan has no moves");
        indices.push_back(
            static_cast<std::size_t>(index.as_integer(0, static_cast<std::int64_t>(plan.moves.size()) - 1)));
      }
      plan.steps->push_back(std::move(indices));
    }
  }
  if (const auto mk = root.find("makespan")) {
    if (!plan.steps) mk->fail("expected \"steps\" beside \"makespan\"");
    const auto stated = static_cast<std::size_t>(mk->as_integer(0, 1'000'000'000'000));
    if (stated != plan.steps->size()) {
      mk->fail("expected the number of steps, " + std::to_string(plan.steps->size()) + ", found " +
               std::to_string(stated));
    }
  }
  if (const auto mlb = root.find("makespan_lower_bound")) {
    plan.makespan_lower_bound = static_cast<std::size_t>(mlb->as_integer(0, 1'000'000'000'000));
  }
  if (const auto v = root.find("verified")) plan.verified = v->as_bool();
  return plan;
}

double plan_ratio(const PlanResult& r) {
  if (r.status != Status::solved) return 0.0;
  return r.plan.lower_bound == 0 ? (r.plan.moves.empty() ? 1.0 : 0.0)
                                 : static_cast<double>(r.plan.moves.size()) / static_cast<double>(r.plan.lower_bound);
}

nlohmann::ordered_json to_json(const PlanResult& r, const graph::Configuration& start, const graph::Configuration* goal,
                               const std::string& placement_method) {
  const bool solved = r.status == Status::solved;
  Plan shown = r.plan;
  if (r.lower_bound) shown.lower_bound = *r.lower_bound;
  nlohmann::ordered_json out =
      nlohmann::ordered_json::parse(format_plan(shown, start, goal, r.lower_bound.has_value()));
  if (solved) out["ratio"] = plan_ratio(r);
  if (solved && r.plan.steps && r.plan.makespan_lower_bound && *r.plan.makespan_lower_bound > 0) {
    out["makespan_ratio"] =
        static_cast<double>(r.plan.steps->size()) / static_cast<double>(*r.plan.makespan_lower_bound);
  }
  out["status"] = to_string(r.status);
  out["planner"] = to_string(r.planner);
  out["assignment_method"] = to_string(r.assignment);
  out["placement_method"] = placement_method;
  out["seconds"] = r.stats.seconds;
  out["note"] = r.note;
  out["answered_by"] = r.answered_by;
  nlohmann::ordered_json attempts = nlohmann::ordered_json::array();
  for (const PlanAttempt& a : r.attempts) {
    attempts.push_back({{"name", a.name},
                        {"outcome", to_string(a.outcome)},
                        {"moves", a.moves},
                        {"seconds", a.seconds},
                        {"note", a.note}});
  }
  out["attempts"] = std::move(attempts);
  return out;
}

}  // namespace mrs::planning
