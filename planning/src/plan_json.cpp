// SPDX-License-Identifier: BSD-3-Clause
// The plan JSON of SPEC §5. Modules are named by the start configuration's labels.
#include <string>

#include "mrs/core/json_reader.hpp"
#include "mrs/graph/json.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning {

std::string format_plan(const Plan& plan, const graph::Configuration& start, const graph::Configuration* goal,
                        bool with_bound) {
  const auto label = [&](graph::ModuleId id) { return graph::to_json(start.design().module(id).label).dump(); };
  const auto cell = [](graph::Cell c) { return graph::to_json(c).dump(); };
  // Written by hand so that the key order is the SPEC's and each move sits on its own line.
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
  out += std::string("  \"verified\": ") + (plan.verified ? "true" : "false") + "\n}\n";
  return out;
}

Plan parse_plan(std::string_view text, const graph::Configuration& start, const std::string& source,
                const graph::Configuration* goal) {
  const nlohmann::json doc = parse_json(text, source);
  const JsonCursor root(doc, source);
  // The keys of SPEC §5, plus those `mrs plan --json` adds around them (so that its output reads back).
  root.expect_object({"moves", "actions", "placement", "assignment", "lower_bound", "verified", "ratio", "planner",
                      "assignment_method", "placement_method", "seconds", "note", "status", "answered_by", "attempts",
                      // a goal with fewer modules (fewer.hpp): the target's witness and sizes
                      "embedding", "embedding_answer", "fewer_modules"});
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
  if (const auto v = root.find("verified")) plan.verified = v->as_bool();
  return plan;
}

}  // namespace mrs::planning
