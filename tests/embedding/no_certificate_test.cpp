// SPDX-License-Identifier: BSD-3-Clause
// Certificates of no (docs/design/embedding.md): every no of decide() on small pairs is a no of the brute-force oracle
// and carries a certificate proofs::check_no_embedding accepts (or says why it has none); every tree algorithm's no
// carries a tree table; the JSON form round-trips; and a certificate with one item changed — a count, a set member, a
// table entry, a log step — is rejected.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <chrono>
#include <cstdio>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <utility>
#include <vector>

// The exit condition is private to embedding/; the tests reach it through its header on purpose.
#include "exit_condition.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/embedding/json.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/answer_json.hpp"
#include "mrs/proofs/embedding_oracle.hpp"
#include "mrs/proofs/no_certificate.hpp"
#include "mrs/test_support/design_generators.hpp"

namespace mrs::embedding {
namespace {

using graph::Design;
using graph::ModuleId;
using proofs::NoCertificate;
namespace ts = mrs::test_support;

/// A random tree pair with functions, sub of 2..max_sub and super of 2..max_super modules.
ts::DesignPair random_tree_pair(std::mt19937_64& rng, std::size_t max_sub, std::size_t max_super) {
  std::uniform_int_distribution<std::size_t> n1(2, max_sub);
  std::uniform_int_distribution<std::size_t> n2(2, max_super);
  ts::DesignPair pair{ts::with_random_functions(ts::random_tree_design(rng, n1(rng)), rng, 0.2),
                      ts::with_random_functions(ts::random_tree_design(rng, n2(rng)), rng, 0.4), "trees"};
  return pair;
}

/// The certificate after a round trip through its JSON form.
NoCertificate round_trip(const Design& sub, const Design& super, const NoCertificate& c) {
  const nlohmann::json text = nlohmann::json::parse(proofs::to_json(sub, super, c).dump());
  return proofs::certificate_from_json(JsonCursor(text, "<test>", "certificate"), sub, super);
}

bool accepted(const Design& sub, const Design& super, const NoCertificate& c) {
  return proofs::check_no_embedding(sub, super, c).ok;
}

TEST(NoCertificates, EveryNoOnSmallPairsIsAnOracleNoAndCertifiedOrSaysWhy) {
  std::mt19937_64 rng(2201);
  std::map<std::string, int> kinds;
  int noes = 0;
  for (int i = 0; i < 2000; ++i) {
    const ts::DesignPair pair = ts::random_design_pair(rng, proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
    const EmbedResult r = decide(pair.sub, pair.super);
    if (r.answer != Answer::no) continue;
    ++noes;
    ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value()) << pair;
    // Every no of decide() on these pairs is certified (the complete search's by its proof log).
    ASSERT_TRUE(r.certificate.has_value()) << r.certificate_missing << "\n" << pair;
    ++kinds[proofs::kind_name(*r.certificate)];
    ASSERT_TRUE(accepted(pair.sub, pair.super, *r.certificate)) << pair;
    ASSERT_EQ(round_trip(pair.sub, pair.super, *r.certificate), *r.certificate) << pair;
  }
  std::printf("certificates of %d noes on 2000 small pairs:", noes);
  for (const auto& [kind, count] : kinds) std::printf(" %s %d;", kind.c_str(), count);
  std::printf("\n");
  EXPECT_GT(noes, 200);
  // The counting, Hall and exit kinds answer most small noes; the rest come from the complete search.
  EXPECT_GT(kinds["counting"] + kinds["hall"] + kinds["exit"], noes / 2);
}

TEST(NoCertificates, EveryTreeAlgorithmsNoCarriesATreeTableTheOracleAgreesWith) {
  std::mt19937_64 rng(2202);
  EmbedParams p;
  p.necessary_conditions = false;  // the tables, not the cheap counts, must refute
  int tables = 0;
  for (int i = 0; i < 600; ++i) {
    const ts::DesignPair pair = random_tree_pair(rng, 7, 8);
    for (const Algorithm a : {Algorithm::set, Algorithm::set_naive, Algorithm::fset, Algorithm::fset_ranked}) {
      p.algorithm = a;
      p.deadline = mrs::Deadline::after(2.0);
      const EmbedResult r = decide(pair.sub, pair.super, p);
      ASSERT_NE(r.answer, Answer::undecided) << pair;
      if (r.answer == Answer::yes) continue;
      ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value()) << pair;
      ASSERT_TRUE(r.certificate.has_value()) << to_string(a) << " " << pair;
      ASSERT_EQ(proofs::kind_name(*r.certificate), "tree-table");
      ASSERT_TRUE(accepted(pair.sub, pair.super, *r.certificate)) << pair;
      ASSERT_EQ(round_trip(pair.sub, pair.super, *r.certificate), *r.certificate) << pair;
      ++tables;
    }
  }
  EXPECT_GT(tables, 400);
}

TEST(NoCertificates, LargeTreeNoesAreCertifiedToo) {
  std::mt19937_64 rng(2203);
  const Design sub = ts::random_tree_design(rng, 300);
  const Design super = ts::random_tree_design(rng, 1000);
  const EmbedResult r = decide(sub, super);
  ASSERT_EQ(r.answer, Answer::no);
  ASSERT_TRUE(r.certificate.has_value());
  EXPECT_TRUE(accepted(sub, super, *r.certificate));
}

/// A no-pair of small trees whose SET certificate (necessary conditions off) has an R entry with a Hall set.
struct TreeNo {
  ts::DesignPair pair;
  proofs::TreeTableCertificate table;
};

std::optional<TreeNo> tree_no(std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  EmbedParams p;
  p.necessary_conditions = false;
  for (int tries = 0; tries < 200; ++tries) {
    ts::DesignPair pair = random_tree_pair(rng, 8, 10);
    const EmbedResult r = decide(pair.sub, pair.super, p);
    if (r.answer != Answer::no || !r.certificate) continue;
    const auto& t = std::get<proofs::TreeTableCertificate>(r.certificate->argument);
    const bool has_hall =
        std::any_of(t.entries.begin(), t.entries.end(), [](const auto& e) { return !e.hall.empty(); });
    if (has_hall) return TreeNo{std::move(pair), t};
  }
  return std::nullopt;
}

RC_GTEST_PROP(NoCertificates, ATreeTableWithOneItemChangedIsRejected, ()) {
  const auto found = tree_no(*rc::gen::inRange<std::uint64_t>(1, 1'000'000));
  RC_PRE(found.has_value());
  const Design& sub = found->pair.sub;
  const Design& super = found->pair.super;
  RC_ASSERT(accepted(sub, super, NoCertificate{found->table}));
  const std::size_t n1 = sub.module_count();
  const std::size_t n2 = super.module_count();
  const int how = *rc::gen::inRange(0, 4);
  proofs::TreeTableCertificate t = found->table;
  if (how == 0) {  // one entry dropped
    t.entries.erase(t.entries.begin() + *rc::gen::inRange<std::size_t>(0, t.entries.size()));
  } else if (how == 1) {  // one Hall member changed
    std::vector<std::size_t> with_hall;
    for (std::size_t i = 0; i < t.entries.size(); ++i)
      if (!t.entries[i].hall.empty()) with_hall.push_back(i);
    auto& e = t.entries[*rc::gen::elementOf(with_hall)];
    auto& member = e.hall[*rc::gen::inRange<std::size_t>(0, e.hall.size())];
    const auto other = *rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(n1 - 1));
    member = ModuleId{other >= member.value ? other + 1 : other};
  } else if (how == 2) {  // one entry moved to another super module
    auto& e = t.entries[*rc::gen::inRange<std::size_t>(0, t.entries.size())];
    const auto other = *rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(n2 - 1));
    e.at = ModuleId{other >= e.at.value ? other + 1 : other};
  } else {  // the refuted module changed
    const auto other = *rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(n1 - 1));
    t.refuted = ModuleId{other >= t.refuted.value ? other + 1 : other};
  }
  RC_ASSERT_FALSE(accepted(sub, super, NoCertificate{t}));
}

