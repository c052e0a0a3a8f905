// The plan JSON of SPEC §5. Modules are named by the start configuration's labels.
#include <string>

#include "mrs/core/json_reader.hpp"
#include "mrs/graph/json.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning {

std::string format_plan(const Plan& plan, const graph::Configuration& start) {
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
    out += "[" + label(graph::ModuleId{static_cast<std::uint32_t>(i)}) + ", " + std::to_string(plan.actions[i]) + "]";
  }
  out += "],\n  \"lower_bound\": " + std::to_string(plan.lower_bound) + ",\n";
  out += std::string("  \"verified\": ") + (plan.verified ? "true" : "false") + "\n}\n";
  return out;
}

Plan parse_plan(std::string_view text, const graph::Configuration& start, const std::string& source) {
  const nlohmann::json doc = parse_json(text, source);
  const JsonCursor root(doc, source);
  // The keys of SPEC §5, plus those `mrs plan --json` adds around them (so that its output reads back).
  root.expect_object({"moves", "actions", "lower_bound", "verified", "ratio", "planner", "assignment", "seconds",
                      "note", "status"});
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
  if (const auto v = root.find("verified")) plan.verified = v->as_bool();
  return plan;
}

}  // namespace mrs::planning
