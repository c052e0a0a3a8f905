// SPDX-License-Identifier: BSD-3-Clause
// The Hungarian solver (planning/src/hungarian.hpp, private: the goal assignment and the A* heuristic use it)
// against brute force: on every small cost matrix its matching is a permutation whose cost is the minimum over
// all k! permutations. The lower bound of every plan rests on this optimality.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <limits>
#include <cstdint>
#include <numeric>
#include <vector>

#include "hungarian.hpp"

namespace {

using Matrix = std::vector<std::vector<std::int64_t>>;

std::int64_t cost_of(const Matrix& c, const std::vector<std::size_t>& row_to_col) {
  std::int64_t total = 0;
  for (std::size_t i = 0; i < row_to_col.size(); ++i) total += c[i][row_to_col[i]];
  return total;
}

// Brute force: the least total over every permutation.
std::int64_t brute_force_minimum(const Matrix& c) {
  std::vector<std::size_t> perm(c.size());
  std::iota(perm.begin(), perm.end(), 0);
  std::int64_t best = INT64_MAX;
  do {
    best = std::min(best, cost_of(c, perm));
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

std::vector<std::size_t> solve(const Matrix& c) {
  return mrs::planning::detail::hungarian(c.size(), [&](std::size_t i, std::size_t j) { return c[i][j]; });
}

bool is_permutation_of_columns(const std::vector<std::size_t>& row_to_col, std::size_t k) {
  std::vector<char> seen(k, 0);
  for (const std::size_t j : row_to_col) {
    if (j >= k || seen[j] != 0) return false;
    seen[j] = 1;
  }
  return row_to_col.size() == k;
}

TEST(Hungarian, SolvesAHandCheckedMatrix) {
  const Matrix c{{4, 1, 3}, {2, 0, 5}, {3, 2, 2}};
  // Permutations: (0,1,2) 4+0+2=6, (0,2,1) 4+5+2=11, (1,0,2) 1+2+2=5, (1,2,0) 1+5+3=9, (2,0,1) 3+2+2=7,
  // (2,1,0) 3+0+3=6. The unique optimum is rows -> columns (1, 0, 2) at 5.
  const auto m = solve(c);
  EXPECT_EQ(m, (std::vector<std::size_t>{1, 0, 2}));
  EXPECT_EQ(cost_of(c, m), 5);
}

TEST(Hungarian, HandlesTheEmptyAndTheOneByOneMatrix) {
  EXPECT_TRUE(solve(Matrix{}).empty());
  EXPECT_EQ(solve(Matrix{{7}}), (std::vector<std::size_t>{0}));
}

TEST(Hungarian, HonoursItsStopBeforeAnyRow) {
  const Matrix c{{1, 2}, {3, 4}};
  const auto r = mrs::planning::detail::hungarian_until(
      2, [&](std::size_t i, std::size_t j) { return c[i][j]; }, [] { return true; });
  EXPECT_FALSE(r.has_value());
}

RC_GTEST_PROP(Hungarian, FindsTheMinimumOfEverySmallMatrix, ()) {
  // Sizes up to 7 (5040 permutations); costs small and repeated, so ties and degenerate matrices are common,
  // and large ones (the planner's costs are move distances, up to thousands; infeasible pairs get a big cost).
  const auto k = *rc::gen::inRange<std::size_t>(1, 8);
  const auto big = *rc::gen::arbitrary<bool>();
  const auto high = big ? std::int64_t{1'000'000} : std::int64_t{6};
  Matrix c(k, std::vector<std::int64_t>(k));
  for (auto& row : c) {
    for (auto& x : row) x = *rc::gen::inRange<std::int64_t>(0, high);
  }
  const auto m = solve(c);
  RC_ASSERT(is_permutation_of_columns(m, k));
  RC_ASSERT(cost_of(c, m) == brute_force_minimum(c));
}

RC_GTEST_PROP(Hungarian, NegativeCostsAndAConstantRowShiftKeepTheOptimum, ()) {
  // Adding a constant to one row changes every permutation's cost by the same amount, so the optimum moves by
  // exactly that constant (a metamorphic check that also covers negative entries).
  const auto k = *rc::gen::inRange<std::size_t>(1, 7);
  Matrix c(k, std::vector<std::int64_t>(k));
  for (auto& row : c) {
    for (auto& x : row) x = *rc::gen::inRange<std::int64_t>(-50, 50);
  }
  const auto row = *rc::gen::inRange<std::size_t>(0, k);
  const auto shift = *rc::gen::inRange<std::int64_t>(-100, 100);
  Matrix shifted = c;
  for (auto& x : shifted[row]) x += shift;
  const std::int64_t best = cost_of(c, solve(c));
  RC_ASSERT(best == brute_force_minimum(c));
  RC_ASSERT(cost_of(shifted, solve(shifted)) == best + shift);
}

}  // namespace

namespace {

// The dense form (hungarian.hpp, the goal assignment's) against the scalar one on the same matrix: the same
// matching and the same potentials, in 32 and in 64 bits, with and without forbidden pairs (-1).
void expect_dense_matches_scalar(std::size_t k, std::size_t m, const std::vector<std::int32_t>& matrix,
                                 std::int64_t forbidden) {
  using namespace mrs::planning::detail;
  const auto never = [] { return false; };
  Potentials scalar;
  const auto cost = [&](std::size_t i, std::size_t j) -> std::int64_t {
    const std::int32_t v = matrix[i * m + j];
    return v < 0 ? forbidden : v;
  };
  const auto expected = rectangular_hungarian_until(k, m, cost, never, &scalar);
  ASSERT_TRUE(expected.has_value());
  bool overflow = true;
  Potentials wide;
  const auto in64 = dense_hungarian_until<std::int64_t>(k, m, matrix.data(), forbidden, never, &wide, &overflow);
  ASSERT_FALSE(overflow);
  ASSERT_TRUE(in64.has_value());
  EXPECT_EQ(*in64, *expected);
  EXPECT_EQ(wide.row, scalar.row);
  EXPECT_EQ(wide.column, scalar.column);
  Potentials narrow;
  const auto in32 = dense_hungarian_until<std::int32_t>(k, m, matrix.data(), forbidden, never, &narrow, &overflow);
  if (forbidden >= (std::int64_t{1} << 28)) {
    EXPECT_TRUE(overflow);  // the caller then runs the 64-bit form
    return;
  }
  // With forbidden pairs the searches' path lengths (the potentials' bound) may pass 2^28 even when the forbidden
  // cost fits (a seed found k = 40 searches through pairs of cost 2^20): the 32-bit form then says so and the
  // caller runs the 64-bit one. Without forbidden pairs (entries below 100 000, k <= 43) it must fit.
  const bool any_forbidden = std::find(matrix.begin(), matrix.end(), -1) != matrix.end();
  if (overflow && any_forbidden) return;
  ASSERT_FALSE(overflow);
  ASSERT_TRUE(in32.has_value());
  EXPECT_EQ(*in32, *expected);
  EXPECT_EQ(narrow.row, scalar.row);
  EXPECT_EQ(narrow.column, scalar.column);
  // The same matrix in 16-bit entries (the goal assignment's form when they fit).
  if (*std::max_element(matrix.begin(), matrix.end()) > std::numeric_limits<std::int16_t>::max()) return;
  const std::vector<std::int16_t> halves(matrix.begin(), matrix.end());
  Potentials half;
  const auto in16 = dense_hungarian_until<std::int32_t>(k, m, halves.data(), forbidden, never, &half, &overflow);
  ASSERT_FALSE(overflow);
  ASSERT_TRUE(in16.has_value());
  EXPECT_EQ(*in16, *expected);
  EXPECT_EQ(half.row, scalar.row);
  EXPECT_EQ(half.column, scalar.column);
}

}  // namespace

RC_GTEST_PROP(Hungarian, TheDenseFormGivesTheScalarFormsMatchingAndPotentials, ()) {
  const auto k = *rc::gen::inRange<std::size_t>(1, 40);
  const auto m = k + *rc::gen::inRange<std::size_t>(0, 4);
  const auto high = *rc::gen::element<std::int32_t>(3, 8, 40, 100000);
  const auto with_forbidden = *rc::gen::arbitrary<bool>();
  const auto forbidden = *rc::gen::element<std::int64_t>(std::int64_t{1} << 20, std::int64_t{41} << 22);
  std::vector<std::int32_t> matrix(k * m);
  for (auto& x : matrix) {
    x = *rc::gen::inRange<std::int32_t>(0, high);
    if (with_forbidden && *rc::gen::inRange(0, 10) == 0) x = -1;
  }
  expect_dense_matches_scalar(k, m, matrix, forbidden);
}

TEST(Hungarian, TheDenseFormMatchesOnALargeTiedMatrix) {
  // 300 x 300, costs 0..5 (many ties, long augmenting searches, as the planner's move distances).
  const std::size_t k = 300;
  std::vector<std::int32_t> matrix(k * k);
  std::uint64_t x = 12345;
  for (auto& c : matrix) {
    x = x * 6364136223846793005ULL + 1442695040888963407ULL;
    c = static_cast<std::int32_t>((x >> 33) % 6);
  }
  expect_dense_matches_scalar(k, k, matrix, std::int64_t{301} << 22);
  expect_dense_matches_scalar(k, k, matrix, 0);
}

// The warm start (planning/src/greedy.cpp's trip prices re-solve from the last solve's column potentials): whatever
// the start, the matching is a minimum (brute force) and the potentials a feasible dual, tight on the matching, so
// its prices are an optimum's.
RC_GTEST_PROP(Hungarian, TheWarmDenseFormIsOptimalFromAnyStart, ()) {
  const auto k = static_cast<std::size_t>(*rc::gen::inRange(1, 7));
  std::vector<std::int32_t> matrix(k * k);
  for (auto& x : matrix) x = *rc::gen::inRange<std::int32_t>(0, 40);
  std::vector<std::int64_t> start(k);
  for (auto& s : start) s = -*rc::gen::inRange<std::int64_t>(0, 60);
  mrs::planning::detail::Potentials p;
  bool overflow = false;
  const auto warm = mrs::planning::detail::dense_hungarian_until<std::int32_t>(
      k, k, matrix.data(), 0, [] { return false; }, &p, &overflow, &start);
  RC_ASSERT(warm.has_value());
  Matrix c(k, std::vector<std::int64_t>(k));
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = 0; j < k; ++j) c[i][j] = matrix[i * k + j];
  RC_ASSERT(cost_of(c, *warm) == brute_force_minimum(c));
  for (std::size_t i = 0; i < k; ++i) {
    for (std::size_t j = 0; j < k; ++j) RC_ASSERT(p.row[i] + p.column[j] <= c[i][j]);
    RC_ASSERT(p.row[i] + p.column[(*warm)[i]] == c[i][(*warm)[i]]);
  }
}