TEST(NoCertificates, EverySingleChangeOfATreeTableIsRejected) {
  int tables = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const auto found = tree_no(seed * 7919);
    if (!found) continue;
    ++tables;
    const Design& sub = found->pair.sub;
    const Design& super = found->pair.super;
    ASSERT_TRUE(accepted(sub, super, NoCertificate{found->table})) << found->pair;
    for (std::size_t i = 0; i < found->table.entries.size(); ++i) {
      proofs::TreeTableCertificate dropped = found->table;
      dropped.entries.erase(dropped.entries.begin() + static_cast<std::ptrdiff_t>(i));
      ASSERT_FALSE(accepted(sub, super, NoCertificate{dropped})) << "entry " << i << " dropped\n" << found->pair;
      for (std::uint32_t w = 0; w < super.module_count(); ++w) {
        proofs::TreeTableCertificate moved = found->table;
        if (moved.entries[i].at == ModuleId{w}) continue;
        moved.entries[i].at = ModuleId{w};
        ASSERT_FALSE(accepted(sub, super, NoCertificate{moved})) << "entry " << i << " moved\n" << found->pair;
      }
      for (std::size_t k = 0; k < found->table.entries[i].hall.size(); ++k) {
        for (std::uint32_t u = 0; u < sub.module_count(); ++u) {
          proofs::TreeTableCertificate changed = found->table;
          if (changed.entries[i].hall[k] == ModuleId{u}) continue;
          changed.entries[i].hall[k] = ModuleId{u};
          ASSERT_FALSE(accepted(sub, super, NoCertificate{changed})) << "entry " << i << " member\n" << found->pair;
        }
      }
    }
  }
  EXPECT_GT(tables, 20);
}

