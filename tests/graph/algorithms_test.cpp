// SPDX-License-Identifier: BSD-3-Clause
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <chrono>
#include <set>

#include "design_gen.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/configuration.hpp"
#include "mrs/graph/generators.hpp"

namespace mrs::graph {
namespace {

// Brute force: the number of components after deleting `removed` (or nothing), by repeated flooding.
std::size_t components_without(const Design& d, std::optional<ModuleId> removed) {
  std::vector<int> seen(d.module_count(), 0);
  std::size_t count = 0;
  for (ModuleId start : d.ids()) {
    if (seen[start.index()] || start == removed) continue;
    ++count;
    std::vector<ModuleId> stack{start};
    seen[start.index()] = 1;
    while (!stack.empty()) {
      const ModuleId u = stack.back();
      stack.pop_back();
      for (const auto& link : d.links()) {
        ModuleId other;
        if (link.a == u)
          other = link.b;
        else if (link.b == u)
          other = link.a;
        else
          continue;
        if (other == removed || seen[other.index()]) continue;
        seen[other.index()] = 1;
        stack.push_back(other);
      }
    }
  }
  return count;
}

// GCC 12 false positive: -Wmaybe-uninitialized inside libstdc++'s std::string when ModuleLabel's
// std::variant<std::uint64_t, std::string> move assignment is inlined here (see graph/src/generators.cpp).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
Design path_of(std::size_t n) {
  std::vector<Module> modules(n);
  std::vector<Link> links;
  for (std::uint32_t i = 0; i < n; ++i) {
    modules[i].label = ModuleLabel(std::uint64_t{i});
    if (i > 0) links.push_back({ModuleId{i - 1}, ModuleId{i}});
  }
  return Design::with_links("path", std::move(modules), std::move(links));
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif

TEST(Algorithms, ArticulationPointsOfAPathAreItsInnerModules) {
  const auto points = articulation_points(path_of(5));
  EXPECT_EQ(points, (std::vector<ModuleId>{ModuleId{1}, ModuleId{2}, ModuleId{3}}));
}

TEST(Algorithms, ACubeHasNoArticulationPoint) {
  const auto cube = Configuration::from_cells(
      "cube", {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}, {1, 1, 1}});
  EXPECT_TRUE(articulation_points(cube.design()).empty());
  EXPECT_EQ(cube.design().link_count(), 12u);
}

TEST(Algorithms, CountsComponents) {
  const auto d = Configuration::from_cells("two", {{0, 0, 0}, {1, 0, 0}, {5, 0, 0}}).design();
  EXPECT_EQ(component_count(d), 2u);
  EXPECT_FALSE(is_connected(d));
  EXPECT_EQ(component_labels(d), (std::vector<std::uint32_t>{0, 0, 1}));
}

TEST(Algorithms, HopDistancesFollowLinks) {
  EXPECT_EQ(hop_distances(path_of(4), ModuleId{1}), (std::vector<int>{1, 0, 1, 2}));
}

TEST(Algorithms, DegreeStatsOfAStar) {
  std::vector<Module> modules(4);
  for (std::uint32_t i = 0; i < 4; ++i) modules[i].label = ModuleLabel(std::uint64_t{i});
  const auto star = Design::with_links(
      "star", modules, {{ModuleId{0}, ModuleId{1}}, {ModuleId{0}, ModuleId{2}}, {ModuleId{0}, ModuleId{3}}});
  const auto stats = degree_stats(star);
  EXPECT_EQ(stats.max, 3u);
  EXPECT_EQ(stats.min, 1u);
  EXPECT_EQ(stats.leaves, 3u);
  EXPECT_DOUBLE_EQ(stats.mean, 1.5);
  EXPECT_EQ(stats.histogram.at(1), 3u);
}

TEST(Algorithms, InducedSubdesignKeepsLinksBetweenKeptModules) {
  const auto sub = induced_subdesign(path_of(5), {ModuleId{3}, ModuleId{2}, ModuleId{0}});
  EXPECT_EQ(sub.module_count(), 3u);
  EXPECT_EQ(sub.link_count(), 1u);
  EXPECT_TRUE(sub.has_link(ModuleId{0}, ModuleId{1}));
}

RC_GTEST_PROP(Algorithms, ArticulationPointsAgreeWithBruteForceRemoval, ()) {
  const auto design = *testing::arbitrary_design();
  const auto points = articulation_points(design);
  const std::set<ModuleId> fast(points.begin(), points.end());
  const std::size_t base = components_without(design, std::nullopt);
  for (ModuleId id : design.ids()) {
    // Removing a module that is alone in its component lowers the count; removing a cut vertex raises it.
    const bool cut = components_without(design, id) > base;
    RC_ASSERT(cut == (fast.count(id) == 1));
  }
}

RC_GTEST_PROP(Algorithms, ComponentCountAgreesWithBruteForce, ()) {
  const auto design = *testing::arbitrary_design();
  RC_ASSERT(component_count(design) == components_without(design, std::nullopt));
}

RC_GTEST_PROP(Algorithms, SpanningTreesAreTreesOnAllModules, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 300);
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  const auto polycube = random_polycube(n, seed);
  for (const auto& tree : {random_spanning_tree(polycube, seed), bfs_spanning_tree(polycube, ModuleId{0})}) {
    RC_ASSERT(tree.module_count() == n);
    RC_ASSERT(is_tree(tree));
    for (const auto& link : tree.links()) RC_ASSERT(polycube.has_link(link.a, link.b));
    RC_ASSERT(std::equal(tree.modules().begin(), tree.modules().end(), polycube.modules().begin()));
  }
}

RC_GTEST_PROP(Generators, PolycubesAreConnectedWithTheExactCount, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 2000);
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  const auto d = random_polycube(n, seed);
  RC_ASSERT(d.module_count() == n);
  RC_ASSERT(d.has_cells());
  RC_ASSERT(is_connected(d));
  RC_ASSERT(d.links_are_face_adjacency());
}

RC_GTEST_PROP(Generators, RandomTreesRespectTheDegreeBound, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 500);
  const auto bound = *rc::gen::inRange<std::size_t>(2, 7);
  const auto d = random_tree(n, bound, *rc::gen::arbitrary<std::uint32_t>());
  RC_ASSERT(is_tree(d));
  RC_ASSERT(d.module_count() == n);
  RC_ASSERT(degree_stats(d).max <= bound);
}

TEST(Generators, AreDeterministicForASeed) {
  EXPECT_EQ(random_polycube(500, 9), random_polycube(500, 9));
  EXPECT_NE(random_polycube(500, 9), random_polycube(500, 10));
  EXPECT_EQ(random_tree(300, 4, 2), random_tree(300, 4, 2));
  EXPECT_EQ(random_polycube_tree(300, 5), random_polycube_tree(300, 5));
}

TEST(Generators, ChainIsAStraightPath) {
  const auto d = chain(6);
  EXPECT_TRUE(is_tree(d));
  EXPECT_EQ(degree_stats(d).max, 2u);
  EXPECT_EQ(*d.module(ModuleId{5}).cell, (Cell{5, 0, 0}));
}

}  // namespace
}  // namespace mrs::graph
