// SPDX-License-Identifier: BSD-3-Clause
// CubeSlider's and Pathfinder's configuration JSON, the functions-to-colours table and format detection. Both
// readers go through JsonCursor, so that unknown keys, wrong types and bad numbers fail as in our own format, with
// the JSON path. A configuration from either tool must have distinct cells; links are the face adjacency.
#include "mrs/graph/exchange.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <limits>
#include <nlohmann/json.hpp>
#include <unordered_map>

#include "mrs/core/error.hpp"
#include "mrs/core/json_reader.hpp"
#include "mrs/graph/io.hpp"
#include "mrs/graph/json.hpp"

namespace mrs::graph {
namespace {

constexpr std::int64_t kCoordinateLimit = std::int64_t{1} << 20;  // as in mrs-design-1

Rgb colour_from_json(const JsonCursor& cursor) {
  if (cursor.value().is_number()) {  // Pathfinder also accepts 0xRRGGBB as one number
    const auto v = cursor.as_integer(0, 0xffffff);
    return {static_cast<int>((v >> 16) & 0xff), static_cast<int>((v >> 8) & 0xff), static_cast<int>(v & 0xff)};
  }
  if (!cursor.value().is_array()) cursor.fail("expected a colour [r, g, b] of integers 0..255");
  cursor.expect_array(3);
  return {static_cast<int>(cursor.at(std::size_t{0}).as_integer(0, 255)),
          static_cast<int>(cursor.at(std::size_t{1}).as_integer(0, 255)),
          static_cast<int>(cursor.at(std::size_t{2}).as_integer(0, 255))};
}

int coordinate(const JsonCursor& cursor) {
  return static_cast<int>(cursor.as_integer(-kCoordinateLimit, kCoordinateLimit));
}

// The design of cells read from a file: ids 0..n-1 in file order, distinct cells (a repeat fails at `path_of(i)`).
template <typename PathOf>
Design design_of(std::string name, std::vector<Module> modules, const std::string& source, PathOf path_of) {
  std::unordered_map<Cell, std::size_t, CellHash> seen;
  for (std::size_t i = 0; i < modules.size(); ++i) {
    const auto [at, inserted] = seen.emplace(*modules[i].cell, i);
    if (!inserted) {
      throw InputError(source, path_of(i),
                       fmt::format("expected a cell no other module has; module {} is there too", at->second));
    }
  }
  return Design::with_face_links(std::move(name), std::move(modules));
}

nlohmann::ordered_json colour_json(Rgb c) { return nlohmann::ordered_json::array({c.r, c.g, c.b}); }

/// The modules of a JSON list of at most kMaxModules entries (`what` names them in the message): module i is
/// read from entry i by `read` and labelled i.
template <class Read>
std::vector<Module> read_modules(const JsonCursor& list, const char* what, const Read& read) {
  const std::size_t n = list.expect_array();
  if (n > kMaxModules) list.fail(fmt::format("expected at most {} {}", kMaxModules, what));
  std::vector<Module> modules;
  modules.reserve(n);
  for (std::size_t i = 0; i < n; ++i) {
    Module m = read(list.at(i));
    m.label = ModuleLabel(static_cast<std::uint64_t>(i));
    modules.push_back(std::move(m));
  }
  return modules;
}

}  // namespace

FunctionSet functions_of_colour(Rgb colour) {
  for (const FunctionColour& row : kFunctionColours) {
    if (row.colour == colour) {
      return row.function.empty() ? FunctionSet{} : FunctionSet({std::string(row.function)});
    }
  }
  return FunctionSet({fmt::format("colour-{:02x}{:02x}{:02x}", colour.r, colour.g, colour.b)});
}

Rgb colour_of_functions(const FunctionSet& functions, const std::string& source, const std::string& position) {
  if (functions.empty()) return kFunctionColours[0].colour;
  if (functions.size() == 1) {
    const std::string& name = functions.names().front();
    for (const FunctionColour& row : kFunctionColours)
      if (!row.function.empty() && row.function == name) return row.colour;
    unsigned r = 0, g = 0, b = 0;
    char end = 0;
    if (name.size() == 13 && name.rfind("colour-", 0) == 0 &&
        std::sscanf(name.c_str() + 7, "%2x%2x%2x%c", &r, &g, &b, &end) == 3 &&
        name.find_first_not_of("0123456789abcdef", 7) == std::string::npos) {
      return {static_cast<int>(r), static_cast<int>(g), static_cast<int>(b)};
    }
  }
  std::string names;
  for (const auto& f : functions.names()) names += (names.empty() ? "" : "+") + f;
  throw InputError(source, position,
                   fmt::format("expected no function or one of grip, sense, wheel, propel or colour-rrggbb (one "
                               "colour per module in this format), got {}",
                               names));
}

ExchangeFormat detect_exchange_format(std::string_view text, const std::string& source) {
  const std::size_t first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos || text[first] != '{') return ExchangeFormat::scenario;
  const nlohmann::json document = parse_json(text, source);
  if (!document.is_object()) throw InputError(source, "", "expected a JSON object");
  if (document.contains("format")) return ExchangeFormat::mrs;
  if (document.contains("_version") || document.contains("cubes") || document.contains("squares")) {
    return ExchangeFormat::cubeslider;
  }
  if (document.contains("order") || document.contains("axisSize") || document.contains("modules")) {
    return ExchangeFormat::pathfinder;
  }
  throw InputError(source, "",
                   "expected an mrs-design-1 design (\"format\"), a CubeSlider world (\"_version\", "
                   "\"cubes\") or a Pathfinder configuration (\"order\", \"axisSize\", \"modules\")");
}