/// A no-pair whose decide() certificate has the kind `kind`, from seeded random small pairs.
std::optional<std::pair<ts::DesignPair, NoCertificate>> no_of_kind(std::uint64_t seed, const std::string& kind) {
  std::mt19937_64 rng(seed);
  for (int tries = 0; tries < 400; ++tries) {
    ts::DesignPair pair = ts::random_design_pair(rng, 7, 8);
    if (kind == "hall") pair.sub = ts::with_random_functions(pair.sub, rng, 0.6);
    const EmbedResult r = decide(pair.sub, pair.super);
    if (r.certificate && proofs::kind_name(*r.certificate) == kind)
      return std::make_pair(std::move(pair), *r.certificate);
  }
  return std::nullopt;
}

RC_GTEST_PROP(NoCertificates, ACountingCertificateWithOneCountChangedIsRejected, ()) {
  const auto found = no_of_kind(*rc::gen::inRange<std::uint64_t>(1, 1'000'000), "counting");
  RC_PRE(found.has_value());
  auto c = std::get<proofs::CountingCertificate>(found->second.argument);
  const bool sub_side = *rc::gen::arbitrary<bool>();
  const bool up = *rc::gen::arbitrary<bool>();
  std::size_t& count = sub_side ? c.sub_count : c.super_count;
  count = up || count == 0 ? count + 1 : count - 1;
  RC_ASSERT_FALSE(accepted(found->first.sub, found->first.super, NoCertificate{c}));
}

