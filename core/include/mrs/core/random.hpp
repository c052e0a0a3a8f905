// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Seeded random choices that are the same on every platform. std::mt19937_64's output is fixed by the C++
/// standard, but std::uniform_int_distribution, std::uniform_real_distribution, std::bernoulli_distribution and
/// std::shuffle are not: libstdc++ and libc++ turn the same engine draws into different numbers. Every seeded
/// choice of mrs (generators, spanning trees, test and benchmark instances) goes through these instead, so a
/// seed means the same design, tree or order everywhere.
///
/// Each function consumes whole 64-bit draws of the engine in a documented way; all are O(1) expected per call
/// except shuffle (O(n) expected).

#include <cstddef>
#include <cstdint>
#include <iterator>
#include <random>
#include <utility>

#include "mrs/core/assert.hpp"

namespace mrs {

/// A uniform integer in [0, bound), bound >= 1: draws until one falls below the largest multiple of bound
/// (rejection, so no modulo bias), then takes it modulo bound. Expected draws < 2.
[[nodiscard]] inline std::uint64_t uniform_below(std::mt19937_64& rng, std::uint64_t bound) {
  MRS_ASSERT(bound >= 1, "uniform_below needs a bound of at least 1");
  const std::uint64_t limit = UINT64_MAX - UINT64_MAX % bound;  // draws >= limit would favour small values
  std::uint64_t draw = rng();
  while (draw >= limit) draw = rng();
  return draw % bound;
}

/// A uniform index in [0, n), n >= 1 (uniform_below as a std::size_t).
[[nodiscard]] inline std::size_t uniform_index(std::mt19937_64& rng, std::size_t n) {
  return static_cast<std::size_t>(uniform_below(rng, static_cast<std::uint64_t>(n)));
}

/// A uniform integer in [low, high], low <= high (inclusive, as std::uniform_int_distribution).
[[nodiscard]] inline std::int64_t uniform_int(std::mt19937_64& rng, std::int64_t low, std::int64_t high) {
  MRS_ASSERT(low <= high, "uniform_int needs low <= high");
  const std::uint64_t span = static_cast<std::uint64_t>(high) - static_cast<std::uint64_t>(low);
  const std::uint64_t offset = span == UINT64_MAX ? rng() : uniform_below(rng, span + 1);
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(low) + offset);
}

/// A uniform std::size_t in [low, high], low <= high < SIZE_MAX (inclusive): low + uniform_index(high - low + 1).
[[nodiscard]] inline std::size_t uniform_size(std::mt19937_64& rng, std::size_t low, std::size_t high) {
  MRS_ASSERT(low <= high && high - low < SIZE_MAX, "uniform_size needs low <= high < SIZE_MAX");
  return low + uniform_index(rng, high - low + 1);
}

/// A uniform real in [0, 1) from the top 53 bits of one draw (every double k / 2^53 equally likely).
[[nodiscard]] inline double uniform_unit(std::mt19937_64& rng) { return static_cast<double>(rng() >> 11) * 0x1.0p-53; }

/// True with probability p (one draw; p <= 0 is never true, p >= 1 always).
[[nodiscard]] inline bool bernoulli(std::mt19937_64& rng, double p) { return uniform_unit(rng) < p; }

/// Fisher–Yates shuffle of [first, last): for i = n-1 down to 1, swap element i with a uniform j in [0, i].
/// Every permutation equally likely; n - 1 uniform_below calls. Call it qualified (mrs::shuffle), since
/// argument-dependent lookup would also find std::shuffle.
template <std::random_access_iterator It>
void shuffle(It first, It last, std::mt19937_64& rng) {
  const auto n = static_cast<std::uint64_t>(last - first);
  for (std::uint64_t i = n; i > 1; --i) {
    const std::uint64_t j = uniform_below(rng, i);
    using std::swap;
    swap(first[static_cast<std::ptrdiff_t>(i - 1)], first[static_cast<std::ptrdiff_t>(j)]);
  }
}

}  // namespace mrs
