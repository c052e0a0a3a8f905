// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/graph/io.hpp"

#include <cmath>
#include <fmt/format.h>
#include <set>
#include <unordered_map>

#include "mrs/core/atomic_file.hpp"
#include "mrs/core/error.hpp"
#include "mrs/core/json_reader.hpp"
#include "mrs/graph/json.hpp"

namespace mrs::graph {
namespace {

constexpr std::string_view kFormat = "mrs-design-1";

std::string quoted(const ModuleLabel& label) {
  return label.is_number() ? label.to_string() : "\"" + label.text() + "\"";
}

Module read_module(const JsonCursor& at) {
  at.expect_object({"id", "functions", "cell", "energy"});
  Module m;
  m.label = label_from_json(at.at("id"));
  if (auto functions = at.find("functions")) {
    const std::size_t count = functions->expect_array();
    std::vector<std::string> names;
    for (std::size_t k = 0; k < count; ++k) {
      const auto name_at = functions->at(k);
      auto name = name_at.as_string();
      if (name.empty()) name_at.fail("expected a non-empty function name");
      for (const auto& earlier : names)
        if (earlier == name) name_at.fail("repeated function \"" + name + "\"");
      names.push_back(std::move(name));
    }
    m.functions = FunctionSet(std::move(names));
  }
  if (auto cell = at.find("cell")) m.cell = cell_from_json(*cell);
  if (auto energy = at.find("energy")) {
    const double e = energy->as_number();
    if (e < 0) energy->fail(fmt::format("expected a non-negative energy, found {}", e));
    m.energy = e;
  }
  return m;
}

}  // namespace

Design parse_design(std::string_view text, const std::string& source) {
  const nlohmann::json document = parse_json(text, source);
  const JsonCursor top(document, source);
  top.expect_object({"format", "name", "modules", "links"});
  const auto format_at = top.at("format");
  if (format_at.as_string() != kFormat)
    format_at.fail(fmt::format("expected \"{}\", found \"{}\"", kFormat, format_at.as_string()));
  std::string name = "design";
  if (auto name_at = top.find("name")) name = name_at->as_string();

  const auto modules_at = top.at("modules");
  const std::size_t count = modules_at.expect_array();
  if (count == 0) modules_at.fail("expected at least one module");
  if (count > kMaxModules) modules_at.fail(fmt::format("expected at most {} modules, found {}", kMaxModules, count));

  std::vector<Module> modules;
  modules.reserve(count);
  std::unordered_map<ModuleLabel, std::size_t, ModuleLabelHash> by_label;
  std::unordered_map<Cell, std::size_t, CellHash> by_cell;
  by_label.reserve(count * 2);
  std::size_t with_cells = 0;
  for (std::size_t i = 0; i < count; ++i) {
    const auto at = modules_at.at(i);
    Module m = read_module(at);
    if (auto [it, fresh] = by_label.emplace(m.label, i); !fresh)
      at.at("id").fail(fmt::format("duplicate module id {} (also modules[{}])", quoted(m.label), it->second));
    if (m.cell) {
      ++with_cells;
      if (auto [it, fresh] = by_cell.emplace(*m.cell, i); !fresh)
        at.at("cell").fail(
            fmt::format("duplicate cell [{}, {}, {}] (also modules[{}])", m.cell->x, m.cell->y, m.cell->z, it->second));
    }
    modules.push_back(std::move(m));
  }

  auto links_at = top.find("links");
  if (!links_at) {
    if (with_cells == count) return Design::with_face_links(std::move(name), std::move(modules));
    if (count == 1) return Design::with_links(std::move(name), std::move(modules), {});
    for (std::size_t i = 0; i < count; ++i)
      if (!modules[i].cell)
        throw InputError(source, fmt::format("modules[{}]", i),
                         "module has no cell and the design has no \"links\": several modules need either a cell "
                         "each (links are then the face-adjacent pairs) or explicit links");
  }

  std::vector<Link> links;
  std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
  const std::size_t link_count = links_at->expect_array();
  links.reserve(link_count);
  for (std::size_t k = 0; k < link_count; ++k) {
    const auto link_at = links_at->at(k);
    link_at.expect_array(2);
    std::uint32_t ends[2] = {0, 0};
    for (std::size_t e = 0; e < 2; ++e) {
      const auto end_at = link_at.at(e);
      const ModuleLabel label = label_from_json(end_at);
      auto it = by_label.find(label);
      if (it == by_label.end()) end_at.fail(fmt::format("link to unknown module {}", quoted(label)));
      ends[e] = static_cast<std::uint32_t>(it->second);
    }
    if (ends[0] == ends[1]) link_at.fail(fmt::format("self-link of module {}", quoted(modules[ends[0]].label)));
    const auto key = std::minmax(ends[0], ends[1]);
    if (!seen.insert(key).second)
      link_at.fail(fmt::format("repeated link between {} and {}", quoted(modules[ends[0]].label),
                               quoted(modules[ends[1]].label)));
    const auto& ca = modules[ends[0]].cell;
    const auto& cb = modules[ends[1]].cell;
    if (ca && cb && !face_adjacent(*ca, *cb))
      link_at.fail(fmt::format("link between cells [{}, {}, {}] and [{}, {}, {}], which are not face-adjacent", ca->x,
                               ca->y, ca->z, cb->x, cb->y, cb->z));
    links.push_back({ModuleId{ends[0]}, ModuleId{ends[1]}});
  }
  return Design::with_links(std::move(name), std::move(modules), std::move(links));
}

Design read_design(const std::string& path) {
  return parse_design(read_file(path), path == "-" ? std::string("<stdin>") : path);
}

std::string format_design(const Design& design) {
  std::string out = fmt::format("{{\"format\": \"{}\", \"name\": {},\n \"modules\": [\n", kFormat,
                                nlohmann::json(design.name()).dump());
  for (std::size_t i = 0; i < design.module_count(); ++i) {
    const Module& m = design.modules()[i];
    nlohmann::ordered_json line;
    line["id"] = to_json(m.label);
    if (!m.functions.empty()) line["functions"] = m.functions.names();
    if (m.cell) line["cell"] = to_json(*m.cell);
    if (m.energy) line["energy"] = *m.energy;
    out += "  " + line.dump() + (i + 1 < design.module_count() ? ",\n" : "\n");
  }
  out += " ]";
  // Links are implied by the cells exactly when they are the face adjacency; a single abstract module needs none.
  const bool implied = design.links_are_face_adjacency() || (design.module_count() == 1 && design.link_count() == 0);
  if (!implied) {
    out += ",\n \"links\": [";
    for (std::size_t k = 0; k < design.link_count(); ++k) {
      const Link& link = design.links()[k];
      out +=
          (k % 8 == 0 ? "\n  " : " ") +
          nlohmann::json::array({to_json(design.module(link.a).label), to_json(design.module(link.b).label)}).dump() +
          (k + 1 < design.link_count() ? "," : "");
    }
    out += "\n ]";
  }
  out += "}\n";
  return out;
}

void write_design(const Design& design, const std::string& path) { write_file_atomically(path, format_design(design)); }

std::string to_dot(const Design& design) {
  std::string out = fmt::format("graph {} {{\n  node [shape=box, style=filled, fillcolor=\"#dde6f2\"];\n",
                                nlohmann::json(design.name()).dump());
  // Nodes are named by position (m0, m1, ...) so that the integer id 7 and the string id "7" stay apart.
  for (std::size_t i = 0; i < design.module_count(); ++i) {
    const Module& m = design.modules()[i];
    std::string label = m.label.to_string();
    for (const auto& f : m.functions.names()) label += "\\n" + f;
    out += fmt::format("  m{} [label={}", i, nlohmann::json(label).dump());
    if (m.cell) {
      // An oblique projection keeps 3-D cells apart in neato's 2-D layout.
      const double x = m.cell->x + 0.45 * m.cell->y;
      const double y = m.cell->z + 0.35 * m.cell->y;
      out += fmt::format(", pos=\"{:.2f},{:.2f}!\"", x, y);
    }
    out += "];\n";
  }
  for (const Link& link : design.links()) out += fmt::format("  m{} -- m{};\n", link.a.value, link.b.value);
  out += "}\n";
  return out;
}

}  // namespace mrs::graph
