// SPDX-License-Identifier: BSD-3-Clause
// Pathfinder / WebVis scenarios (.scen). The reader follows WebVis' own: the header ends at the first blank line,
// spaces are dropped, `//` starts a comment, and blank lines separate blocks (groups, modules, then one block of
// moves per step). It is stricter where WebVis guesses: every number must be an integer, every group and module id
// must be defined once, every move must displace its module by one cell along one or two axes, and each message
// names the line.
#include <fmt/format.h>

#include <algorithm>
#include <charconv>
#include <map>
#include <unordered_map>
#include <unordered_set>

#include "mrs/core/error.hpp"
#include "mrs/graph/exchange.hpp"
#include "mrs/graph/io.hpp"

namespace mrs::graph {
namespace {

constexpr std::int64_t kCoordinateLimit = std::int64_t{1} << 20;

struct Line {
  std::size_t number = 0;  // 1-based
  std::string text;        // without spaces, tabs and comment
};

std::string where(std::size_t line) { return fmt::format("line {}", line); }

// The comma-separated integers of a line, exactly `count` of them, each within [lo, hi].
std::vector<std::int64_t> integers(const Line& line, std::size_t count, const std::string& source, const char* what,
                                   std::int64_t lo, std::int64_t hi) {
  std::vector<std::int64_t> values;
  std::size_t at = 0;
  const std::string& t = line.text;
  while (at <= t.size()) {
    const std::size_t comma = std::min(t.find(',', at), t.size());
    const std::string_view field(t.data() + at, comma - at);
    std::int64_t v = 0;
    const auto [end, error] = std::from_chars(field.data(), field.data() + field.size(), v);
    if (field.empty() || error != std::errc() || end != field.data() + field.size()) {
      throw InputError(
          source, where(line.number),
          fmt::format("expected {} ({} comma-separated integers), got '{}'", what, count, field.substr(0, 40)));
    }
    if (v < lo || v > hi) {
      throw InputError(source, where(line.number),
                       fmt::format("expected values from {} to {} in {}, got {}", lo, hi, what, v));
    }
    values.push_back(v);
    at = comma + 1;
    if (values.size() > count) break;
  }
  if (values.size() != count) {
    throw InputError(source, where(line.number),
                     fmt::format("expected {} ({} comma-separated integers), got {}", what, count, values.size()));
  }
  return values;
}

// The header's three lines checked; the rest as blocks of lines separated by blank lines, with spaces, tabs and
// comments removed.
std::vector<std::vector<Line>> blocks_of(const std::vector<std::string>& raw, const std::string& source) {
  if (raw.size() < 4)
    throw InputError(source, "",
                     "expected a scenario: a name, a description, CUBE, a blank line, then groups and modules");
  if (raw[2] != "CUBE") {
    throw InputError(source, where(3),
                     fmt::format("expected the module type CUBE (sliding cubes), got '{}'", raw[2].substr(0, 40)));
  }
  if (!raw[3].empty()) throw InputError(source, where(4), "expected a blank line after the three header lines");
  std::vector<std::vector<Line>> blocks;
  bool in_block = false;
  for (std::size_t i = 4; i < raw.size(); ++i) {
    std::string t;
    const std::size_t comment = raw[i].find("//");
    for (const char c : std::string_view(raw[i]).substr(0, comment))
      if (c != ' ' && c != '\t') t += c;
    if (t.empty()) {
      in_block = false;
      continue;
    }
    if (!in_block) blocks.emplace_back();
    in_block = true;
    blocks.back().push_back({i + 1, std::move(t)});
  }
  if (blocks.size() < 2) throw InputError(source, "", "expected a block of group lines and a block of module lines");
  return blocks;
}

// The group lines 'id, r, g, b, size': each group's colour by id.
std::map<std::int64_t, Rgb> groups_of(const std::vector<Line>& block, const std::string& source) {
  std::map<std::int64_t, Rgb> groups;
  for (const Line& line : block) {
    if (line.text[0] == '*') throw InputError(source, where(line.number), "expected a group line 'id, r, g, b, size'");
    const auto v = integers(line, 5, source, "a group 'id, r, g, b, size'", -kCoordinateLimit, kCoordinateLimit);
    for (int k = 1; k <= 3; ++k)
      if (v[k] < 0 || v[k] > 255)
        throw InputError(source, where(line.number), "expected colour channels from 0 to 255");
    if (v[4] < 1 || v[4] > 100) throw InputError(source, where(line.number), "expected a group size from 1 to 100");
    if (!groups.emplace(v[0], Rgb{static_cast<int>(v[1]), static_cast<int>(v[2]), static_cast<int>(v[3])}).second) {
      throw InputError(source, where(line.number), fmt::format("expected a new group id, {} is defined above", v[0]));
    }
  }
  return groups;
}

// The module lines 'id, group, x, y, z': the modules, their ids and which line holds each cell.
std::vector<Module> modules_of(const std::vector<Line>& block, const std::map<std::int64_t, Rgb>& groups,
                               const std::string& source, std::unordered_map<std::int64_t, ModuleId>& by_id,
                               std::unordered_map<Cell, std::size_t, CellHash>& at_cell) {
  std::vector<Module> modules;
  for (const Line& line : block) {
    if (modules.size() >= kMaxModules)
      throw InputError(source, where(line.number), fmt::format("expected at most {} modules", kMaxModules));
    if (line.text[0] == '*')
      throw InputError(source, where(line.number), "expected a module line 'id, group, x, y, z'");
    const auto v = integers(line, 5, source, "a module 'id, group, x, y, z'", -kCoordinateLimit, kCoordinateLimit);
    if (v[0] < 0) throw InputError(source, where(line.number), "expected a non-negative module id");
    const auto group = groups.find(v[1]);
    if (group == groups.end())
      throw InputError(source, where(line.number), fmt::format("expected a defined group, {} is not", v[1]));
    const Cell cell{static_cast<int>(v[2]), static_cast<int>(v[3]), static_cast<int>(v[4])};
    if (!by_id.emplace(v[0], ModuleId{static_cast<std::uint32_t>(modules.size())}).second) {
      throw InputError(source, where(line.number), fmt::format("expected a new module id, {} is defined above", v[0]));
    }
    if (!at_cell.emplace(cell, line.number).second) {
      throw InputError(source, where(line.number),
                       fmt::format("expected a free cell, ({}, {}, {}) holds the module of line {}", cell.x, cell.y,
                                   cell.z, at_cell.at(cell)));
    }
    Module m;
    m.label = ModuleLabel(static_cast<std::uint64_t>(v[0]));
    m.functions = functions_of_colour(group->second);
    m.cell = cell;
    modules.push_back(std::move(m));
  }
  return modules;
}

// One block of move lines '[*]id, animType, dx, dy, dz' as a step from `cells`, each module moving once by a
// sliding-cube displacement.
std::vector<ScenarioMove> step_of(const std::vector<Line>& block, const std::vector<Cell>& cells,
                                  const std::unordered_map<std::int64_t, ModuleId>& by_id, const std::string& source) {
  std::vector<ScenarioMove> step;
  std::unordered_set<std::uint32_t> moving;
  for (const Line& line : block) {
    Line stripped = line;
    if (!stripped.text.empty() && stripped.text[0] == '*') stripped.text.erase(0, 1);
    const auto v =
        integers(stripped, 5, source, "a move '[*]id, animType, dx, dy, dz'", -kCoordinateLimit, kCoordinateLimit);
    const auto id = by_id.find(v[0]);
    if (id == by_id.end())
      throw InputError(source, where(line.number), fmt::format("expected a defined module id, {} is not", v[0]));
    const std::int64_t length = std::abs(v[2]) + std::abs(v[3]) + std::abs(v[4]);
    if (std::max({std::abs(v[2]), std::abs(v[3]), std::abs(v[4])}) != 1 || length > 2) {
      throw InputError(source, where(line.number),
                       fmt::format("expected a sliding-cube move (one cell along one axis, or along two for a convex "
                                   "transition), got ({}, {}, {})",
                                   v[2], v[3], v[4]));
    }
    if (!moving.insert(id->second.value).second) {
      throw InputError(source, where(line.number),
                       fmt::format("expected each module to move once per step, {} moves twice", v[0]));
    }
    const Cell from = cells[id->second.index()];
    const Cell to{from.x + static_cast<int>(v[2]), from.y + static_cast<int>(v[3]), from.z + static_cast<int>(v[4])};
    step.push_back({id->second, from, to, line.number});
  }
  return step;
}

}  // namespace

Scenario parse_scenario(std::string_view text, const std::string& source) {
  // Lines, with '\r' and spaces removed and comments cut.
  std::vector<std::string> raw;
  for (std::size_t at = 0; at <= text.size();) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    raw.emplace_back(text.substr(at, end - at));
    if (!raw.back().empty() && raw.back().back() == '\r') raw.back().pop_back();
    at = end + 1;
  }
  const std::vector<std::vector<Line>> blocks = blocks_of(raw, source);
  Scenario scenario;
  const std::string name = raw[0];
  scenario.description = raw[1];