RC_GTEST_PROP(NoCertificates, AHallCertificateWithOneMemberChangedIsRejected, ()) {
  const auto found = no_of_kind(*rc::gen::inRange<std::uint64_t>(1, 1'000'000), "hall");
  RC_PRE(found.has_value());
  const Design& sub = found->first.sub;
  const Design& super = found->first.super;
  auto h = std::get<proofs::HallCertificate>(found->second.argument);
  const bool sub_side = *rc::gen::arbitrary<bool>() || h.super.empty();
  auto& set = sub_side ? h.sub : h.super;
  const std::size_t n = sub_side ? sub.module_count() : super.module_count();
  RC_PRE(n >= 2);
  auto& member = set[*rc::gen::inRange<std::size_t>(0, set.size())];
  const auto other = *rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(n - 1));
  member = ModuleId{other >= member.value ? other + 1 : other};
  RC_ASSERT_FALSE(accepted(sub, super, NoCertificate{h}));
}

/// Small pairs the exit condition refutes, with its log.
std::vector<std::pair<ts::DesignPair, proofs::ExitCertificate>> exit_noes(std::uint64_t seed, int pairs) {
  std::mt19937_64 rng(seed);
  std::vector<std::pair<ts::DesignPair, proofs::ExitCertificate>> out;
  for (int i = 0; i < pairs; ++i) {
    ts::DesignPair pair = ts::random_design_pair(rng, proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
    detail::ExitRefutation r = detail::failed_exit_condition(pair.sub, pair.super);
    if (r.why.empty()) continue;
    EXPECT_TRUE(r.certificate.has_value());
    if (r.certificate) out.emplace_back(std::move(pair), std::get<proofs::ExitCertificate>(r.certificate->argument));
  }
  return out;
}

TEST(NoCertificates, EveryExitConditionNoReplaysAndIsAnOracleNo) {
  const auto noes = exit_noes(2204, 3000);
  EXPECT_GT(noes.size(), 100u);
  for (const auto& [pair, log] : noes) {
    ASSERT_TRUE(accepted(pair.sub, pair.super, NoCertificate{log})) << pair;
    ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value()) << pair;
    ASSERT_EQ(round_trip(pair.sub, pair.super, NoCertificate{log}), NoCertificate{log}) << pair;
  }
}

TEST(NoCertificates, AnExitLogWithOneStepRepeatedOrTheContradictionDroppedIsRejected) {
  for (const auto& [pair, log] : exit_noes(2205, 1500)) {
    for (std::size_t i = 0; i < log.steps.size(); ++i) {
      proofs::ExitCertificate twice = log;
      twice.steps.insert(twice.steps.begin() + static_cast<std::ptrdiff_t>(i), log.steps[i]);
      ASSERT_FALSE(accepted(pair.sub, pair.super, NoCertificate{twice})) << "step " << i << " repeated\n" << pair;
    }
    proofs::ExitCertificate cut = log;
    cut.steps.pop_back();
    ASSERT_FALSE(accepted(pair.sub, pair.super, NoCertificate{cut})) << pair;
  }
}

// Chair 100 into table 300 (30 000 module pairs, above the exit condition's earlier size limit of 20 000) was
// undecided after 10 s; the exit condition refutes it in about 0.2 s, with a log that the checker replays.
TEST(NoCertificates, Chair100IntoTable300IsAnExitNoWhoseLogResistsRepeatsAndACut) {
  const Design sub = graph::make_design("chair", 100);
  const Design super = graph::make_design("table", 300);
  EmbedParams p;
  p.deadline = mrs::Deadline::after(60.0);
  const EmbedResult r = decide(sub, super, p);
  ASSERT_EQ(r.answer, Answer::no) << r.note;
  EXPECT_EQ(r.stage, Stage::necessary);
  ASSERT_TRUE(r.certificate.has_value()) << r.certificate_missing;
  ASSERT_TRUE(accepted(sub, super, *r.certificate));
  const auto& log = std::get<proofs::ExitCertificate>(r.certificate->argument);
  for (std::size_t i = 0; i < log.steps.size(); i += 7) {
    proofs::ExitCertificate twice = log;
    twice.steps.insert(twice.steps.begin() + static_cast<std::ptrdiff_t>(i), log.steps[i]);
    ASSERT_FALSE(accepted(sub, super, NoCertificate{twice})) << "step " << i << " repeated";
  }
  proofs::ExitCertificate cut = log;
  cut.steps.pop_back();
  EXPECT_FALSE(accepted(sub, super, NoCertificate{cut}));
}

