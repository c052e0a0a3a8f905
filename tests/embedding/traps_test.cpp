// SPDX-License-Identifier: BSD-3-Clause
// The traps of docs/design/embedding.md ("Trees: exact two-pass SET"): inputs on which a plausible but wrong SET gives
// the wrong answer.

#include <gtest/gtest.h>

#include "mrs/core/error.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/classic_designs.hpp"
#include "set_test_helpers.hpp"

namespace mrs::embedding {
namespace {

using testing::kTreeAlgorithms;
using testing::run;
using testing::spider;
namespace ts = mrs::test_support;

TEST(Traps, APathOfThreeEmbedsInAPathOfThreeWithEveryTreeAlgorithm) {
  // Rooting both paths at module 0 puts the sub's root on an end; only the top-down pass (or the right rooting)
  // sees that the middle of the super-path must hold the middle of the sub-path.
  for (const Algorithm a : kTreeAlgorithms) {
    const EmbedResult r = run(ts::path_design(3), ts::path_design(3), a);
    EXPECT_EQ(r.answer, Answer::yes) << to_string(a);
    // decide() gates the witness through proofs::check_embedding; what this trap tests is the answer.
    EXPECT_TRUE(r.witness) << to_string(a);
  }
}

TEST(Traps, ThreeLegsOfLengthTwoDoNotFitALongLegAndTwoShortOnes) {
  // Each leg of spider(2,2,2) alone fits the long leg of spider(4,1,1); together they need three long branches.
  for (const Algorithm a : kTreeAlgorithms) {
    EXPECT_EQ(run(spider({2, 2, 2}), spider({4, 1, 1}), a).answer, Answer::no) << to_string(a);
  }
}

TEST(Traps, ThreeLegsOfLengthTwoFitLegsOfTwoTwoAndThree) {
  for (const Algorithm a : kTreeAlgorithms) {
    const EmbedResult r = run(spider({2, 2, 2}), spider({2, 2, 3}), a);
    EXPECT_EQ(r.answer, Answer::yes) << to_string(a);
    ASSERT_TRUE(r.witness);
    EXPECT_EQ(r.witness->image[0], graph::ModuleId{0}) << "the centre can only go to the centre";
  }
}

TEST(Traps, AStarWithThreeLeavesEmbedsInK4ButNotInItsSpanningPath) {
  const graph::Design star = ts::star_design(3);
  const graph::Design k4 = ts::complete_design(4);
  const EmbedResult exact = run(star, k4, Algorithm::exact);
  EXPECT_EQ(exact.answer, Answer::yes);
  EXPECT_EQ(run(star, k4, Algorithm::automatic).answer, Answer::yes);
  // The spanning path 0-1-2-3 of K4 has no module of degree 3.
  EXPECT_EQ(run(star, ts::path_design(4), Algorithm::set).answer, Answer::no);
}

TEST(Traps, SpanningModeNeverTurnsANoOnASpanningTreeIntoANo) {
  EmbedParams p;
  p.algorithm = Algorithm::spanning;
  p.spanning_trees = 1;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    p.seed = seed;
    const EmbedResult r = decide(ts::star_design(3), ts::complete_design(4), p);
    EXPECT_NE(r.answer, Answer::no) << "seed " << seed;
  }
}

TEST(Traps, SpanningModeIsUndecidedWhenTheSubDesignHasACycle) {
  EmbedParams p;
  p.algorithm = Algorithm::spanning;
  EXPECT_EQ(decide(ts::cycle_design(3), ts::complete_design(4), p).answer, Answer::undecided);
}

TEST(Traps, ATriangleDoesNotEmbedInAPath) {
  for (const bool shortcuts : {true, false}) {
    EXPECT_EQ(run(ts::cycle_design(3), ts::path_design(6), Algorithm::automatic, shortcuts).answer, Answer::no);
    EXPECT_EQ(run(ts::cycle_design(3), ts::path_design(6), Algorithm::exact, shortcuts).answer, Answer::no);
  }
}

TEST(Traps, FunctionsAtBothEndsOfALinkMayBeFarApartInTheSuperDesign) {
  const graph::Design sub = ts::with_functions(ts::path_design(2), {{"grip"}, {"sense"}});
  const graph::Design super = ts::with_functions(ts::path_design(5), {{"grip"}, {}, {}, {}, {"sense"}});
  for (const Algorithm a : kTreeAlgorithms) {
    const EmbedResult r = run(sub, super, a);
    ASSERT_EQ(r.answer, Answer::yes) << to_string(a);
    ASSERT_EQ(r.witness->paths.size(), 1U);
    EXPECT_EQ(r.witness->paths[0].path.size(), 5U) << "the path runs through the unlabelled interior";
  }
}

TEST(Traps, AFunctionInTheMiddleOfTheSubPathCannotSitAtAnEndOfTheSuperPath) {
  const graph::Design sub = ts::with_functions(ts::path_design(3), {{}, {"grip"}, {}});
  const graph::Design super = ts::with_functions(ts::path_design(6), {{"grip"}, {}, {}, {}, {}, {}});
  for (const Algorithm a : kTreeAlgorithms) {
    EXPECT_EQ(run(sub, super, a).answer, Answer::no) << to_string(a);
  }
}

TEST(Traps, AFunctionNeededAtAPathEndIsFoundAtTheFarEnd) {
  // sub: grip at one end; super: grip only at the last module. The sub's other end must go inwards.
  const graph::Design sub = ts::with_functions(ts::path_design(3), {{"grip"}, {}, {}});
  const graph::Design super = ts::with_functions(ts::path_design(4), {{}, {}, {}, {"grip"}});
  for (const Algorithm a : kTreeAlgorithms) {
    const EmbedResult r = run(sub, super, a);
    ASSERT_EQ(r.answer, Answer::yes) << to_string(a);
    EXPECT_EQ(r.witness->image[0], graph::ModuleId{3}) << to_string(a);
  }
}

TEST(Traps, TreeOnlyAlgorithmsRejectAGraphWithACycle) {
  for (const Algorithm a : {Algorithm::set, Algorithm::set_naive, Algorithm::fset, Algorithm::fset_ranked}) {
    EXPECT_THROW((void)run(ts::path_design(2), ts::cycle_design(4), a), InputError) << to_string(a);
  }
}

TEST(Traps, TheEmptyDesignEmbedsEverywhere) {
  const graph::Design empty = graph::Design::with_links("empty", {}, {});
  const EmbedResult r = run(empty, ts::path_design(2), Algorithm::automatic);
  EXPECT_EQ(r.answer, Answer::yes);
  ASSERT_TRUE(r.witness);
  EXPECT_TRUE(r.witness->image.empty());
}

TEST(Traps, AlgorithmNamesRoundTrip) {
  for (const Algorithm a :
       {Algorithm::automatic, Algorithm::set, Algorithm::set_naive, Algorithm::fset, Algorithm::fset_uniform,
        Algorithm::fset_ranked, Algorithm::exact, Algorithm::spanning, Algorithm::placement, Algorithm::monomorphism,
        Algorithm::stretch, Algorithm::topological}) {
    EXPECT_EQ(algorithm_from_string(to_string(a)), a);
  }
  EXPECT_FALSE(algorithm_from_string("vf2"));
}

}  // namespace
}  // namespace mrs::embedding
