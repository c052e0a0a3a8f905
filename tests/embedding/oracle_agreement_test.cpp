// SPDX-License-Identifier: BSD-3-Clause
// The complete search against the brute-force oracle of proofs/ (docs/design/embedding.md, docs/design/invariants.md):
// same answer on every small pair, every yes witness accepted by proofs::check_embedding and by the independent
// validator, answers unchanged by relabelling either design.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdio>
#include <random>

#include "exact_search.hpp"
#include "mrs/proofs/embedding_oracle.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/classic_designs.hpp"
#include "mrs/test_support/design_generators.hpp"

namespace {

using mrs::embedding::Answer;
using mrs::embedding::detail::exact_search;
using mrs::embedding::detail::StageOutcome;
namespace ts = mrs::test_support;
namespace proofs = mrs::proofs;

// Empty when the search agrees with the oracle and its witness is valid; otherwise what went wrong. `embeds`
// receives the oracle's answer.
std::string disagreement(const ts::DesignPair& pair, bool* embeds = nullptr) {
  const StageOutcome out = exact_search(pair.sub, pair.super, {});
  const auto oracle = proofs::brute_force_embedding(pair.sub, pair.super);
  if (embeds != nullptr) *embeds = oracle.has_value();
  if (out.answer == Answer::undecided) return "undecided without limits: " + out.note;
  if ((out.answer == Answer::yes) != oracle.has_value())
    return std::string("search says ") + (out.answer == Answer::yes ? "yes" : "no") + ", oracle says " +
           (oracle ? "yes" : "no") + " (" + out.note + ")";
  if (oracle) {
    const std::string oracle_violation = proofs::embedding_violation(pair.sub, pair.super, *oracle);
    if (!oracle_violation.empty()) return "oracle witness invalid: " + oracle_violation;
  }
  if (out.witness) {
    const auto check = mrs::proofs::check_embedding(pair.sub, pair.super, *out.witness);
    if (!check.ok) return "checker rejects the witness: " + check.reason;
    const std::string violation =
        proofs::embedding_violation(pair.sub, pair.super, proofs::plain_embedding(pair.sub, *out.witness));
    if (!violation.empty()) return "validator rejects the witness: " + violation;
  }
  return {};
}

TEST(ExactSearchOracle, AgreesWithTheBruteForceOracleOnTenThousandSmallPairs) {
  constexpr std::uint64_t kSeed = 20221214;
  constexpr int kPairs = 10'000;
  std::mt19937_64 rng(kSeed);
  int yes = 0;
  int failures = 0;
  for (int i = 0; i < kPairs && failures < 5; ++i) {
    const ts::DesignPair pair = ts::random_design_pair(rng, proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
    bool embeds = false;
    const std::string problem = disagreement(pair, &embeds);
    yes += embeds ? 1 : 0;
    if (!problem.empty()) {
      ++failures;
      ADD_FAILURE() << "pair " << i << " (seed " << kSeed << "): " << problem << "\n  " << pair;
    }
  }
  std::printf("[ oracle   ] %d pairs, %d yes, %d no (seed %llu)\n", kPairs, yes, kPairs - yes,
              static_cast<unsigned long long>(kSeed));
  // Both answers must be well represented, or the comparison proves little.
  EXPECT_GT(yes, kPairs / 5);
  EXPECT_GT(kPairs - yes, kPairs / 5);
}

RC_GTEST_PROP(ExactSearchOracle, AgreesWithTheOracleOnRandomPairs, ()) {
  const auto pair = *ts::gen_design_pair(proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
  const std::string problem = disagreement(pair);
  RC_ASSERT(problem == std::string{});
}

RC_GTEST_PROP(ExactSearchOracle, AnswersAreUnchangedByRelabellingEitherDesign, ()) {
  const auto pair = *ts::gen_design_pair(7, 12);
  const auto sub = (*ts::gen_permuted(pair.sub)).first;
  const auto super = (*ts::gen_permuted(pair.super)).first;
  const Answer before = exact_search(pair.sub, pair.super, {}).answer;
  const StageOutcome after = exact_search(sub, super, {});
  RC_ASSERT(before != Answer::undecided);
  RC_ASSERT(after.answer == before);
  if (after.witness) RC_ASSERT(mrs::proofs::check_embedding(sub, super, *after.witness).ok);
}

RC_GTEST_PROP(ExactSearchOracle, EveryYesOnMediumPairsCarriesAWitnessTheCheckerAccepts, ()) {
  const auto pair = *ts::gen_design_pair(10, 20);
  const StageOutcome out = exact_search(pair.sub, pair.super, {});
  RC_ASSERT(out.answer != Answer::undecided);
  RC_ASSERT((out.answer == Answer::yes) == out.witness.has_value());
  if (out.witness) {
    RC_ASSERT(mrs::proofs::check_embedding(pair.sub, pair.super, *out.witness).ok);
    const auto plain = proofs::plain_embedding(pair.sub, *out.witness);
    RC_ASSERT(proofs::embedding_violation(pair.sub, pair.super, plain) == std::string{});
  }
}

TEST(EmbeddingOracle, FindsAndRejectsTheClassicCases) {
  EXPECT_TRUE(proofs::brute_force_embedding(ts::complete_design(4), ts::grid_design(3, 2)).has_value() == false);
  EXPECT_TRUE(proofs::brute_force_embedding(ts::cycle_design(6), ts::grid_design(3, 2)).has_value());
  EXPECT_FALSE(proofs::brute_force_embedding(ts::star_design(3), ts::path_design(4)).has_value());
  EXPECT_TRUE(proofs::brute_force_embedding(ts::star_design(3), ts::complete_design(4)).has_value());
  EXPECT_FALSE(proofs::brute_force_embedding(ts::cycle_design(3), ts::path_design(6)).has_value());
}

TEST(EmbeddingOracle, ValidatorRejectsEachKindOfBrokenWitness) {
  const auto sub = ts::cycle_design(3);
  const auto super = ts::with_functions(ts::cycle_design(5), {{"grip"}});
  const auto good = proofs::brute_force_embedding(sub, super);
  ASSERT_TRUE(good.has_value());
  EXPECT_EQ(proofs::embedding_violation(sub, super, *good), "");

  auto dropped = *good;
  dropped.paths.pop_back();
  EXPECT_NE(proofs::embedding_violation(sub, super, dropped), "");

  auto clash = *good;
  clash.image[1] = clash.image[0];
  EXPECT_NE(proofs::embedding_violation(sub, super, clash), "");

  const auto picky = ts::with_functions(sub, {{}, {}, {"grip", "wheel"}});
  EXPECT_NE(proofs::embedding_violation(picky, super, *good), "");

  auto broken_link = *good;  // a path jumping over a vertex uses a missing link
  for (auto& p : broken_link.paths) {
    if (p.size() > 2) {
      p.erase(p.begin() + 1);
      break;
    }
  }
  EXPECT_NE(proofs::embedding_violation(sub, super, broken_link), "");
}

}  // namespace