  const std::map<std::int64_t, Rgb> groups = groups_of(blocks[0], source);
  std::unordered_map<std::int64_t, ModuleId> by_id;
  std::unordered_map<Cell, std::size_t, CellHash> at_cell;
  std::vector<Module> modules = modules_of(blocks[1], groups, source, by_id, at_cell);
  // Moves: replayed on the cells, so that each knows where it starts (legality is the checker's business).
  std::vector<Cell> cells;
  for (const Module& m : modules) cells.push_back(*m.cell);
  for (std::size_t b = 2; b < blocks.size(); ++b) {
    std::vector<ScenarioMove> step = step_of(blocks[b], cells, by_id, source);
    // A target must be empty when its step starts, and no two moves of a step may share one: otherwise two
    // modules would end on one cell.
    std::unordered_set<Cell, CellHash> targets;
    for (const ScenarioMove& move : step) {
      if (at_cell.contains(move.to) || !targets.insert(move.to).second) {
        throw InputError(
            source, where(move.line),
            fmt::format("expected a free target cell, ({}, {}, {}) is taken", move.to.x, move.to.y, move.to.z));
      }
    }
    for (const ScenarioMove& move : step) at_cell.erase(move.from);
    for (const ScenarioMove& move : step) {
      at_cell.emplace(move.to, move.line);
      cells[move.module.index()] = move.to;
    }
    scenario.steps.push_back(std::move(step));
  }
  scenario.design = Design::with_face_links(name, std::move(modules));
  return scenario;
}

