// SPDX-License-Identifier: BSD-3-Clause
// The topological search on abstract subdivisions (embedding/src/topological_routes.cpp): long chains routed off their
// own first half, and every yes still a checked embedding. The pairs are built as the lattice bench builds its
// subdivided families (bench/embedding_lattice_bench.cpp, subdivision()), so the seeds name the bench's pairs.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

// The stage is private to embedding/; the tests reach it through its header on purpose.
#include "topological.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/embedding_witness.hpp"

namespace mrs::embedding {
namespace {

using graph::Design;

// `design` with each link replaced by a path of 1-3 new plain modules (seeded), ids shuffled, plus `extra` of the link
// count as new links between random modules: the bench's subdivision(), draw for draw. The design embeds in it.
Design subdivision(const Design& design, std::uint64_t seed, double extra) {
  std::mt19937_64 rng(seed);
  std::vector<graph::Module> modules;
  for (const auto& m : design.modules()) modules.push_back({m.label, m.functions, std::nullopt, std::nullopt});
  std::vector<std::pair<std::size_t, std::size_t>> links;
  for (const auto& link : design.links()) {
    std::size_t previous = link.a.index();
    const std::size_t inner = 1 + rng() % 3;
    for (std::size_t k = 0; k < inner; ++k) {
      graph::Module m;
      m.label = graph::ModuleLabel("s" + std::to_string(modules.size()));
      links.emplace_back(previous, modules.size());
      previous = modules.size();
      modules.push_back(std::move(m));
    }
    links.emplace_back(previous, link.b.index());
  }
  std::set<std::pair<std::size_t, std::size_t>> present;
  for (const auto& [a, b] : links) present.insert({std::min(a, b), std::max(a, b)});
  const auto wanted = static_cast<std::size_t>(extra * static_cast<double>(links.size()));
  for (std::size_t added = 0, tries = 0; added < wanted && tries < 100 * (wanted + 1); ++tries) {
    const std::size_t a = rng() % modules.size(), b = rng() % modules.size();
    if (a == b || !present.insert({std::min(a, b), std::max(a, b)}).second) continue;
    links.emplace_back(a, b);
    ++added;
  }
  std::vector<std::size_t> order(modules.size());
  std::iota(order.begin(), order.end(), std::size_t{0});
  std::shuffle(order.begin(), order.end(), rng);  // order[new id] = old id
  std::vector<std::size_t> new_id(modules.size());
  for (std::size_t i = 0; i < order.size(); ++i) new_id[order[i]] = i;
  std::vector<graph::Module> shuffled;
  for (const std::size_t old : order) shuffled.push_back(modules[old]);
  std::vector<graph::Link> out;
  for (const auto& [a, b] : links) {
    out.push_back({graph::ModuleId{static_cast<std::uint32_t>(new_id[a])},
                   graph::ModuleId{static_cast<std::uint32_t>(new_id[b])}});
  }
  return Design::with_links(design.name() + "-subdivided", std::move(shuffled), std::move(out));
}

TEST(TopologicalRoutes, RoutesTheCanesLongChainsAlongTheSubdividedShaft) {
  // The bench's subdivided-extra cane 50 (seed 6): a path of 50 modules whose chains need 31 and 15 interior
  // modules. Its long arc's two cheapest halves meet; the second half searched off the first runs along the shaft.
  // It took more than 2 M nodes before (undecided in the bench), 5 placements now.
  const Design sub = graph::make_design("cane", 50);
  const Design super = subdivision(sub, 6, 0.1);
  const auto out = detail::find_topological_embedding(sub, super, {mrs::Deadline{}, 20'000, 1});
  ASSERT_TRUE(out.witness) << out.note;
  EXPECT_TRUE(proofs::check_embedding(sub, super, *out.witness).ok);
}

TEST(TopologicalRoutes, FindsEveryPlainSubdivisionAndChecksEveryYes) {
  // Without extra links every subdivision of a catalogue kind is found quickly; with them (rip-up and reroute,
  // values that rip an arc up) every yes found is still an embedding by the checker.
  std::uint64_t seed = 100;
  for (const char* kind : {"chair", "table", "cane", "mtran-chair", "wall", "stroller", "boat", "wheel", "snake"}) {
    const Design sub = graph::make_design(kind, 40);
    const Design plain = subdivision(sub, seed++, 0.0);
    const auto found = detail::find_topological_embedding(sub, plain, {mrs::Deadline{}, 50'000, 1});
    ASSERT_TRUE(found.witness) << kind << ": " << found.note;
    EXPECT_TRUE(proofs::check_embedding(sub, plain, *found.witness).ok) << kind;
    const Design extra = subdivision(sub, seed++, 0.1);
    const auto out = detail::find_topological_embedding(sub, extra, {mrs::Deadline{}, 5'000, 1});
    if (out.witness) {
      EXPECT_TRUE(proofs::check_embedding(sub, extra, *out.witness).ok) << kind;
    }
  }
}

}  // namespace
}  // namespace mrs::embedding
