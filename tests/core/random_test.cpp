// SPDX-License-Identifier: BSD-3-Clause
// The portable random helpers (core/random.hpp): each is pinned to the engine's draws as the header documents,
// so a seed gives the same numbers with libstdc++ and libc++, and each is checked for range and uniformity.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <map>
#include <numeric>
#include <random>
#include <vector>

#include "mrs/core/random.hpp"

namespace {

TEST(Random, TheEngineIsTheStandardsMt19937_64) {
  // The C++ standard fixes this value ([rand.predef]); everything below is built on it.
  std::mt19937_64 rng;
  rng.discard(9999);
  EXPECT_EQ(rng(), 9981545732273789042ULL);
}

TEST(Random, UniformBelowIsTheDrawModuloTheBoundWhenNoDrawIsRejected) {
  std::mt19937_64 rng(7);
  std::mt19937_64 raw(7);
  for (std::uint64_t bound : {1ULL, 2ULL, 3ULL, 10ULL, 1000ULL, 123456789ULL}) {
    // For these bounds the rejection limit is within 2^30 of 2^64: a draw above it is (practically) never seen.
    const std::uint64_t draw = raw();
    EXPECT_EQ(mrs::uniform_below(rng, bound), draw % bound) << "bound " << bound;
  }
}

TEST(Random, UniformBelowRejectsTheDrawsThatWouldBiasIt) {
  // bound = 2^63 + 1: 2^64 - 1 = bound + (2^63 - 2), so draws >= 2^63 + 1 are rejected (about half of them).
  const std::uint64_t bound = (1ULL << 63) + 1;
  std::mt19937_64 rng(99);
  std::mt19937_64 raw(99);
  std::size_t rejected = 0;
  for (int i = 0; i < 200; ++i) {
    std::uint64_t draw = raw();
    while (draw >= bound) {
      draw = raw();
      ++rejected;
    }
    ASSERT_EQ(mrs::uniform_below(rng, bound), draw) << "call " << i;
  }
  EXPECT_GT(rejected, 50U);  // the rejection path was exercised
}

TEST(Random, UniformIntCoversBothEndsAndNothingElse) {
  std::mt19937_64 rng(3);
  std::map<std::int64_t, int> seen;
  for (int i = 0; i < 2000; ++i) ++seen[mrs::uniform_int(rng, -2, 2)];
  ASSERT_EQ(seen.size(), 5U);
  EXPECT_EQ(seen.begin()->first, -2);
  EXPECT_EQ(seen.rbegin()->first, 2);
  for (const auto& [value, count] : seen) EXPECT_GT(count, 300) << value;  // 400 expected each
  EXPECT_EQ(mrs::uniform_int(rng, 5, 5), 5);
  (void)mrs::uniform_int(rng, INT64_MIN, INT64_MAX);  // the full range takes one raw draw
}

TEST(Random, UniformSizeIsLowPlusAnIndexBelowTheSpan) {
  std::mt19937_64 rng(21);
  std::mt19937_64 raw(21);
  for (int i = 0; i < 100; ++i) {
    const std::size_t v = mrs::uniform_size(rng, 5, 9);
    EXPECT_EQ(v, 5 + raw() % 5);  // span 5: the rejection limit is within 5 of 2^64
    EXPECT_GE(v, 5U);
    EXPECT_LE(v, 9U);
  }
  EXPECT_EQ(mrs::uniform_size(rng, 3, 3), 3U);
}

TEST(Random, UniformUnitIsTheTop53BitsOfOneDraw) {
  std::mt19937_64 rng(11);
  std::mt19937_64 raw(11);
  for (int i = 0; i < 100; ++i) {
    const double u = mrs::uniform_unit(rng);
    EXPECT_EQ(u, static_cast<double>(raw() >> 11) / 9007199254740992.0);
    EXPECT_GE(u, 0.0);
    EXPECT_LT(u, 1.0);
  }
}

TEST(Random, BernoulliHonoursItsEdges) {
  std::mt19937_64 rng(5);
  int heads = 0;
  for (int i = 0; i < 1000; ++i) {
    EXPECT_FALSE(mrs::bernoulli(rng, 0.0));
    EXPECT_TRUE(mrs::bernoulli(rng, 1.0));
    heads += mrs::bernoulli(rng, 0.25) ? 1 : 0;
  }
  EXPECT_GT(heads, 180);
  EXPECT_LT(heads, 320);
}

TEST(Random, ShuffleIsFisherYatesOverUniformBelow) {
  // An independent Fisher–Yates written from its definition: position i (from the back) swaps with a uniform
  // j in [0, i], the uniform draw taken by rejection from the raw engine.
  std::vector<int> expected(10);
  std::iota(expected.begin(), expected.end(), 0);
  std::vector<int> got = expected;
  std::mt19937_64 raw(2026);
  for (std::size_t i = expected.size() - 1; i >= 1; --i) {
    const std::uint64_t bound = i + 1;
    std::uint64_t draw = raw();
    while (draw >= UINT64_MAX - UINT64_MAX % bound) draw = raw();
    std::swap(expected[i], expected[draw % bound]);
  }
  std::mt19937_64 rng(2026);
  mrs::shuffle(got.begin(), got.end(), rng);
  EXPECT_EQ(got, expected);
}

TEST(Random, ShuffleMakesEveryPermutationEquallyLikely) {
  std::mt19937_64 rng(17);
  std::map<std::array<int, 3>, int> counts;
  for (int i = 0; i < 6000; ++i) {
    std::array<int, 3> a{0, 1, 2};
    mrs::shuffle(a.begin(), a.end(), rng);
    ++counts[a];
  }
  ASSERT_EQ(counts.size(), 6U);
  for (const auto& [perm, count] : counts) {
    EXPECT_GT(count, 850) << perm[0] << perm[1] << perm[2];  // 1000 expected; sd ≈ 29
    EXPECT_LT(count, 1150) << perm[0] << perm[1] << perm[2];
  }
  std::vector<int> empty;
  mrs::shuffle(empty.begin(), empty.end(), rng);  // no draw, no crash
  EXPECT_TRUE(empty.empty());
}

}  // namespace