std::string format_scenario(const Design& start, const std::vector<std::vector<ScenarioMove>>& steps,
                            const std::string& description, const std::string& source) {
  // One group per colour, in order of first use.
  std::vector<Rgb> colours;
  std::vector<std::size_t> group_of;
  for (std::size_t i = 0; i < start.module_count(); ++i) {
    const Rgb c = colour_of_functions(start.modules()[i].functions, source, fmt::format("modules[{}].functions", i));
    auto found = std::find(colours.begin(), colours.end(), c);
    if (found == colours.end()) found = colours.insert(colours.end(), c);
    group_of.push_back(static_cast<std::size_t>(found - colours.begin()));
  }
  const bool numbered = std::all_of(start.modules().begin(), start.modules().end(), [](const Module& m) {
    return m.label.is_number() && m.label.number() <= (1ull << 53);
  });
  const auto id_of = [&](ModuleId id) {
    return numbered ? start.module(id).label.number() : static_cast<std::uint64_t>(id.index());
  };
  // The header lines must not break the format: line breaks in the name become spaces.
  const auto one_line = [](std::string text) {
    std::replace(text.begin(), text.end(), '\n', ' ');
    std::replace(text.begin(), text.end(), '\r', ' ');
    return text.empty() ? std::string("mrs") : text;
  };
  std::string out = one_line(start.name()) + "\n" + one_line(description) + "\nCUBE\n\n";
  for (std::size_t g = 0; g < colours.size(); ++g)
    out += fmt::format("{}, {}, {}, {}, 90\n", g, colours[g].r, colours[g].g, colours[g].b);
  out += "\n";
  for (std::size_t i = 0; i < start.module_count(); ++i) {
    const Cell c = *start.modules()[i].cell;
    out +=
        fmt::format("{}, {}, {}, {}, {}\n", id_of(ModuleId{static_cast<std::uint32_t>(i)}), group_of[i], c.x, c.y, c.z);
  }
  // animType: minus the axis of the first leg (a convex transition first goes to the empty cell beside it, then
  // around its pivot), found by replaying the occupancy.
  std::unordered_set<Cell, CellHash> occupied;
  for (const Module& m : start.modules()) occupied.insert(*m.cell);
  for (const auto& step : steps) {
    out += "\n";
    bool first = true;
    for (const ScenarioMove& move : step) {
      const Cell d = move.to - move.from;
      const int delta[3] = {d.x, d.y, d.z};
      int axis = 0;
      for (int a = 0; a < 3; ++a) {
        if (delta[a] == 0) continue;
        Cell via = move.from;
        (a == 0 ? via.x : a == 1 ? via.y : via.z) += delta[a];
        axis = a + 1;
        if (!occupied.contains(via)) break;
      }
      out += fmt::format("{}{}, {}, {}, {}, {}\n", first ? "*" : "", id_of(move.module), -axis, d.x, d.y, d.z);
      first = false;
    }
    for (const ScenarioMove& move : step) occupied.erase(move.from);
    for (const ScenarioMove& move : step) occupied.insert(move.to);
  }
  return out;
}

}  // namespace mrs::graph
