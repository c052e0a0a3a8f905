// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Helpers shared by the SET / FSET / trap tests of tests/embedding: spiders and the list of tree algorithms.

#include <array>
#include <cstdint>
#include <vector>

#include "mrs/embedding/embed.hpp"
#include "mrs/graph/design.hpp"

namespace mrs::embedding::testing {

/// A spider: a centre (module 0) with legs of the given lengths (modules numbered along each leg outwards).
inline graph::Design spider(const std::vector<std::size_t>& legs) {
  std::vector<graph::Module> modules(1);
  modules[0].label = graph::ModuleLabel(std::uint64_t{0});
  std::vector<graph::Link> links;
  for (const std::size_t length : legs) {
    std::uint32_t previous = 0;
    for (std::size_t k = 0; k < length; ++k) {
      const auto id = static_cast<std::uint32_t>(modules.size());
      graph::Module m;
      m.label = graph::ModuleLabel(std::uint64_t{id});
      modules.push_back(m);
      links.push_back({graph::ModuleId{previous}, graph::ModuleId{id}});
      previous = id;
    }
  }
  return graph::Design::with_links("spider", std::move(modules), std::move(links));
}

/// Every algorithm that works on trees.
inline constexpr std::array<Algorithm, 7> kTreeAlgorithms{
    Algorithm::set,         Algorithm::set_naive, Algorithm::fset,    Algorithm::fset_uniform,
    Algorithm::fset_ranked, Algorithm::automatic, Algorithm::spanning};

/// decide() with one algorithm and, optionally, the necessary-condition short cuts off.
inline EmbedResult run(const graph::Design& sub, const graph::Design& super, Algorithm algorithm,
                       bool shortcuts = false, std::uint64_t seed = 1) {
  EmbedParams p;
  p.algorithm = algorithm;
  p.necessary_conditions = shortcuts;
  p.seed = seed;
  return decide(sub, super, p);
}

}  // namespace mrs::embedding::testing
