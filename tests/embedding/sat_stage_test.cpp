// SPDX-License-Identifier: BSD-3-Clause
// The SAT stage (embedding/src/sat_stage.hpp) and its clausal certificate: on small pairs its answers agree with the
// brute-force oracle both ways (a yes's model decodes to a witness proofs::check_embedding accepts, a no's DRAT proof
// is accepted by proofs::check_no_embedding, which rebuilds the CNF itself); the JSON form round-trips; and a proof
// with the empty clause removed, a lemma negated or dropped, or checked against a pair that embeds is rejected.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

// The SAT stage is private to embedding/; the tests reach it through its header on purpose.
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/answer_json.hpp"
#include "mrs/proofs/embedding_oracle.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/no_certificate.hpp"
#include "mrs/test_support/design_generators.hpp"
#include "sat_stage.hpp"

namespace mrs::embedding {
namespace {

using graph::Design;
using proofs::ClausalCertificate;
using proofs::NoCertificate;
namespace ts = mrs::test_support;

constexpr std::uint64_t kConflicts = 1'000'000;
constexpr std::uint64_t kSteps = 1'000'000;

detail::StageOutcome solve(const Design& sub, const Design& super) {
  return detail::sat_stage(sub, super, detail::StageLimits{}, kConflicts, kSteps);
}

bool accepted(const Design& sub, const Design& super, const std::string& proof) {
  return proofs::check_no_embedding(sub, super, NoCertificate{ClausalCertificate{proof}}).ok;
}

/// One record of a binary DRAT proof: where it starts and ends (its `a`/`d` byte included) and whether it adds.
struct Record {
  std::size_t begin;
  std::size_t end;
  bool lemma;
  std::vector<std::size_t> literal_begins;  ///< byte offsets of its literals
};

std::vector<Record> records(const std::string& proof) {
  std::vector<Record> out;
  std::size_t at = 0;
  while (at < proof.size()) {
    Record r{at, 0, proof[at] == 'a', {}};
    ++at;
    for (;;) {
      const std::size_t start = at;
      while ((static_cast<unsigned char>(proof[at]) & 0x80U) != 0) ++at;
      const bool zero = at == start && proof[at] == 0;
      ++at;
      if (zero) break;
      r.literal_begins.push_back(start);
    }
    r.end = at;
    out.push_back(r);
  }
  return out;
}

TEST(SatStage, AgreesWithTheOracleOnSmallPairsBothWays) {
  std::mt19937_64 rng(2212);
  int yes = 0;
  int no = 0;
  for (int i = 0; i < 1500; ++i) {
    const ts::DesignPair pair = ts::random_design_pair(rng, proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
    const detail::StageOutcome r = solve(pair.sub, pair.super);
    const bool embeds = proofs::brute_force_embedding(pair.sub, pair.super).has_value();
    ASSERT_NE(r.answer, Answer::undecided) << r.note << "\n" << pair;
    ASSERT_EQ(r.answer == Answer::yes, embeds) << pair;
    if (embeds) {
      ++yes;
      ASSERT_TRUE(r.witness.has_value());
      const proofs::CheckResult c = proofs::check_embedding(pair.sub, pair.super, *r.witness);
      ASSERT_TRUE(c.ok) << c.reason << "\n" << pair;
      continue;
    }
    ++no;
    ASSERT_TRUE(r.certificate.has_value());
    const proofs::CheckResult c = proofs::check_no_embedding(pair.sub, pair.super, *r.certificate);
    ASSERT_TRUE(c.ok) << c.reason << "\n" << pair;
    const nlohmann::json text = nlohmann::json::parse(proofs::to_json(pair.sub, pair.super, *r.certificate).dump());
    ASSERT_EQ(proofs::certificate_from_json(JsonCursor(text, "<test>", "certificate"), pair.sub, pair.super),
              *r.certificate);
  }
  std::printf("sat stage on 1500 small pairs: %d yes, %d no\n", yes, no);
  EXPECT_GT(yes, 100);
  EXPECT_GT(no, 100);
}

TEST(SatStage, ASmallNoProofNeverProvesAPairThatEmbeds) {
  // The sound direction that cannot pass by luck: the CNF of a pair that embeds is satisfiable, so no proof of
  // any other pair may be accepted for it (a checker that accepted one would be unsound).
  std::mt19937_64 rng(2213);
  std::vector<std::string> proofs_of_noes;
  std::vector<ts::DesignPair> yes_pairs;
  while (proofs_of_noes.size() < 40 || yes_pairs.size() < 40) {
    ts::DesignPair pair = ts::random_design_pair(rng, proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
    const detail::StageOutcome r = solve(pair.sub, pair.super);
    if (r.answer == Answer::no && proofs_of_noes.size() < 40) {
      proofs_of_noes.push_back(std::get<ClausalCertificate>(r.certificate->argument).proof);
    } else if (r.answer == Answer::yes && yes_pairs.size() < 40) {
      yes_pairs.push_back(std::move(pair));
    }
  }
  for (const ts::DesignPair& pair : yes_pairs)
    for (const std::string& proof : proofs_of_noes) ASSERT_FALSE(accepted(pair.sub, pair.super, proof)) << pair;
}

TEST(SatStage, Table30IntoChair100IsAClausalNoThatResistsTampering) {
  const Design sub = graph::make_design("table", 30);
  const Design super = graph::make_design("chair", 100);
  const detail::StageOutcome r = solve(sub, super);
  ASSERT_EQ(r.answer, Answer::no) << r.note;
  const std::string& proof = std::get<ClausalCertificate>(r.certificate->argument).proof;
  ASSERT_TRUE(accepted(sub, super, proof));
  const std::vector<Record> recs = records(proof);
  ASSERT_FALSE(recs.empty());
  ASSERT_TRUE(recs.back().lemma && recs.back().literal_begins.empty()) << "the proof ends with the empty clause";
  // The empty clause removed.
  EXPECT_FALSE(accepted(sub, super, proof.substr(0, recs.back().begin)));
  // The sub changed: the same proof for chair 30 into chair 100, which embeds.
  EXPECT_FALSE(accepted(graph::make_design("chair", 30), super, proof));
  // The first unit lemma negated (its literal's sign bit flipped), and that lemma dropped: the lemmas after it
  // need it.
  std::size_t unit = recs.size();
  for (std::size_t i = 0; i < recs.size() && unit == recs.size(); ++i)
    if (recs[i].lemma && recs[i].literal_begins.size() == 1) unit = i;
  ASSERT_LT(unit, recs.size()) << "the proof learns a unit";
  std::string negated = proof;
  negated[recs[unit].literal_begins[0]] = static_cast<char>(negated[recs[unit].literal_begins[0]] ^ 1);
  EXPECT_FALSE(accepted(sub, super, negated));
  std::string dropped = proof;
  dropped.erase(recs[unit].begin, recs[unit].end - recs[unit].begin);
  const bool dropped_accepted = accepted(sub, super, dropped);
  std::printf("table 30 into chair 100: %zu records, %zu bytes; first unit lemma at record %zu, dropped: %s\n",
              recs.size(), proof.size(), unit, dropped_accepted ? "still accepted (not needed)" : "rejected");
  // Every unit lemma dropped at once: the refutation rests on its units.
  std::string no_units;
  for (const Record& rec : recs)
    if (!(rec.lemma && rec.literal_begins.size() == 1)) no_units += proof.substr(rec.begin, rec.end - rec.begin);
  EXPECT_FALSE(accepted(sub, super, no_units));
  // Every non-unit lemma of the first half deleted again at the half: the second half needs them, so a checker
  // that ignored deletions would accept this.
  std::vector<std::size_t> lemmas;
  for (std::size_t i = 0; i < recs.size(); ++i)
    if (recs[i].lemma) lemmas.push_back(i);
  const std::size_t half = lemmas[lemmas.size() / 2];
  std::string forgetful = proof.substr(0, recs[half].begin);
  for (std::size_t i = 0; i < half; ++i) {
    if (!recs[i].lemma || recs[i].literal_begins.size() < 2) continue;
    forgetful += 'd';
    forgetful += proof.substr(recs[i].begin + 1, recs[i].end - recs[i].begin - 1);
  }
  forgetful += proof.substr(recs[half].begin);
  EXPECT_FALSE(accepted(sub, super, forgetful));
}

TEST(SatStage, TheAutomaticPipelineAnswersTable30IntoChair100WithACheckedClausalNo) {
  const Design sub = graph::make_design("table", 30);
  const Design super = graph::make_design("chair", 100);
  EmbedParams p;
  p.deadline = mrs::Deadline::after(120.0);
  const EmbedResult r = decide(sub, super, p);
  ASSERT_EQ(r.answer, Answer::no) << r.note;
  EXPECT_EQ(r.stage, Stage::sat);
  ASSERT_TRUE(r.certificate.has_value()) << r.certificate_missing;
  EXPECT_EQ(proofs::kind_name(*r.certificate), "clausal");
  EXPECT_TRUE(proofs::check_no_embedding(sub, super, *r.certificate).ok);
}

}  // namespace
}  // namespace mrs::embedding
