// SPDX-License-Identifier: BSD-3-Clause
// `mrs show FILE [--json] [--dot]`: what a design is made of: modules, links, connectivity, components, degree
// histogram, bounding box and functions.
#include <fmt/format.h>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>

#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/io.hpp"
#include "registry.hpp"

namespace {

struct ShowOptions {
  std::string file;
  bool json = false;
  bool dot = false;
};

nlohmann::ordered_json summary(const mrs::graph::Design& design) {
  using namespace mrs::graph;
  nlohmann::ordered_json out;
  out["name"] = design.name();
  out["modules"] = design.module_count();
  out["links"] = design.link_count();
  const std::size_t components = component_count(design);
  out["connected"] = components == 1;
  out["components"] = components;
  out["tree"] = is_tree(design);
  out["lattice"] = design.has_cells();
  const auto stats = degree_stats(design);
  nlohmann::ordered_json histogram = nlohmann::ordered_json::object();
  for (const auto& [degree, count] : stats.histogram) histogram[std::to_string(degree)] = count;
  out["degree"] = {{"min", stats.min}, {"max", stats.max}, {"mean", stats.mean}, {"histogram", histogram}};
  if (auto box = bounding_box(design)) {
    out["bounding_box"] = {
        {"low", {box->low.x, box->low.y, box->low.z}},
        {"high", {box->high.x, box->high.y, box->high.z}},
        {"size", {box->high.x - box->low.x + 1, box->high.y - box->low.y + 1, box->high.z - box->low.z + 1}}};
  }
  std::map<std::string, std::size_t> functions;
  std::size_t structural = 0;
  for (const auto& m : design.modules()) {
    if (m.functions.empty()) ++structural;
    for (const auto& f : m.functions.names()) ++functions[f];
  }
  out["functions"] = functions;
  out["structural_modules"] = structural;
  return out;
}

void print_text(const nlohmann::ordered_json& s) {
  fmt::print("design      {}\n", s["name"].get<std::string>());
  fmt::print("modules     {}\n", s["modules"].get<std::size_t>());
  fmt::print("links       {}\n", s["links"].get<std::size_t>());
  fmt::print("connected   {} ({} component{})\n", s["connected"].get<bool>() ? "yes" : "no",
             s["components"].get<std::size_t>(), s["components"].get<std::size_t>() == 1 ? "" : "s");
  fmt::print("tree        {}\n", s["tree"].get<bool>() ? "yes" : "no");
  fmt::print("degree      min {} / mean {:.2f} / max {}\n", s["degree"]["min"].get<std::size_t>(),
             s["degree"]["mean"].get<double>(), s["degree"]["max"].get<std::size_t>());
  std::string histogram;
  for (const auto& [degree, count] : s["degree"]["histogram"].items())
    histogram += fmt::format("{}{}: {}", histogram.empty() ? "" : ", ", degree, count.get<std::size_t>());
  fmt::print("histogram   {}\n", histogram);
  if (s.contains("bounding_box")) {
    const auto& b = s["bounding_box"];
    fmt::print("bounding    [{}, {}, {}] .. [{}, {}, {}] (size {} x {} x {})\n", b["low"][0].get<int>(),
               b["low"][1].get<int>(), b["low"][2].get<int>(), b["high"][0].get<int>(), b["high"][1].get<int>(),
               b["high"][2].get<int>(), b["size"][0].get<int>(), b["size"][1].get<int>(), b["size"][2].get<int>());
  } else {
    fmt::print("bounding    (abstract design: not every module has a cell)\n");
  }
  std::string functions;
  for (const auto& [name, count] : s["functions"].items())
    functions += fmt::format("{}{} x{}", functions.empty() ? "" : ", ", name, count.get<std::size_t>());
  fmt::print("functions   {}{}structural x{}\n", functions, functions.empty() ? "" : ", ",
             s["structural_modules"].get<std::size_t>());
}

const mrs::cli::CommandRegistrar kShow{
    "show", 20, [](CLI::App& app) {
      auto options = std::make_shared<ShowOptions>();
      auto* sub =
          app.add_subcommand("show", "Describe a design: modules, links, connectivity, degrees, box, functions");
      sub->add_option("file", options->file, "mrs-design-1 file, or - for standard input")->required();
      sub->add_flag("--json", options->json, "Machine-readable output");
      sub->add_flag("--dot", options->dot, "Print the design as Graphviz DOT instead");
      return mrs::cli::Handler{[options] {
        const auto design = mrs::graph::read_design(options->file);
        if (options->dot) {
          std::cout << mrs::graph::to_dot(design);
        } else if (options->json) {
          std::cout << summary(design).dump(2) << '\n';
        } else {
          print_text(summary(design));
        }
        return 0;
      }};
    }};

}  // namespace