Design parse_cubeslider(std::string_view text, const std::string& source, const std::string& name) {
  const nlohmann::json document = parse_json(text, source);
  const JsonCursor root(document, source);
  root.expect_object({"_version", "cubes", "squares"});
  if (const auto version = root.find("_version")) (void)version->as_integer(1, 1);
  if (root.has("cubes") == root.has("squares")) root.fail("expected one list of cubes: \"cubes\" (or \"squares\")");
  const JsonCursor cubes = root.at(root.has("cubes") ? "cubes" : "squares");
  std::vector<Module> modules = read_modules(cubes, "cubes", [](const JsonCursor& cube) {
    cube.expect_object({"x", "y", "z", "color"});
    Module m;
    m.cell = Cell{coordinate(cube.at("x")), coordinate(cube.at("y")), coordinate(cube.at("z"))};
    // CubeSlider's default for a cube without a colour is its blue.
    m.functions = cube.has("color") ? functions_of_colour(colour_from_json(cube.at("color")))
                                    : functions_of_colour(kFunctionColours[1].colour);
    return m;
  });
  return design_of(name, std::move(modules), source, [&](std::size_t i) { return cubes.at(i).path(); });
}

std::string format_cubeslider(const Design& design, const std::string& source) {
  nlohmann::ordered_json cubes = nlohmann::ordered_json::array();
  for (std::size_t i = 0; i < design.module_count(); ++i) {
    const Module& m = design.modules()[i];
    const Cell c = *m.cell;
    cubes.push_back(
        {{"x", c.x},
         {"y", c.y},
         {"z", c.z},
         {"color", colour_json(colour_of_functions(m.functions, source, fmt::format("modules[{}].functions", i)))}});
  }
  const nlohmann::ordered_json world = {{"_version", 1}, {"cubes", std::move(cubes)}};
  return world.dump() + "\n";
}

Design parse_pathfinder(std::string_view text, const std::string& source, const std::string& name) {
  const nlohmann::json document = parse_json(text, source);
  const JsonCursor root(document, source);
  root.expect_object({"name", "description", "order", "axisSize", "tensorPadding", "modules", "boundaries"});
  const auto order = root.at("order").as_integer(2, 3);
  if (const auto axis = root.find("axisSize")) (void)axis->as_integer(1, 2 * kCoordinateLimit);
  if (const auto padding = root.find("tensorPadding")) (void)padding->as_integer(0, kCoordinateLimit);
  if (const auto boundaries = root.find("boundaries")) boundaries->expect_array();
  if (const auto description = root.find("description")) (void)description->as_string();
  const std::string design_name = root.has("name") ? root.at("name").as_string() : name;
  const JsonCursor list = root.at("modules");
  std::vector<Module> modules = read_modules(list, "modules", [order](const JsonCursor& entry) {
    entry.expect_object({"position", "static", "properties"});
    const JsonCursor position = entry.at("position");
    position.expect_array(static_cast<std::size_t>(order));
    Module m;
    m.cell = Cell{coordinate(position.at(std::size_t{0})), coordinate(position.at(std::size_t{1})),
                  order == 3 ? coordinate(position.at(std::size_t{2})) : 0};
    if (const auto fixed = entry.find("static")) (void)fixed->as_bool();
    if (const auto properties = entry.find("properties")) {
      properties->expect_object({"colorProperty"});
      if (const auto colour = properties->find("colorProperty")) {
        colour->expect_object({"color"});
        m.functions = functions_of_colour(colour_from_json(colour->at("color")));
      }
    }
    return m;
  });
  return design_of(design_name, std::move(modules), source,
                   [&](std::size_t i) { return list.at(i).at("position").path(); });
}

std::string format_pathfinder(const Design& design, const std::string& source) {
  nlohmann::ordered_json modules = nlohmann::ordered_json::array();
  int lo[3] = {std::numeric_limits<int>::max(), std::numeric_limits<int>::max(), std::numeric_limits<int>::max()};
  int hi[3] = {std::numeric_limits<int>::min(), std::numeric_limits<int>::min(), std::numeric_limits<int>::min()};
  for (std::size_t i = 0; i < design.module_count(); ++i) {
    const Module& m = design.modules()[i];
    const Cell c = *m.cell;
    const int xyz[3] = {c.x, c.y, c.z};
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], xyz[a]);
      hi[a] = std::max(hi[a], xyz[a]);
    }
    const Rgb colour = colour_of_functions(m.functions, source, fmt::format("modules[{}].functions", i));
    modules.push_back({{"position", {c.x, c.y, c.z}},
                       {"static", false},
                       {"properties", {{"colorProperty", {{"color", colour_json(colour)}}}}}});
  }
  const int extent = design.empty() ? 0 : std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
  const nlohmann::ordered_json configuration = {{"name", design.name()},
                                                {"description", "written by mrs"},
                                                {"order", 3},
                                                {"axisSize", extent + 2},
                                                {"tensorPadding", 5},
                                                {"modules", std::move(modules)},
                                                {"boundaries", nlohmann::ordered_json::array()}};
  return configuration.dump(1) + "\n";
}

}  // namespace mrs::graph
