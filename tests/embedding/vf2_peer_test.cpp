// SPDX-License-Identifier: BSD-3-Clause
// The peer side by side: Boost.Graph's vf2_subgraph_mono decides the special case where every link of the sub-
// design maps to one link (subgraph monomorphism, with function subsumption as the vertex predicate). Every
// monomorphism is an embedding, so a yes from vf2 must be a yes from the complete search; the search may also say
// yes where vf2 says no (a link needs a longer path). Counts and both total times are printed, not asserted.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdio>
#include <random>

#include "exact_search.hpp"
#include "mrs/core/random.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/test_support/design_generators.hpp"
#include "mrs/test_support/vf2_peer.hpp"

namespace {

using mrs::embedding::Answer;
using mrs::embedding::detail::exact_search;
using mrs::embedding::detail::StageLimits;
using mrs::graph::Design;
namespace ts = mrs::test_support;
using Clock = std::chrono::steady_clock;

using ts::vf2_monomorphism_exists;

// Medium pairs: a super-design of 6-40 modules (sparse general graph or polycube), a sub-design of up to 12,
// half of them minors of the super-design (mostly monomorphic, some needing subdivided links).
ts::DesignPair medium_pair(std::mt19937_64& rng) {
  const std::size_t n = mrs::uniform_size(rng, 6, 40);
  ts::DesignPair pair;
  const bool polycube = mrs::bernoulli(rng, 0.5);
  const Design shape =
      polycube ? ts::random_polycube_design(rng, n, mrs::bernoulli(rng, 0.5)) : ts::random_sparse_design(rng, n, n / 3);
  pair.super = ts::with_random_functions(shape, rng, 0.4);
  const std::size_t max_sub = std::min<std::size_t>(12, n);
  if (mrs::bernoulli(rng, 0.6)) {
    pair.sub = ts::random_minor_of(pair.super, rng, max_sub);
    pair.family = polycube ? "minor of polycube" : "minor of sparse";
  } else {
    const std::size_t k = mrs::uniform_size(rng, 2, max_sub);
    pair.sub = ts::with_random_functions(ts::random_sparse_design(rng, k, k / 4), rng, 0.1);
    pair.family = polycube ? "sparse in polycube" : "sparse in sparse";
  }
  return pair;
}

TEST(Vf2Peer, EveryMonomorphismFoundByVf2IsAnEmbeddingFoundByTheSearch) {
  constexpr std::uint64_t kSeed = 7;
  constexpr int kPairs = 300;
  std::mt19937_64 rng(kSeed);
  int both_yes = 0;
  int only_search_yes = 0;
  int both_no = 0;
  int search_undecided = 0;
  double vf2_seconds = 0.0;
  double search_seconds = 0.0;
  StageLimits limits;
  limits.node_limit = 200'000;
  for (int i = 0; i < kPairs; ++i) {
    const ts::DesignPair pair = medium_pair(rng);
    const auto t0 = Clock::now();
    const bool vf2 = vf2_monomorphism_exists(pair.sub, pair.super);
    const auto t1 = Clock::now();
    const auto out = exact_search(pair.sub, pair.super, limits);
    const auto t2 = Clock::now();
    vf2_seconds += std::chrono::duration<double>(t1 - t0).count();
    search_seconds += std::chrono::duration<double>(t2 - t1).count();
    if (vf2) {
      EXPECT_EQ(out.answer, Answer::yes) << "pair " << i << ": " << out.note << "\n  " << pair;
    }
    if (out.witness) {
      const auto check = mrs::proofs::check_embedding(pair.sub, pair.super, *out.witness);
      EXPECT_TRUE(check.ok) << "pair " << i << ": " << check.reason;
    }
    if (out.answer == Answer::undecided) {
      ++search_undecided;
    } else if (out.answer == Answer::yes) {
      ++(vf2 ? both_yes : only_search_yes);
    } else {
      ++both_no;
    }
  }
  std::printf(
      "[ vf2 peer ] %d pairs (6-40 modules, seed %llu): both yes %d, search yes / vf2 no %d, both no %d, "
      "search undecided %d; vf2 %.3f s, search %.3f s\n",
      kPairs, static_cast<unsigned long long>(kSeed), both_yes, only_search_yes, both_no, search_undecided, vf2_seconds,
      search_seconds);
  // The sample must exercise both the shared case and the topological one, or it shows little.
  EXPECT_GT(both_yes, 0);
  EXPECT_GT(only_search_yes, 0);
}

}  // namespace