RC_GTEST_PROP(NoCertificates, AnExitStepMovedToAnotherSuperModuleIsRejectedOrStillSound, ()) {
  // The first exit-condition no whose log has an exit step, from the drawn seed on (most seeds give one within a
  // few; a discard per seed without one made rapidcheck give up after 92 cases in CI).
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  std::optional<std::pair<ts::DesignPair, proofs::ExitCertificate>> found;
  std::vector<std::size_t> exits;
  for (std::uint64_t s = seed; s < seed + 30 && !found; ++s) {
    for (const auto& [pair, log] : exit_noes(s, 60)) {
      exits.clear();
      for (std::size_t i = 0; i < log.steps.size(); ++i) {
        if (log.steps[i].kind == proofs::ExitStep::Kind::exit) exits.push_back(i);
      }
      if (!exits.empty()) {
        found.emplace(pair, log);
        break;
      }
    }
  }
  RC_PRE(found.has_value());
  const auto& [pair, log] = *found;
  proofs::ExitCertificate changed = log;
  auto& step = changed.steps[*rc::gen::elementOf(exits)];
  const auto n2 = static_cast<std::uint32_t>(pair.super.module_count());
  const auto other = *rc::gen::inRange<std::uint32_t>(0, n2 - 1);
  step.at = ModuleId{other >= step.at.value ? other + 1 : other};
  // A changed log may happen to be another valid argument; then the pair must still be a no.
  if (accepted(pair.sub, pair.super, NoCertificate{changed})) {
    RC_ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value());
  }
}

/// Small pairs (not two trees) the complete search refutes, the necessary conditions off, with its proof log.
/// `answer_s`, when given, sums decide()'s seconds on the returned pairs (the search and its gate check).
std::vector<std::pair<ts::DesignPair, proofs::SearchCertificate>> search_noes(std::uint64_t seed, int pairs,
                                                                              double* answer_s = nullptr) {
  std::mt19937_64 rng(seed);
  EmbedParams p;
  p.algorithm = Algorithm::exact;
  p.necessary_conditions = false;
  std::vector<std::pair<ts::DesignPair, proofs::SearchCertificate>> out;
  for (int i = 0; i < pairs; ++i) {
    ts::DesignPair pair = ts::random_design_pair(rng, proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
    const EmbedResult r = decide(pair.sub, pair.super, p);
    if (r.answer != Answer::no || r.stage != Stage::exact) continue;
    EXPECT_TRUE(r.certificate.has_value() || r.certificate_missing.find("matching") != std::string::npos)
        << r.certificate_missing << "\n"
        << pair;
    if (!r.certificate || proofs::kind_name(*r.certificate) != "search") continue;
    if (answer_s != nullptr) *answer_s += r.stats.seconds;
    out.emplace_back(std::move(pair), std::get<proofs::SearchCertificate>(r.certificate->argument));
  }
  return out;
}

TEST(SearchLogs, EveryCompleteSearchNoReplaysAndIsAnOracleNo) {
  double answer_s = 0.0;
  const auto noes = search_noes(2207, 20000, &answer_s);
  std::size_t longest = 0;
  double check_s = 0.0;
  for (const auto& [pair, log] : noes) {
    const auto start = std::chrono::steady_clock::now();
    const bool ok = accepted(pair.sub, pair.super, NoCertificate{log});
    check_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(ok) << pair;
    ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value()) << pair;
    ASSERT_EQ(round_trip(pair.sub, pair.super, NoCertificate{log}), NoCertificate{log}) << pair;
    longest = std::max(longest, log.steps.size());
  }
  std::printf("search logs: %zu noes, longest log %zu steps, checked in %.4f s in all (answers %.4f s)\n", noes.size(),
              longest, check_s, answer_s);
  EXPECT_GT(noes.size(), 100u);
}

