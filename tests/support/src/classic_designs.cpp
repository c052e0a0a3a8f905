// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/test_support/classic_designs.hpp"

#include <utility>

#include "mrs/core/assert.hpp"

namespace mrs::test_support {
namespace {

graph::Design make(std::string name, std::size_t n, const std::vector<std::pair<std::size_t, std::size_t>>& pairs) {
  std::vector<graph::Module> modules(n);
  for (std::size_t i = 0; i < n; ++i) modules[i].label = graph::ModuleLabel(std::uint64_t{i});
  std::vector<graph::Link> links;
  for (const auto& [a, b] : pairs)
    links.push_back(
        graph::Link{graph::ModuleId{static_cast<std::uint32_t>(a)}, graph::ModuleId{static_cast<std::uint32_t>(b)}});
  return graph::Design::with_links(std::move(name), std::move(modules), std::move(links));
}

}  // namespace

graph::Design path_design(std::size_t n) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i + 1 < n; ++i) pairs.emplace_back(i, i + 1);
  return make("P" + std::to_string(n), n, pairs);
}

graph::Design cycle_design(std::size_t n) {
  MRS_ASSERT(n >= 3, "a cycle needs three modules");
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < n; ++i) pairs.emplace_back(i, (i + 1) % n);
  return make("C" + std::to_string(n), n, pairs);
}

graph::Design complete_design(std::size_t n) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) pairs.emplace_back(i, j);
  return make("K" + std::to_string(n), n, pairs);
}

graph::Design complete_bipartite_design(std::size_t a, std::size_t b) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < a; ++i)
    for (std::size_t j = 0; j < b; ++j) pairs.emplace_back(i, a + j);
  return make("K" + std::to_string(a) + "," + std::to_string(b), a + b, pairs);
}

graph::Design grid_design(std::size_t width, std::size_t height) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t y = 0; y < height; ++y) {
    for (std::size_t x = 0; x < width; ++x) {
      if (x + 1 < width) pairs.emplace_back(x + width * y, x + 1 + width * y);
      if (y + 1 < height) pairs.emplace_back(x + width * y, x + width * (y + 1));
    }
  }
  return make("grid" + std::to_string(width) + "x" + std::to_string(height), width * height, pairs);
}

graph::Design petersen_design() {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 0; i < 5; ++i) {
    pairs.emplace_back(i, (i + 1) % 5);
    pairs.emplace_back(i, i + 5);
    pairs.emplace_back(i + 5, (i + 2) % 5 + 5);
  }
  return make("petersen", 10, pairs);
}

graph::Design star_design(std::size_t leaves) {
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t i = 1; i <= leaves; ++i) pairs.emplace_back(0, i);
  return make("star" + std::to_string(leaves), leaves + 1, pairs);
}

graph::Design with_functions(const graph::Design& design, const std::vector<std::vector<std::string>>& functions) {
  std::vector<graph::Module> modules(design.modules().begin(), design.modules().end());
  for (std::size_t i = 0; i < modules.size() && i < functions.size(); ++i)
    modules[i].functions = graph::FunctionSet(functions[i]);
  std::vector<graph::Link> links(design.links().begin(), design.links().end());
  return graph::Design::with_links(design.name(), std::move(modules), std::move(links));
}

}  // namespace mrs::test_support
