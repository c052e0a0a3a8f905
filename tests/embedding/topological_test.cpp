// The topological search of `auto` and the exit condition (issue 11 item 3): the search's every yes is a real
// embedding (checker and brute-force oracle), the exit condition's every no is a real no (oracle), and every
// catalogue pair is decided.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

// The stages are private to embedding/; the tests reach them through their headers on purpose.
#include "../../embedding/src/exit_condition.hpp"
#include "../../embedding/src/topological.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/design_generators.hpp"
#include "mrs/test_support/embedding_oracle.hpp"
#include "mrs/test_support/lattice_families.hpp"

namespace mrs::embedding {
namespace {

using graph::Design;
namespace ts = mrs::test_support;

ts::OracleEmbedding plain(const proofs::EmbeddingWitness& w) {
  ts::OracleEmbedding e;
  e.image = w.image;
  for (const auto& p : w.paths) e.paths.push_back(p.path);
  return e;
}

TEST(Topological, EveryYesIsAnEmbeddingAndItFindsMostOfThem) {
  std::mt19937_64 rng(1111);
  int oracle_yes = 0;
  int found = 0;
  for (int i = 0; i < 3000; ++i) {
    const ts::DesignPair pair = ts::random_design_pair(rng, ts::kOracleMaxSub, ts::kOracleMaxSuper);
    const bool yes = ts::brute_force_embedding(pair.sub, pair.super).has_value();
    oracle_yes += yes ? 1 : 0;
    const auto out = detail::find_topological_embedding(pair.sub, pair.super, {std::nullopt, 20'000, 7});
    if (!out.witness) continue;
    ++found;
    ASSERT_TRUE(yes) << pair;
    ASSERT_TRUE(proofs::check_embedding(pair.sub, pair.super, *out.witness).ok) << pair;
    ASSERT_EQ(ts::embedding_violation(pair.sub, pair.super, plain(*out.witness)), "") << pair;
  }
  std::printf("topological search: %d found of %d oracle yes (3000 pairs)\n", found, oracle_yes);
  // Incomplete, but on tiny pairs with restarts it should miss few.
  EXPECT_GT(found, oracle_yes * 8 / 10);
}

RC_GTEST_PROP(Topological, NeverClaimsWhatTheOracleRejects, ()) {
  const ts::DesignPair pair = *ts::gen_design_pair(ts::kOracleMaxSub, ts::kOracleMaxSuper);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
  const auto out = detail::find_topological_embedding(pair.sub, pair.super, {std::nullopt, 5'000, seed});
  if (out.witness) {
    RC_ASSERT(proofs::check_embedding(pair.sub, pair.super, *out.witness).ok);
    RC_ASSERT(ts::brute_force_embedding(pair.sub, pair.super).has_value());
  }
}

TEST(Topological, FoldsASmallChairIntoALargerOne) {
  // chair 30's seat sensor sits in the seat, chair 100's in the backrest: no placement, no stretch, no
  // monomorphism, but the seat folds into the backrest.
  const Design sub = graph::make_design("chair", 30);
  const Design super = graph::make_design("chair", 100);
  const auto out = detail::find_topological_embedding(sub, super, {std::nullopt, 2'000'000, 1});
  ASSERT_TRUE(out.witness) << out.note;
  EXPECT_TRUE(proofs::check_embedding(sub, super, *out.witness).ok);
}

TEST(ExitCondition, EveryNoIsTrueAgainstTheTopologicalMinorOracle) {
  std::mt19937_64 rng(2222);
  int noes = 0;
  for (int i = 0; i < 4000; ++i) {
    const ts::DesignPair pair = ts::random_design_pair(rng, ts::kOracleMaxSub, ts::kOracleMaxSuper);
    const std::string why = detail::failed_exit_condition(pair.sub, pair.super);
    if (why.empty()) continue;
    ++noes;
    ASSERT_FALSE(ts::brute_force_embedding(pair.sub, pair.super).has_value()) << why << "\n" << pair;
  }
  std::printf("exit-condition noes: %d of 4000\n", noes);
  EXPECT_GT(noes, 100);
}

RC_GTEST_PROP(ExitCondition, ItsNoIsANo, ()) {
  const ts::DesignPair pair = *ts::gen_design_pair(ts::kOracleMaxSub, ts::kOracleMaxSuper);
  const std::string why = detail::failed_exit_condition(pair.sub, pair.super);
  if (!why.empty()) RC_ASSERT_FALSE(ts::brute_force_embedding(pair.sub, pair.super).has_value());
}

TEST(ExitCondition, RefutesTheSmallMtranChairInTheLargerOne) {
  // mtran-chair 100's only grip of degree 4 is the one grip 30's lower grip (degree 4) can take; one of its four
  // exits leads only to a sensing corner, which both of chair 30's sensors must take: three exits for four links.
  const std::string why =
      detail::failed_exit_condition(graph::make_design("mtran-chair", 30), graph::make_design("mtran-chair", 100));
  EXPECT_FALSE(why.empty());
  EmbedParams p;
  p.time_limit_seconds = 10.0;
  const EmbedResult r = decide(graph::make_design("mtran-chair", 30), graph::make_design("mtran-chair", 100), p);
  EXPECT_EQ(r.answer, Answer::no) << r.note;
  EXPECT_EQ(r.stage, Stage::necessary);
}

// Every catalogue pair must be decided. Not a timing test: a generous limit, only the answer is asserted.
TEST(Catalogue, EveryPairIsDecided) {
  int decided = 0;
  for (const auto& pair : ts::lattice_family("catalogue")) {
    EmbedParams p;
    p.time_limit_seconds = 30.0;
    const EmbedResult r = decide(pair.sub, pair.super, p);
    EXPECT_NE(r.answer, Answer::undecided) << pair.name << ": " << r.note;
    // A yes's witness is not re-checked: decide() gates it through proofs::check_embedding on these designs.
    if (r.answer == Answer::yes) {
      EXPECT_TRUE(r.witness) << pair.name;
    }
    decided += r.answer != Answer::undecided ? 1 : 0;
  }
  EXPECT_EQ(decided, 24);
}

}  // namespace
}  // namespace mrs::embedding
