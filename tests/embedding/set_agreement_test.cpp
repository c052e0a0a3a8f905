// SPDX-License-Identifier: BSD-3-Clause
// SET = naive SET = FSET = ranked FSET on random tree pairs (docs/design/invariants.md), against the brute-force oracle
// on tiny pairs, invariance under relabelling, and every witness accepted by the independent checker.

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <sstream>

#include "mrs/embedding/embed.hpp"
#include "mrs/proofs/embedding_oracle.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/design_generators.hpp"
#include "set_test_helpers.hpp"
#include "tree_shapes.hpp"

namespace mrs::embedding {
namespace {

namespace ts = mrs::test_support;

// GCC 12 false positive: -Wmaybe-uninitialized inside libstdc++'s std::string when ModuleLabel's
// std::variant<std::uint64_t, std::string> move assignment is inlined here (see graph/src/generators.cpp).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
/// A tree that embeds in the tree `super` by construction: a random connected piece of it, with some degree-2
/// modules suppressed and some functions dropped, in a random order. At most max_modules modules. Every choice
/// goes through `c` (a seeded engine, or rapidcheck picks so that a counterexample shrinks).
graph::Design tree_minor(const graph::Design& super, ts::Choices& c, std::size_t max_modules) {
  const std::size_t n = super.module_count();
  const std::size_t target = c.uniform(1, std::min(n, max_modules));
  std::vector<std::set<std::size_t>> adj(n);
  std::vector<char> kept(n, 0);
  std::vector<std::size_t> frontier{c.uniform(0, n - 1)};
  std::vector<std::size_t> order;
  kept[frontier[0]] = 1;
  order.push_back(frontier[0]);
  std::vector<std::pair<std::size_t, std::size_t>> candidate_links;
  const auto add_candidates = [&](std::size_t v) {
    for (const graph::ModuleId w : super.neighbours(graph::ModuleId{static_cast<std::uint32_t>(v)})) {
      if (kept[w.index()] == 0) candidate_links.emplace_back(v, w.index());
    }
  };
  add_candidates(order[0]);
  while (order.size() < target && !candidate_links.empty()) {
    const std::size_t pick = c.uniform(0, candidate_links.size() - 1);
    const auto [from, to] = candidate_links[pick];
    candidate_links.erase(candidate_links.begin() + static_cast<std::ptrdiff_t>(pick));
    if (kept[to] != 0) continue;
    kept[to] = 1;
    order.push_back(to);
    adj[from].insert(to);
    adj[to].insert(from);
    add_candidates(to);
  }
  // Suppress degree-2 modules: in a tree their two neighbours are never linked already.
  for (const std::size_t v : order) {
    if (kept[v] == 0 || adj[v].size() != 2 || !c.coin(0.4)) continue;
    const std::size_t a = *adj[v].begin();
    const std::size_t b = *adj[v].rbegin();
    adj[a].erase(v);
    adj[b].erase(v);
    adj[a].insert(b);
    adj[b].insert(a);
    adj[v].clear();
    kept[v] = 0;
  }
  std::vector<std::size_t> alive;
  for (const std::size_t v : order) {
    if (kept[v] != 0) alive.push_back(v);
  }
  // Fisher–Yates, the draws of mrs::shuffle.
  for (std::size_t i = alive.size(); i > 1; --i) std::swap(alive[i - 1], alive[c.uniform(0, i - 1)]);
  std::map<std::size_t, std::uint32_t> index;
  std::vector<graph::Module> modules;
  for (const std::size_t v : alive) {
    index[v] = static_cast<std::uint32_t>(modules.size());
    graph::Module m;
    m.label = graph::ModuleLabel(std::uint64_t{modules.size()});
    std::vector<std::string> functions;
    for (const std::string& f : super.modules()[v].functions.names()) {
      if (c.coin(0.6)) functions.push_back(f);
    }
    m.functions = graph::FunctionSet(functions);
    modules.push_back(m);
  }
  std::vector<graph::Link> links;
  for (const std::size_t v : alive) {
    for (const std::size_t w : adj[v]) {
      if (index.at(v) < index.at(w)) links.push_back({graph::ModuleId{index.at(v)}, graph::ModuleId{index.at(w)}});
    }
  }
  return graph::Design::with_links("tree-minor", std::move(modules), std::move(links));
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif

/// A random tree pair: super a random tree with functions; sub a tree minor of it (a yes by construction) or an
/// independent random tree (mostly no).
std::pair<graph::Design, graph::Design> tree_pair(ts::Choices& c, std::size_t max_sub, std::size_t max_super) {
  const std::size_t n2 = c.uniform(1, max_super);
  graph::Design super = ts::with_random_functions(ts::random_tree_design(c, n2), c, 0.2);
  if (c.coin(0.5)) return {tree_minor(super, c, max_sub), super};
  const std::size_t n1 = c.uniform(1, max_sub);
  return {ts::with_random_functions(ts::random_tree_design(c, n1), c, 0.1), super};
}

/// The same from a fixed seed (the loops over seeds).
std::pair<graph::Design, graph::Design> tree_pair(std::uint64_t seed, std::size_t max_sub, std::size_t max_super) {
  std::mt19937_64 rng(seed);
  ts::EngineChoices c(rng);
  return tree_pair(c, max_sub, max_super);
}

/// rapidcheck: a tree pair whose every choice is a pick, as a DesignPair (which rapidcheck can print).
rc::Gen<ts::DesignPair> gen_tree_pair(std::size_t max_sub, std::size_t max_super) {
  return rc::gen::exec([max_sub, max_super] {
    ts::RapidcheckChoices c;
    auto [sub, super] = tree_pair(c, max_sub, max_super);
    return ts::DesignPair{std::move(sub), std::move(super), "tree pair"};
  });
}

std::string show(const graph::Design& sub, const graph::Design& super, std::uint64_t seed) {
  std::ostringstream out;
  out << "seed " << seed << ": sub " << ts::describe(sub) << "; super " << ts::describe(super);
  return out.str();
}

constexpr std::array<Algorithm, 5> kTreeOnly{Algorithm::set, Algorithm::set_naive, Algorithm::fset,
                                             Algorithm::fset_uniform, Algorithm::fset_ranked};

RC_GTEST_PROP(SetAgreement, SetNaiveSetFsetAndRankedFsetGiveOneAnswerOnEveryTreePair, ()) {
  const auto [sub, super, family] = *gen_tree_pair(14, 26);
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000);  // the solvers' seed, not the input's
  RC_TAG(sub.module_count() <= super.module_count() ? "fits by size" : "too big");
  std::optional<Answer> first;
  for (const bool shortcuts : {false, true}) {
    for (const Algorithm a : kTreeOnly) {
      const EmbedResult r = testing::run(sub, super, a, shortcuts, seed);
      RC_ASSERT(r.answer != Answer::undecided);
      if (!first) first = r.answer;
      if (r.answer != *first) RC_FAIL(to_string(a) + " disagrees; " + show(sub, super, seed));
      // A yes's witness is not re-checked: decide() gates it through proofs::check_embedding on these designs.
      if (r.answer == Answer::yes) RC_ASSERT(r.witness.has_value());
    }
  }
  RC_TAG(*first == Answer::yes ? "yes" : "no");
}

TEST(SetAgreement, TwoThousandFixedSeedTreePairsGiveOneAnswerAcrossAlgorithms) {
  // A count that does not depend on RC_PARAMS; about half are yes by construction.
  std::size_t yes = 0;
  for (std::uint64_t seed = 0; seed < 2000; ++seed) {
    const auto [sub, super] = tree_pair(seed * 7919 + 17, 10, 18);
    const EmbedResult reference = testing::run(sub, super, Algorithm::set, false, seed);
    for (const Algorithm a : {Algorithm::set_naive, Algorithm::fset, Algorithm::fset_uniform, Algorithm::fset_ranked}) {
      ASSERT_EQ(testing::run(sub, super, a, false, seed).answer, reference.answer)
          << to_string(a) << " " << show(sub, super, seed);
    }
    if (reference.answer == Answer::yes) ++yes;
  }
  EXPECT_GT(yes, 600U) << "the generator should give plenty of yes-instances";
  EXPECT_LT(yes, 1900U) << "and plenty of no-instances";
}

TEST(SetAgreement, SetAgreesWithTheBruteForceOracleOnTinyTreePairs) {
  for (std::uint64_t seed = 0; seed < 1500; ++seed) {
    const auto [sub, super] = tree_pair(seed * 104729 + 3, proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
    const bool oracle = proofs::brute_force_embedding(sub, super).has_value();
    const EmbedResult r = testing::run(sub, super, Algorithm::set, false, seed);
    ASSERT_EQ(r.answer, oracle ? Answer::yes : Answer::no) << show(sub, super, seed);
  }
}

RC_GTEST_PROP(SetAgreement, AnswersDoNotChangeWhenModulesAreRelabelled, ()) {
  const auto [sub, super, family] = *gen_tree_pair(12, 22);
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000);  // the solvers' seed, not the input's
  const graph::Design sub2 = (*ts::gen_permuted(sub)).first;
  const graph::Design super2 = (*ts::gen_permuted(super)).first;
  for (const Algorithm a : kTreeOnly) {
    const Answer before = testing::run(sub, super, a, false, seed).answer;
    const EmbedResult after = testing::run(sub2, super2, a, false, seed + 1);
    if (after.answer != before) RC_FAIL(to_string(a) + " changed under relabelling; " + show(sub, super, seed));
  }
}

RC_GTEST_PROP(SetAgreement, ATreeMinorOfATreeAlwaysEmbeds, ()) {
  const std::size_t n2 = *rc::gen::inRange<std::size_t>(1, 60);
  const auto [sub, super] = *rc::gen::exec([n2] {
    ts::RapidcheckChoices c;
    graph::Design tree = ts::with_random_functions(ts::random_tree_design(c, n2), c, 0.3);
    graph::Design minor = tree_minor(tree, c, 40);
    return std::pair<graph::Design, graph::Design>(std::move(minor), std::move(tree));
  });
  const auto seed = *rc::gen::inRange<std::uint64_t>(0, 1000);  // the solver's seed, not the input's
  const EmbedResult r = testing::run(sub, super, Algorithm::set, true, seed);
  if (r.answer != Answer::yes)
    RC_FAIL("a minor by construction was refused: " + r.note + "; " + show(sub, super, seed));
}

TEST(SetAgreement, TheTablesAreFilledInAHeavyFirstPostOrder) {
  // The passes stop at the first module whose subtree embeds nowhere; the order must be a post-order (every row
  // filled after its children's) that finishes a larger child's subtree before a smaller sibling's starts.
  std::mt19937_64 rng(2207);
  for (int i = 0; i < 200; ++i) {
    const graph::Design sub = test_support::random_tree_design(rng, 1 + static_cast<std::size_t>(i));
    const auto root = static_cast<std::uint32_t>(static_cast<std::size_t>(i) * 31 % sub.module_count());
    const detail::tree_tables::RootedSub s = detail::tree_tables::root_sub(sub, root);
    ASSERT_EQ(s.post_order.size(), sub.module_count());
    std::vector<std::size_t> at(sub.module_count(), SIZE_MAX);
    for (std::size_t k = 0; k < s.post_order.size(); ++k) at[s.post_order[k]] = k;
    ASSERT_EQ(s.post_order.back(), root);
    for (std::uint32_t v = 0; v < sub.module_count(); ++v) {
      ASSERT_NE(at[v], SIZE_MAX);
      const auto kids = s.children(v);
      for (const std::uint32_t c : kids) {
        ASSERT_LT(at[c], at[v]);
        // inside v's block of positions (at[v] − size(v), at[v]]: by induction every subtree is one block
        ASSERT_GE(at[c] + s.subtree_size[v], at[v] + 1);
        for (const std::uint32_t d : kids) {
          if (s.subtree_size[c] > s.subtree_size[d]) {
            ASSERT_LT(at[c], at[d] + 1 - s.subtree_size[d]) << i;
          }
        }
      }
    }
  }
}

}  // namespace
}  // namespace mrs::embedding
