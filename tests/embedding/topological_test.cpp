// SPDX-License-Identifier: BSD-3-Clause
// The topological search of `auto` and the exit condition: the search's every yes is a real embedding (checker and
// brute-force oracle), the exit condition's every no is a real no (oracle), and every catalogue pair is decided.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <cstdio>
#include <algorithm>
#include <optional>
#include <random>
#include <utility>
#include <string>
#include <vector>

// The stages are private to embedding/; the tests reach them through their headers on purpose.
#include "exit_condition.hpp"
#include "face_order.hpp"
#include "topological.hpp"
#include "mrs/core/random.hpp"
#include "mrs/embedding/embed.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/proofs/embedding_oracle.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/no_certificate.hpp"
#include "mrs/test_support/design_generators.hpp"
#include "mrs/test_support/lattice_families.hpp"

namespace mrs::embedding {
namespace {

using graph::Design;
namespace ts = mrs::test_support;

TEST(Topological, EveryYesIsAnEmbeddingAndItFindsMostOfThem) {
  std::mt19937_64 rng(1111);
  int oracle_yes = 0;
  int found = 0;
  for (int i = 0; i < 3000; ++i) {
    const ts::DesignPair pair = ts::random_design_pair(rng, proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
    const bool yes = proofs::brute_force_embedding(pair.sub, pair.super).has_value();
    oracle_yes += yes ? 1 : 0;
    const auto out = detail::find_topological_embedding(pair.sub, pair.super, {mrs::Deadline{}, 20'000, 7});
    if (!out.witness) continue;
    ++found;
    ASSERT_TRUE(yes) << pair;
    ASSERT_TRUE(proofs::check_embedding(pair.sub, pair.super, *out.witness).ok) << pair;
    const auto plain = proofs::plain_embedding(pair.sub, *out.witness);
    ASSERT_EQ(proofs::embedding_violation(pair.sub, pair.super, plain), "") << pair;
  }
  std::printf("topological search: %d found of %d oracle yes (3000 pairs)\n", found, oracle_yes);
  // Incomplete, but on tiny pairs with restarts it should miss few.
  EXPECT_GT(found, oracle_yes * 8 / 10);
}

RC_GTEST_PROP(Topological, NeverClaimsWhatTheOracleRejects, ()) {
  const ts::DesignPair pair = *ts::gen_design_pair(proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1000);
  const auto out = detail::find_topological_embedding(pair.sub, pair.super, {mrs::Deadline{}, 5'000, seed});
  if (out.witness) {
    RC_ASSERT(proofs::check_embedding(pair.sub, pair.super, *out.witness).ok);
    RC_ASSERT(proofs::brute_force_embedding(pair.sub, pair.super).has_value());
  }
}

TEST(Topological, FoldsASmallChairIntoALargerOne) {
  // chair 30's seat sensor sits in the seat, chair 100's in the backrest: no placement, no stretch, no
  // monomorphism, but the seat folds into the backrest.
  const Design sub = graph::make_design("chair", 30);
  const Design super = graph::make_design("chair", 100);
  const auto out = detail::find_topological_embedding(sub, super, {mrs::Deadline{}, 2'000'000, 1});
  ASSERT_TRUE(out.witness) << out.note;
  EXPECT_TRUE(proofs::check_embedding(sub, super, *out.witness).ok);
}

TEST(ExitCondition, EveryNoIsTrueAgainstTheTopologicalMinorOracle) {
  std::mt19937_64 rng(2222);
  int noes = 0;
  for (int i = 0; i < 4000; ++i) {
    const ts::DesignPair pair = ts::random_design_pair(rng, proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
    const std::string why = detail::failed_exit_condition(pair.sub, pair.super).why;
    if (why.empty()) continue;
    ++noes;
    ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value()) << why << "\n" << pair;
  }
  std::printf("exit-condition noes: %d of 4000\n", noes);
  EXPECT_GT(noes, 100);
}

RC_GTEST_PROP(ExitCondition, ItsNoIsANo, ()) {
  const ts::DesignPair pair = *ts::gen_design_pair(proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
  const std::string why = detail::failed_exit_condition(pair.sub, pair.super).why;
  if (!why.empty()) RC_ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value());
}

TEST(ExitCondition, RefutesTheSmallMtranChairInTheLargerOne) {
  // mtran-chair 100's only grip of degree 4 is the one grip 30's lower grip (degree 4) can take; one of its four
  // exits leads only to a sensing corner, which both of chair 30's sensors must take: three exits for four links.
  const std::string why =
      detail::failed_exit_condition(graph::make_design("mtran-chair", 30), graph::make_design("mtran-chair", 100)).why;
  EXPECT_FALSE(why.empty());
  EmbedParams p;
  p.deadline = mrs::Deadline::after(10.0);
  const EmbedResult r = decide(graph::make_design("mtran-chair", 30), graph::make_design("mtran-chair", 100), p);
  EXPECT_EQ(r.answer, Answer::no) << r.note;
  EXPECT_EQ(r.stage, Stage::necessary);
}

// Pairs the face-order condition is about: a ring (with at most one chord) whose modules carry functions a or
// b, and a random tree or small design with a's and b's. Sizes fit the brute-force oracle.
ts::DesignPair rim_pair(std::mt19937_64& rng) {
  // Choices through core/random.hpp: the standard distributions differ between standard libraries.
  const auto size2 = [](std::mt19937_64& r) { return mrs::uniform_size(r, 5, proofs::kOracleMaxSuper - 1); };
  const auto size1 = [](std::mt19937_64& r) { return mrs::uniform_size(r, 3, proofs::kOracleMaxSub); };
  const auto label = [](std::mt19937_64& r) { return static_cast<int>(mrs::uniform_size(r, 0, 3)); };
  const auto below = [](std::mt19937_64& r, std::size_t n) {
    return static_cast<std::uint32_t>(mrs::uniform_index(r, n));
  };
  const auto functions = [&]() {
    const int l = label(rng);
    return l == 0 ? graph::FunctionSet({"a"}) : l == 1 ? graph::FunctionSet({"b"}) : graph::FunctionSet();
  };
  const std::size_t n2 = size2(rng);
  std::vector<graph::Module> modules;
  for (std::size_t i = 0; i < n2; ++i)
    modules.push_back({graph::ModuleLabel(i), functions(), std::nullopt, std::nullopt});
  std::vector<graph::Link> links;
  for (std::size_t i = 0; i < n2; ++i) {
    const auto a = static_cast<std::uint32_t>(i);
    const auto b = static_cast<std::uint32_t>((i + 1) % n2);
    links.push_back({graph::ModuleId{std::min(a, b)}, graph::ModuleId{std::max(a, b)}});
  }
  if (label(rng) < 2) {  // one chord
    const std::uint32_t a = below(rng, n2);
    const std::uint32_t b =
        (a + 2 + below(rng, n2) % static_cast<std::uint32_t>(n2 - 3)) % static_cast<std::uint32_t>(n2);
    links.push_back({graph::ModuleId{std::min(a, b)}, graph::ModuleId{std::max(a, b)}});
  }
  // Sometimes a pendant module (a leg) or a bump (a module beside a ring link), which an embedding may draw in
  // either face: the condition must stay sound whichever it picks.
  for (int extra = 0; extra < 2 && modules.size() < proofs::kOracleMaxSuper; ++extra) {
    const int kind = label(rng);
    if (kind >= 2) continue;
    const std::uint32_t a = below(rng, n2);
    const auto fresh = static_cast<std::uint32_t>(modules.size());
    modules.push_back({graph::ModuleLabel(fresh), functions(), std::nullopt, std::nullopt});
    links.push_back({graph::ModuleId{a}, graph::ModuleId{fresh}});
    if (kind == 1) links.push_back({graph::ModuleId{(a + 1) % static_cast<std::uint32_t>(n2)}, graph::ModuleId{fresh}});
  }
  ts::DesignPair pair;
  pair.super = Design::with_links("rim", std::move(modules), std::move(links));
  const Design shape =
      label(rng) < 3 ? ts::random_tree_design(rng, size1(rng)) : ts::random_sparse_design(rng, size1(rng), 1, true);
  std::vector<graph::Module> sub_modules;
  for (std::size_t i = 0; i < shape.module_count(); ++i)
    sub_modules.push_back({graph::ModuleLabel(i), functions(), std::nullopt, std::nullopt});
  std::vector<graph::Link> sub_links(shape.links().begin(), shape.links().end());
  pair.sub = Design::with_links("sub", std::move(sub_modules), std::move(sub_links));
  pair.family = "rim";
  return pair;
}

TEST(FaceOrder, EveryNoIsTrueAgainstTheTopologicalMinorOracle) {
  std::mt19937_64 rng(3333);
  int noes = 0;
  int beyond_exit = 0;
  for (int i = 0; i < 12000; ++i) {
    const ts::DesignPair pair =
        i % 8 == 0 ? ts::random_design_pair(rng, proofs::kOracleMaxSub, proofs::kOracleMaxSuper) : rim_pair(rng);
    const detail::FaceOrderRefutation face = detail::failed_face_order(pair.sub, pair.super);
    const std::string& why = face.why;
    if (why.empty()) continue;
    ++noes;
    // Its certificate convinces the independent checker (proofs/face_order_replay.cpp).
    ASSERT_TRUE(face.certificate.has_value()) << pair;
    const proofs::CheckResult check = proofs::check_no_embedding(pair.sub, pair.super, *face.certificate);
    ASSERT_TRUE(check.ok) << check.reason << "\n" << pair;
    beyond_exit += detail::failed_exit_condition(pair.sub, pair.super).why.empty() ? 1 : 0;
    ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value()) << why << "\n" << pair;
  }
  std::printf("face-order noes: %d of 12000 (%d that the exit condition does not give)\n", noes, beyond_exit);
  EXPECT_GT(noes, 20);
}

RC_GTEST_PROP(FaceOrder, ItsNoIsANo, ()) {
  const ts::DesignPair pair = *ts::gen_design_pair(proofs::kOracleMaxSub, proofs::kOracleMaxSuper);
  const std::string why = detail::failed_face_order(pair.sub, pair.super).why;
  if (!why.empty()) RC_ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value());
}

RC_GTEST_PROP(FaceOrder, ACertificateWithOneCornerOrTheCaseCountChangedIsRejectedOrStillSound, ()) {
  // The first face-order no among rim pairs from the drawn seed on.
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  std::mt19937_64 rng(seed);
  std::optional<std::pair<ts::DesignPair, proofs::FaceOrderCertificate>> found;
  for (int i = 0; i < 400 && !found; ++i) {
    ts::DesignPair pair = rim_pair(rng);
    const detail::FaceOrderRefutation face = detail::failed_face_order(pair.sub, pair.super);
    if (!face.why.empty())
      found.emplace(std::move(pair), std::get<proofs::FaceOrderCertificate>(face.certificate->argument));
  }
  RC_PRE(found.has_value());
  const auto& [pair, certificate] = *found;
  RC_ASSERT(proofs::check_no_embedding(pair.sub, pair.super, {certificate}).ok);
  proofs::FaceOrderCertificate changed = certificate;
  if (*rc::gen::arbitrary<bool>()) {
    changed.cases = *rc::gen::arbitrary<bool>() || changed.cases == 0 ? changed.cases + 1 : changed.cases - 1;
    RC_ASSERT_FALSE(proofs::check_no_embedding(pair.sub, pair.super, {changed}).ok);
  } else {
    // Another module at one corner may still be a face walk that refutes: then the pair must be an oracle no.
    const auto n2 = static_cast<std::uint32_t>(pair.super.module_count());
    auto& corner = changed.walk[*rc::gen::inRange<std::size_t>(0, changed.walk.size())];
    const auto other = *rc::gen::inRange<std::uint32_t>(0, n2 - 1);
    corner = graph::ModuleId{other >= corner.value ? other + 1 : other};
    if (proofs::check_no_embedding(pair.sub, pair.super, {changed}).ok) {
      RC_ASSERT_FALSE(proofs::brute_force_embedding(pair.sub, pair.super).has_value());
    }
  }
}

TEST(FaceOrder, RefutesTheCrossKindPairsOfTheDemo) {
  // The M-TRAN wall (120), stroller (120) and chair (120) are planar, with sensors at two corners of one face,
  // grips between them and wheels on the far side (the chair's on legs, one sensor on a bump). These four were
  // undecided after 30 s of search.
  const Design mtran_chair = graph::make_design("mtran-chair", 40);
  const Design wall = graph::make_design("wall", 40);
  const Design stroller_tree = graph::bfs_spanning_tree(graph::make_design("stroller", 40), graph::ModuleId{0});
  const std::vector<std::pair<const Design*, Design>> noes = {{&mtran_chair, graph::make_design("stroller", 120)},
                                                              {&wall, graph::make_design("stroller", 120)},
                                                              {&stroller_tree, graph::make_design("wall", 120)},
                                                              {&stroller_tree, graph::make_design("mtran-chair", 120)}};
  for (const auto& [sub, super] : noes) {
    const detail::FaceOrderRefutation face = detail::failed_face_order(*sub, super);
    ASSERT_NE(face.why, "") << sub->name() << " into " << super.name();
    // Each certificate convinces proofs/; its case count changed, or its walk shuffled (no face walk), does not.
    ASSERT_TRUE(face.certificate.has_value());
    const proofs::CheckResult check = proofs::check_no_embedding(*sub, super, *face.certificate);
    EXPECT_TRUE(check.ok) << check.reason;
    auto changed = std::get<proofs::FaceOrderCertificate>(face.certificate->argument);
    changed.cases += 1;
    EXPECT_FALSE(proofs::check_no_embedding(*sub, super, {changed}).ok);
    changed.cases -= 1;
    std::mt19937_64 rng(7);
    std::shuffle(changed.walk.begin(), changed.walk.end(), rng);
    const proofs::CheckResult shuffled = proofs::check_no_embedding(*sub, super, {changed});
    EXPECT_FALSE(shuffled.ok);
    std::printf("face-order %s into %s: %zu corners, %zu cases; shuffled: %s\n", sub->name().c_str(),
                super.name().c_str(), changed.walk.size(), changed.cases, shuffled.reason.c_str());
  }
  // A pair that embeds (found by the topological search, witness checked) must pass.
  EXPECT_EQ(detail::failed_face_order(mtran_chair, graph::make_design("wall", 120)).why, "");
}

TEST(FaceOrder, PassesEveryCataloguePairThatEmbeds) {
  for (const char* kind : {"chair", "table", "cane", "mtran-chair", "wall", "stroller"}) {
    for (const std::size_t a : {30U, 40U}) {
      for (const std::size_t b : {100U, 120U}) {
        const Design sub = graph::make_design(kind, a);
        const Design super = graph::make_design(kind, b);
        EmbedParams p;
        p.deadline = mrs::Deadline::after(10.0);
        if (decide(sub, super, p).answer != Answer::yes) continue;
        EXPECT_EQ(detail::failed_face_order(sub, super).why, "") << kind << " " << a << " into " << b;
      }
    }
  }
}

// Every catalogue pair must be decided. Not a timing test: a generous limit, only the answer is asserted.
TEST(Catalogue, EveryPairIsDecided) {
  int decided = 0;
  for (const auto& pair : ts::lattice_family("catalogue")) {
    EmbedParams p;
    p.deadline = mrs::Deadline::after(30.0);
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

// The demo's M-TRAN table: every full design and every breadth-first spanning tree of the 40-module mtran-chair, wall
// and stroller against the 120-module ones, decided. Not a timing test: a generous limit, only the answers are
// asserted, with the ones worked out by hand (the chair unfolds into the wall; the face-order noes).
TEST(Catalogue, EveryCellOfTheMtranTableIsDecided) {
  const std::vector<std::string> kinds{"mtran-chair", "wall", "stroller"};
  int decided = 0;
  for (const auto& a : kinds) {
    const Design full = graph::make_design(a, 40);
    const Design tree = graph::bfs_spanning_tree(full, graph::ModuleId{0});
    for (const auto& b : kinds) {
      const Design super = graph::make_design(b, 120);
      for (const Design* sub : {&full, &tree}) {
        EmbedParams p;
        p.deadline = mrs::Deadline::after(60.0);
        const EmbedResult r = decide(*sub, super, p);
        EXPECT_NE(r.answer, Answer::undecided) << a << (sub == &tree ? " tree" : "") << " into " << b << ": " << r.note;
        decided += r.answer != Answer::undecided ? 1 : 0;
      }
    }
  }
  EXPECT_EQ(decided, 18);
  EXPECT_EQ(decide(graph::make_design("mtran-chair", 40), graph::make_design("wall", 120)).answer, Answer::yes);
  EXPECT_EQ(decide(graph::make_design("wall", 40), graph::make_design("stroller", 120)).answer, Answer::no);
}

}  // namespace
}  // namespace mrs::embedding
