// SPDX-License-Identifier: BSD-3-Clause
// The docs/design/embedding.md cost model (iterations, messages, energy) of SET, naive SET, FSET and ranked FSET,
// FSET's determinism for a seed, and limits giving undecided rather than a guess.

#include <gtest/gtest.h>

#include <cstdint>
#include <set>
#include <tuple>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/test_support/classic_designs.hpp"
#include "set_test_helpers.hpp"

namespace mrs::embedding {
namespace {

namespace ts = mrs::test_support;
using testing::run;
using testing::spider;

TEST(CostModel, TwoPassSetSendsOneMessagePerDirectedLinkPerSubModule) {
  const graph::Design sub = spider({2, 2, 2});
  const graph::Design super = spider({2, 2, 3, 1});
  const EmbedResult r = run(sub, super, Algorithm::set);
  ASSERT_EQ(r.answer, Answer::yes);
  EXPECT_EQ(r.stats.iterations, 1U);
  EXPECT_EQ(r.stats.messages, 2U * sub.module_count() * (super.module_count() - 1));
  EXPECT_DOUBLE_EQ(r.stats.energy, 0.2 * static_cast<double>(r.stats.messages) + 0.8 * 7.0);
}

TEST(CostModel, ANoCostsOnlyTheMessagesSent) {
  const EmbedResult r = run(spider({2, 2, 2}), spider({4, 1, 1}), Algorithm::set);
  ASSERT_EQ(r.answer, Answer::no);
  EXPECT_EQ(r.stats.messages % (2U * 6U), 0U) << "whole passes of 2(|M2| - 1) messages";
  EXPECT_DOUBLE_EQ(r.stats.energy, 0.2 * static_cast<double>(r.stats.messages));
}

TEST(CostModel, NaiveSetTriesEveryRootingBeforeSayingNo) {
  const graph::Design super = spider({4, 1, 1});
  const EmbedResult r = run(spider({2, 2, 2}), super, Algorithm::set_naive);
  ASSERT_EQ(r.answer, Answer::no);
  EXPECT_EQ(r.stats.iterations, super.module_count());
  EXPECT_EQ(r.stats.messages % (super.module_count() - 1), 0U) << "whole bottom-up passes";
}

TEST(CostModel, RankedFsetSkipsRootsThatFailANecessaryCondition) {
  // Only the centre of spider(4,1,1) has degree 3, and its branches (4, 1, 1 modules) cannot hold three legs of
  // two: no module can hold the centre of spider(2,2,2), so ranked FSET says no without a single rooting.
  const EmbedResult no = run(spider({2, 2, 2}), spider({4, 1, 1}), Algorithm::fset_ranked);
  EXPECT_EQ(no.answer, Answer::no);
  EXPECT_EQ(no.stats.iterations, 0U);
  // In spider(2,2,3) the centre is the only candidate, and its rooting succeeds.
  const EmbedResult yes = run(spider({2, 2, 2}), spider({2, 2, 3}), Algorithm::fset_ranked);
  EXPECT_EQ(yes.answer, Answer::yes);
  EXPECT_EQ(yes.stats.iterations, 1U);
}

TEST(CostModel, EveryRootedVariantStopsAtTheFirstSuccessfulRooting) {
  const graph::Design super = graph::random_polycube_tree(120, 4);
  for (const Algorithm a : {Algorithm::set_naive, Algorithm::fset, Algorithm::fset_uniform, Algorithm::fset_ranked}) {
    const EmbedResult r = run(super, super, a);
    ASSERT_EQ(r.answer, Answer::yes) << to_string(a);
    EXPECT_GE(r.stats.iterations, 1U);
    EXPECT_LE(r.stats.iterations, super.module_count());
    EXPECT_DOUBLE_EQ(r.stats.energy, 0.2 * static_cast<double>(r.stats.messages) + 0.8 * 120.0) << to_string(a);
  }
}

TEST(Fset, TheSameSeedGivesTheSameWorkAndWitness) {
  const graph::Design sub = ts::path_design(6);
  const graph::Design super = graph::random_polycube_tree(300, 11);
  EmbedParams p;
  p.algorithm = Algorithm::fset;
  p.ts_percent = 5;
  p.seed = 42;
  const EmbedResult a = decide(sub, super, p);
  // Runs with other seeds in between: nothing but the seed may carry the random choices (no global engine).
  // What a seed chooses: the work and the embedding found (the images of the sub's modules).
  using Outcome = std::tuple<std::uint64_t, std::uint64_t, std::vector<std::uint32_t>>;
  const auto outcome = [](const EmbedResult& r) {
    std::vector<std::uint32_t> image;
    if (r.witness) {
      for (const graph::ModuleId m : r.witness->image) image.push_back(m.value);
    }
    return Outcome{r.stats.iterations, r.stats.messages, image};
  };
  std::set<Outcome> work;
  work.insert(outcome(a));
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    EmbedParams other = p;
    other.seed = seed;
    const EmbedResult r = decide(sub, super, other);
    ASSERT_EQ(r.answer, Answer::yes) << "seed " << seed;
    work.insert(outcome(r));
  }
  const EmbedResult b = decide(sub, super, p);
  ASSERT_EQ(a.answer, Answer::yes);
  ASSERT_EQ(b.answer, Answer::yes);
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  EXPECT_EQ(a.stats.messages, b.stats.messages);
  EXPECT_EQ(a.witness, b.witness);
  // ... and the seed does choose: some other seed takes another amount of work or finds another embedding.
  EXPECT_GT(work.size(), 1U);
}

TEST(Fset, TrainingSampleSizeMustBeAPercentage) {
  EmbedParams p;
  p.algorithm = Algorithm::fset;
  for (const double bad : {0.0, -5.0, 101.0}) {
    p.ts_percent = bad;
    EXPECT_THROW((void)decide(ts::path_design(2), ts::path_design(3), p), InputError) << bad;
  }
}

TEST(Limits, AZeroTimeLimitGivesUndecidedNeverAGuess) {
  const graph::Design sub = graph::random_polycube_tree(50, 5);
  const graph::Design super = graph::random_polycube_tree(200, 6);
  for (const Algorithm a :
       {Algorithm::set, Algorithm::set_naive, Algorithm::fset, Algorithm::fset_uniform, Algorithm::fset_ranked}) {
    EmbedParams p;
    p.algorithm = a;
    p.necessary_conditions = false;
    p.deadline = mrs::Deadline::after(0.0);
    const EmbedResult r = decide(sub, super, p);
    EXPECT_EQ(r.answer, Answer::undecided) << to_string(a);
    EXPECT_FALSE(r.witness);
    EXPECT_FALSE(r.note.empty());
  }
}

TEST(Limits, NecessaryConditionsAnswerNoWithoutAnyMessage) {
  EmbedParams p;
  p.algorithm = Algorithm::set;
  const EmbedResult r = decide(ts::star_design(3), ts::path_design(10), p);
  EXPECT_EQ(r.answer, Answer::no);
  EXPECT_EQ(r.stats.messages, 0U);
  EXPECT_NE(r.note.find("necessary condition"), std::string::npos) << r.note;
}

}  // namespace
}  // namespace mrs::embedding
