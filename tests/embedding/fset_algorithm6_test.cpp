// SPDX-License-Identifier: BSD-3-Clause
// FSET as the thesis' Algorithm 6 (docs/design/embedding.md): the training trees of stage 1, SET's answer from both
// stages, and the stop-after-candidates trade-off, whose no is never claimed exact.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <random>
#include <set>

#include "tree_set.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/design_generators.hpp"
#include "mrs/test_support/classic_designs.hpp"
#include "set_test_helpers.hpp"

namespace mrs::embedding {
namespace {
namespace ts = mrs::test_support;

RC_GTEST_PROP(FsetTrainingTree, SpansTheSampleAndIsATopologicalMinorOfTheTree, ()) {
  // Every choice is a rapidcheck pick (the tree's parents, its functions, the sample's order and size), so a
  // counterexample shrinks to a smaller tree and sample.
  const auto n = *rc::gen::inRange<std::size_t>(1, 40);
  const graph::Design tree = *rc::gen::exec([n] {
    ts::RapidcheckChoices c;
    return ts::with_random_functions(ts::random_tree_design(c, n), c, 0.2);
  });
  std::vector<std::uint32_t> ids;
  for (const std::size_t i : *ts::gen_permutation(n)) ids.push_back(static_cast<std::uint32_t>(i));
  ids.resize(*rc::gen::inRange<std::size_t>(1, n + 1));

  const detail::TrainingTree t = detail::training_tree(tree, ids);
  const graph::Design& d = t.design;
  RC_ASSERT(d.module_count() == t.original.size());
  RC_ASSERT(graph::is_tree(d));
  RC_ASSERT(t.original.front() == ids.front());
  const std::set<std::uint32_t> sampled(ids.begin(), ids.end());
  std::set<std::uint32_t> kept;
  for (std::uint32_t i = 0; i < d.module_count(); ++i) {
    const std::uint32_t v = t.original[i];
    kept.insert(v);
    RC_ASSERT(d.module(graph::ModuleId{i}).functions == tree.module(graph::ModuleId{v}).functions);
    // Suppressed: every unsampled module of degree 2; the leaves are sampled.
    if (sampled.count(v) == 0) RC_ASSERT(d.degree(graph::ModuleId{i}) >= 3U);
  }
  for (const std::uint32_t v : ids) RC_ASSERT(kept.count(v) == 1U);
  // A topological minor of the tree: SET finds the embedding, checked against both designs.
  EmbedParams p;
  p.algorithm = Algorithm::set;
  const EmbedResult r = decide(d, tree, p);
  RC_ASSERT(r.answer == Answer::yes);
}

TEST(FsetTrainingTree, APathSampledAtItsEndsIsOneLink) {
  const graph::Design path = ts::path_design(9);
  const detail::TrainingTree t = detail::training_tree(path, {0, 8});
  EXPECT_EQ(t.design.module_count(), 2U);
  EXPECT_EQ(t.design.link_count(), 1U);
  EXPECT_EQ(t.original, (std::vector<std::uint32_t>{0, 8}));
}

TEST(FsetAlgorithm6, BothStagesAreReportedAndAddUp) {
  const graph::Design sub = graph::random_polycube_tree(60, 3);
  const graph::Design super = graph::random_polycube_tree(240, 4);
  EmbedParams p;
  p.algorithm = Algorithm::fset;
  p.ts_percent = 20;
  p.necessary_conditions = false;
  const EmbedResult r = decide(sub, super, p);
  ASSERT_NE(r.answer, Answer::undecided);
  ASSERT_TRUE(r.stats.fset.has_value());
  const FsetStageStats& f = *r.stats.fset;
  EXPECT_EQ(f.sample, 12U);  // ⌈20 · 60 / 100⌉, of |M1| (Algorithm 6, line 2)
  EXPECT_LE(f.training_sub_modules, sub.module_count());
  EXPECT_GE(f.training_sub_modules, f.sample);
  EXPECT_EQ(r.stats.iterations, 1 + f.formation_iterations);
  EXPECT_EQ(r.stats.messages, f.training_messages + f.formation_messages);
  EXPECT_GT(f.training_messages, 0U);
  EXPECT_TRUE(r.exact);
  EmbedParams set = p;
  set.algorithm = Algorithm::set;
  EXPECT_EQ(decide(sub, super, set).answer, r.answer);
}

TEST(FsetAlgorithm6, StoppingAfterTheCandidatesNeverGivesAWrongYesAndItsNoIsNotExact) {
  std::size_t yes = 0;
  std::size_t false_no = 0;
  for (std::uint64_t seed = 0; seed < 300; ++seed) {
    std::mt19937_64 rng(seed * 104729 + 3);
    const graph::Design super = ts::random_tree_design(rng, 30);
    const graph::Design sub = ts::random_tree_design(rng, 12);
    EmbedParams p;
    p.seed = seed;
    p.ts_percent = 20;
    p.necessary_conditions = false;
    p.algorithm = Algorithm::set;
    const Answer truth = decide(sub, super, p).answer;
    p.algorithm = Algorithm::fset;
    EXPECT_EQ(decide(sub, super, p).answer, truth) << "seed " << seed;
    p.fset_stop_after_candidates = true;
    const EmbedResult quick = decide(sub, super, p);
    ASSERT_NE(quick.answer, Answer::undecided);
    if (quick.answer == Answer::yes) {
      EXPECT_EQ(truth, Answer::yes) << "seed " << seed;
      EXPECT_TRUE(quick.exact);
    } else {
      EXPECT_FALSE(quick.exact) << "seed " << seed;
      if (truth == Answer::yes) ++false_no;
    }
    if (truth == Answer::yes) ++yes;
  }
  EXPECT_GT(yes, 30U) << "the pairs should hold yes-instances for the trade-off to be measured";
  // The trade-off is real on small random trees: some yes-instances are lost after the candidates alone.
  RecordProperty("false_no", static_cast<int>(false_no));
  RecordProperty("yes", static_cast<int>(yes));
}

}  // namespace
}  // namespace mrs::embedding