TEST(SearchLogs, LongerLogsOnLargerPairsAreAcceptedAndTheirCheckingCostIsMeasured) {
  // Pairs beyond the oracle's sizes: the log must still replay; the checker's time against the search's is printed
  // (the answer's seconds include its gate check, which is measured again here and taken off).
  std::mt19937_64 rng(2210);
  EmbedParams p;
  p.algorithm = Algorithm::exact;
  p.necessary_conditions = false;
  int logs = 0;
  std::size_t steps = 0;
  std::size_t longest = 0;
  double search_s = 0.0;
  double check_s = 0.0;
  for (int i = 0; i < 2000; ++i) {
    const ts::DesignPair pair = ts::random_design_pair(rng, 12, 16);
    const EmbedResult r = decide(pair.sub, pair.super, p);
    if (r.answer != Answer::no || !r.certificate || proofs::kind_name(*r.certificate) != "search") continue;
    const auto start = std::chrono::steady_clock::now();
    const bool ok = accepted(pair.sub, pair.super, *r.certificate);
    const double c = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    ASSERT_TRUE(ok) << pair;
    ++logs;
    const std::size_t n = std::get<proofs::SearchCertificate>(r.certificate->argument).steps.size();
    steps += n;
    longest = std::max(longest, n);
    check_s += c;
    search_s += std::max(0.0, r.stats.seconds - c);
  }
  std::printf("larger search logs: %d noes, %zu steps in all, longest %zu; search %.4f s, checker %.4f s\n", logs,
              steps, longest, search_s, check_s);
  EXPECT_GT(logs, 20);
}

TEST(SearchLogs, EveryStepDroppedOrRepeatedAndEveryBranchValueChangedIsRejected) {
  int logs = 0;
  for (const auto& [pair, log] : search_noes(2208, 10000)) {
    if (log.steps.size() > 120 || logs >= 60) continue;
    ++logs;
    const Design& sub = pair.sub;
    const Design& super = pair.super;
    for (std::size_t i = 0; i < log.steps.size(); ++i) {
      proofs::SearchCertificate dropped = log;
      dropped.steps.erase(dropped.steps.begin() + static_cast<std::ptrdiff_t>(i));
      ASSERT_FALSE(accepted(sub, super, NoCertificate{dropped})) << "step " << i << " dropped\n" << pair;
      proofs::SearchCertificate twice = log;
      twice.steps.insert(twice.steps.begin() + static_cast<std::ptrdiff_t>(i), log.steps[i]);
      ASSERT_FALSE(accepted(sub, super, NoCertificate{twice})) << "step " << i << " repeated\n" << pair;
      const auto kind = log.steps[i].kind;
      if (kind != proofs::SearchStep::Kind::to && kind != proofs::SearchStep::Kind::via) continue;
      for (std::uint32_t w = 0; w < super.module_count(); ++w) {
        if (w == log.steps[i].value) continue;
        proofs::SearchCertificate moved = log;
        moved.steps[i].value = w;
        ASSERT_FALSE(accepted(sub, super, NoCertificate{moved})) << "step " << i << " moved to " << w << "\n" << pair;
      }
    }
  }
  EXPECT_GT(logs, 30);
}

