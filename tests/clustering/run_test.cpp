// SPDX-License-Identifier: BSD-3-Clause
// RUN's stage 1 and trees: hand-checked examples, the fallback, bad parameters, and properties checked by the
// independent cluster checker of proofs/.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "instances.hpp"
#include "mrs/clustering/run.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/generators.hpp"

namespace {

using mrs::clustering::ModuleState;
using mrs::clustering::RunParams;
using mrs::graph::ModuleId;

ModuleState uniform_state(std::size_t n, double energy, std::uint32_t actions) {
  return {std::vector<double>(n, energy), std::vector<std::uint32_t>(n, actions), {}};
}

// GCC 12 false positive: -Wmaybe-uninitialized inside libstdc++'s std::string when ModuleLabel's
// std::variant<std::uint64_t, std::string> move assignment is inlined here (see graph/src/generators.cpp).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
mrs::graph::Design labelled(std::size_t n, std::vector<std::pair<std::uint32_t, std::uint32_t>> links) {
  std::vector<mrs::graph::Module> modules(n);
  for (std::size_t i = 0; i < n; ++i) modules[i].label = mrs::graph::ModuleLabel(i);
  std::vector<mrs::graph::Link> l;
  for (auto [a, b] : links) l.push_back({ModuleId{a}, ModuleId{b}});
  return mrs::graph::Design::with_links("test", std::move(modules), std::move(l));
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif

TEST(Run, CountsNeighboursWithinFewerThanNHops) {
  const auto chain = mrs::graph::chain(5);
  EXPECT_EQ(mrs::clustering::neighbour_counts(chain, 1), (std::vector<std::uint32_t>{0, 0, 0, 0, 0}));
  EXPECT_EQ(mrs::clustering::neighbour_counts(chain, 2), (std::vector<std::uint32_t>{1, 2, 2, 2, 1}));
  EXPECT_EQ(mrs::clustering::neighbour_counts(chain, 3), (std::vector<std::uint32_t>{2, 3, 4, 3, 2}));
  EXPECT_EQ(mrs::clustering::neighbour_counts(chain, 9), (std::vector<std::uint32_t>{4, 4, 4, 4, 4}));
}

TEST(Run, SelectsCliquesByAllThreeRules) {
  const auto chain = mrs::graph::chain(5);
  RunParams params;  // n = 3, N = 3, T = 6
  params.energy_threshold = 10.0;
  ModuleState state{{20, 20, 5, 20, 20}, {0, 0, 0, 7, 0}, {}};
  // |M_i| = 2 3 4 3 2: modules 1, 2, 3 pass N; 2 fails I; 3 fails T.
  const auto result = mrs::clustering::run(chain, params, state);
  EXPECT_FALSE(result.fallback);
  EXPECT_EQ(result.cliques, (std::vector<ModuleId>{ModuleId{1}}));
  EXPECT_EQ(result.cluster_of, (std::vector<std::uint32_t>{0, 0, 0, 0, 0}));
  EXPECT_EQ(result.hops_to_clique, (std::vector<std::uint32_t>{1, 0, 1, 2, 3}));
  EXPECT_FALSE(mrs::clustering::verify(chain, result, state).has_value());
}

TEST(Run, FallsBackToTheModuleWithMostEnergyWhenNoneQualifies) {
  const auto chain = mrs::graph::chain(6);
  RunParams params;
  params.neighbour_threshold = 50;
  ModuleState state{{3, 9, 4, 9, 1, 2}, std::vector<std::uint32_t>(6, 0), {}};
  const auto result = mrs::clustering::run(chain, params, state);
  EXPECT_TRUE(result.fallback);
  // Modules 1 and 3 tie on energy; the lower label, 1, wins.
  EXPECT_EQ(result.cliques, (std::vector<ModuleId>{ModuleId{1}}));
  EXPECT_NE(result.note.find("fell back to module 1"), std::string::npos) << result.note;
  EXPECT_EQ(result.inter_tree.members, (std::vector<ModuleId>{ModuleId{1}}));
  EXPECT_EQ(result.intra_trees.at(0).members.size(), 6U);
}

TEST(Run, BreaksClusterTiesByEnergyThenLabel) {
  const auto chain = mrs::graph::chain(5);
  RunParams params;
  params.neighbour_threshold = 2;
  // Cliques 0, 2, 4 (|M| = 2, 4, 2); module 1 is 1 hop from 0 and 2, module 3 from 2 and 4.
  ModuleState state{{7, 0, 5, 0, 7}, std::vector<std::uint32_t>(5, 0), {}};
  params.energy_threshold = 1.0;
  const auto result = mrs::clustering::run(chain, params, state);
  ASSERT_EQ(result.cliques, (std::vector<ModuleId>{ModuleId{0}, ModuleId{2}, ModuleId{4}}));
  EXPECT_EQ(result.cluster_of, (std::vector<std::uint32_t>{0, 0, 1, 2, 2}));  // the 7s beat the 5
  EXPECT_EQ(result.inter_tree.root, ModuleId{0});                             // 0 and 4 tie at 7: the lower label
  state.residual_energy = {5, 0, 5, 0, 5};
  const auto tied = mrs::clustering::run(chain, params, state);
  EXPECT_EQ(tied.cluster_of, (std::vector<std::uint32_t>{0, 0, 1, 1, 2}));  // equal energies: lower label
}

TEST(Run, IntraTreeAvoidsRelayingThroughCostlyModules) {
  // A square 0-1, 0-2, 1-3, 2-3 with clique 0. Module 1 will spend much energy on moves, module 2 little, so 3
  // attaches through 2 although 1 has the lower label.
  const auto square = labelled(4, {{0, 1}, {0, 2}, {1, 3}, {2, 3}});
  RunParams params;
  params.hops = 2;
  params.neighbour_threshold = 2;
  params.action_threshold = 0;
  ModuleState state{{10, 10, 10, 10}, {0, 9, 1, 5}, {}};
  auto result = mrs::clustering::run(square, params, state);
  ASSERT_EQ(result.cliques, (std::vector<ModuleId>{ModuleId{0}}));
  EXPECT_EQ(result.intra_parent[3], ModuleId{2});
  // Et_3 = Et_2 + 1/W_2 = (0 + 0/10) + 0.8·1/10.
  EXPECT_DOUBLE_EQ(result.intra_trees[0].cost.back(), 0.08);
  state.actions = {0, 1, 9, 5};
  result = mrs::clustering::run(square, params, state);
  EXPECT_EQ(result.intra_parent[3], ModuleId{1});
}

TEST(Run, IntraTreeTreatsAnIdleModuleAsAFreeRelayAndAnEmptyOneAsTheLastResort) {
  // The square plus a tail 0-4, so that only module 0 has three neighbours (n = 2, N = 3).
  const auto design = labelled(5, {{0, 1}, {0, 2}, {1, 3}, {2, 3}, {0, 4}});
  RunParams params;
  params.hops = 2;
  params.neighbour_threshold = 3;
  // Module 1 has no energy and will move (1/W = infinity); module 2 has no energy but spends nothing (1/W = 0).
  ModuleState state{{10, 0, 0, 10, 10}, {0, 3, 0, 0, 0}, {}};
  const auto result = mrs::clustering::run(design, params, state);
  ASSERT_EQ(result.cliques, (std::vector<ModuleId>{ModuleId{0}}));
  EXPECT_EQ(result.intra_parent[3], ModuleId{2});
  const auto& tree = result.intra_trees[0];
  const auto at = std::find(tree.members.begin(), tree.members.end(), ModuleId{3}) - tree.members.begin();
  EXPECT_EQ(tree.cost[static_cast<std::size_t>(at)], 0.0);
}

void expect_input_error(const mrs::graph::Design& design, const RunParams& params, const ModuleState& state,
                        const std::string& needle) {
  try {
    (void)mrs::clustering::run(design, params, state);
    ADD_FAILURE() << "expected an InputError mentioning " << needle;
  } catch (const mrs::InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(Run, RejectsBadParametersWithClearMessages) {
  const auto chain = mrs::graph::chain(4);
  const auto state = uniform_state(4, 10, 1);
  RunParams p;
  p.neighbour_threshold = 0;
  expect_input_error(chain, p, state, "N must be at least 1");
  p = {};
  p.hops = 0;
  expect_input_error(chain, p, state, "n must be at least 1");
  p = {};
  p.action_threshold = -1;
  expect_input_error(chain, p, state, "T must be non-negative");
  p = {};
  p.energy_threshold = -0.5;
  expect_input_error(chain, p, state, "I must be finite and non-negative");
  p = {};
  p.energy_threshold = std::numeric_limits<double>::quiet_NaN();
  expect_input_error(chain, p, state, "I must be finite");
  p = {};
  p.energy.packet_sent = -0.2;
  expect_input_error(chain, p, state, "packet-cost");
  auto bad = state;
  bad.residual_energy[2] = -1.0;
  expect_input_error(chain, {}, bad, "modules[2].energy");
  bad = state;
  bad.residual_energy.pop_back();
  expect_input_error(chain, {}, bad, "one value per module");
  bad = state;
  bad.packet_energy = {0, 0, std::numeric_limits<double>::infinity(), 0};
  expect_input_error(chain, {}, bad, "modules[2].packet_energy");
  const auto two_parts = labelled(4, {{0, 1}, {2, 3}});
  expect_input_error(two_parts, {}, state, "connected");
}

RC_GTEST_PROP(RunProperties, ClustersPartitionAndTreesSpanAsTheCheckerConfirms, ()) {
  const auto in = *mrs::clustering::testing::arbitrary_instance();
  const auto result = mrs::clustering::run(in.design, in.params, in.state);
  const auto problem = mrs::clustering::verify(in.design, result, in.state);
  RC_ASSERT(!problem.has_value());
  // Independently of the checker: each cluster's tree lists each of its modules exactly once.
  std::size_t total = 0;
  for (const auto& tree : result.intra_trees) total += tree.members.size();
  RC_ASSERT(total == in.design.module_count());
  RC_ASSERT(result.fallback == (result.cliques.size() == 1 && result.note.size() > 0));
}

RC_GTEST_PROP(RunProperties, CliquesAreExactlyTheModulesMeetingEquations41To43, ()) {
  const auto in = *mrs::clustering::testing::arbitrary_instance();
  const auto result = mrs::clustering::run(in.design, in.params, in.state);
  std::vector<ModuleId> expected;
  for (const ModuleId id : in.design.ids()) {
    const auto i = id.index();
    const auto dist = mrs::graph::hop_distances(in.design, id);
    const auto count = std::count_if(dist.begin(), dist.end(), [&](int d) { return d >= 1 && d < in.params.hops; });
    if (count >= in.params.neighbour_threshold && in.state.actions[i] <= in.params.action_threshold &&
        in.state.residual_energy[i] >= in.params.energy_threshold) {
      expected.push_back(id);
    }
  }
  RC_ASSERT(result.fallback == expected.empty());
  if (!expected.empty()) RC_ASSERT(result.cliques == expected);
}

RC_GTEST_PROP(RunProperties, IntraTreeCostsAreAFixedPointOfAlgorithm5, ()) {
  // Every member's Et is its parent's Et plus the parent's 1/W, and no in-cluster link offers a cheaper Et.
  const auto in = *mrs::clustering::testing::arbitrary_instance();
  const auto result = mrs::clustering::run(in.design, in.params, in.state);
  const std::size_t n = in.design.module_count();
  std::vector<double> et(n, 0.0), inv_w(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const double spent = (in.state.packet_energy.empty() ? 0.0 : in.state.packet_energy[i]) +
                         in.params.energy.action * in.state.actions[i];
    inv_w[i] = spent == 0.0                         ? 0.0
               : in.state.residual_energy[i] == 0.0 ? std::numeric_limits<double>::infinity()
                                                    : spent / in.state.residual_energy[i];
  }
  for (const auto& tree : result.intra_trees) {
    for (std::size_t k = 0; k < tree.members.size(); ++k) et[tree.members[k].index()] = tree.cost[k];
  }
  for (const auto& tree : result.intra_trees) {
    RC_ASSERT(tree.cost.front() == 0.0);
    for (std::size_t k = 1; k < tree.members.size(); ++k) {
      const auto p = tree.parent[k].index();
      RC_ASSERT(tree.cost[k] == et[p] + inv_w[p]);
    }
  }
  for (const auto& link : in.design.links()) {
    const auto a = link.a.index(), b = link.b.index();
    if (result.cluster_of[a] != result.cluster_of[b]) continue;
    RC_ASSERT(et[b] <= et[a] + inv_w[a]);
    RC_ASSERT(et[a] <= et[b] + inv_w[b]);
  }
}

}  // namespace