RC_GTEST_PROP(SearchLogs, ALogWithOneStepChangedIsRejectedOrStillSound, ()) {
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  std::vector<std::pair<ts::DesignPair, proofs::SearchCertificate>> noes;
  for (std::uint64_t s = seed; s < seed + 20 && noes.empty(); ++s) noes = search_noes(s, 20);
  RC_PRE(!noes.empty());
  const auto& [pair, log] = noes.front();
  proofs::SearchCertificate changed = log;
  const std::size_t i = *rc::gen::inRange<std::size_t>(0, log.steps.size());
  const int how = *rc::gen::inRange(0, 3);
  bool must_fail = true;
  if (how == 0) {
    changed.steps.erase(changed.steps.begin() + static_cast<std::ptrdiff_t>(i));
  } else if (how == 1) {
    changed.steps.insert(changed.steps.begin() + static_cast<std::ptrdiff_t>(i), log.steps[i]);
  } else {
    auto& step = changed.steps[i];
    using K = proofs::SearchStep::Kind;
    const bool on_super = step.kind == K::to || step.kind == K::via;
    const bool on_link = step.kind == K::finish || step.kind == K::route;
    const std::size_t range = on_super  ? pair.super.module_count()
                              : on_link ? pair.sub.link_count() + 1
                                        : pair.sub.module_count();
    RC_PRE(range >= 2 && step.kind != K::done && step.kind != K::fail_count);
    const auto other = *rc::gen::inRange<std::uint32_t>(0, static_cast<std::uint32_t>(range - 1));
    step.value = other >= step.value ? other + 1 : other;
    // A place or fail step naming another sub module may happen to be another valid argument.
    must_fail = on_super || on_link;
  }
  if (must_fail) {
    RC_ASSERT_FALSE(accepted(pair.sub, pair.super, NoCertificate{changed}));
  } else if (accepted(pair.sub, pair.super, NoCertificate{changed})) {
    RC_ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value());
  }
}

TEST(SearchLogs, NoLogProvesANoForAPairThatEmbeds) {
  // Each log against the same sub and the complete graph on the super's modules (the same functions): where the
  // oracle finds an embedding there, the log must be rejected.
  int checked = 0;
  for (const auto& [pair, log] : search_noes(2209, 10000)) {
    std::vector<graph::Module> modules(pair.super.modules().begin(), pair.super.modules().end());
    for (auto& m : modules) m.cell.reset();  // abstract: links need not join face-adjacent cells
    std::vector<graph::Link> links;
    for (std::uint32_t a = 0; a < modules.size(); ++a)
      for (std::uint32_t b = a + 1; b < modules.size(); ++b) links.push_back({ModuleId{a}, ModuleId{b}});
    const Design complete = Design::with_links("complete", std::move(modules), std::move(links));
    if (!proofs::brute_force_embedding(pair.sub, complete)) continue;
    ++checked;
    ASSERT_FALSE(accepted(pair.sub, complete, NoCertificate{log})) << pair;
  }
  EXPECT_GT(checked, 30);
}

TEST(NoCertificates, TheJsonAnswerOfANoNamesItsCertificateOrWhyNot) {
  std::mt19937_64 rng(2206);
  int with = 0;
  for (int i = 0; i < 400; ++i) {
    const ts::DesignPair pair = ts::random_design_pair(rng, 6, 7);
    const EmbedResult r = decide(pair.sub, pair.super);
    if (r.answer != Answer::no) continue;
    const nlohmann::json text = nlohmann::json::parse(to_json(pair.sub, pair.super, r).dump());
    const proofs::SavedAnswer saved = proofs::saved_answer_from_json(JsonCursor(text, "<test>"), pair.sub, pair.super);
    ASSERT_EQ(saved.embeds, std::optional<bool>(false));
    ASSERT_EQ(saved.certificate.has_value(), r.certificate.has_value());
    ASSERT_EQ(proofs::check_saved_answer(pair.sub, pair.super, saved).ok, r.certificate.has_value());
    if (!r.certificate) {
      ASSERT_TRUE(text.at("certificate_missing").is_string());
    }
    with += r.certificate ? 1 : 0;
  }
  EXPECT_GT(with, 20);
}

}  // namespace
}  // namespace mrs::embedding
