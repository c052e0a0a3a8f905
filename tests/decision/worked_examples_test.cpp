// The thesis' own worked examples (SPEC §3), checked number by number.
#include <gtest/gtest.h>

#include <vector>

#include "mrs/decision/decisions.hpp"
#include "mrs/decision/reduction.hpp"
#include "mrs/decision/score_table.hpp"

namespace mrs::decision {
namespace {

TEST(Reduction, WorkedExampleStoresV1WithWeightThreeAndV4WithWeightTwo) {
  const std::vector<double> rows{20, 35, 120, 20.3, 34.5, 121, 20.5, 34, 122, 21, 33, 130, 21, 32, 132};
  const std::vector<double> epsilon{0.5, 1, 2};
  const Reduction r = reduce(rows, epsilon);
  ASSERT_EQ(r.stored(), 2U);
  EXPECT_EQ(std::vector<double>(r.vector(0).begin(), r.vector(0).end()), (std::vector<double>{20, 35, 120}));
  EXPECT_EQ(std::vector<double>(r.vector(1).begin(), r.vector(1).end()), (std::vector<double>{21, 33, 130}));
  EXPECT_EQ(r.weights, (std::vector<std::uint64_t>{3, 2}));
}

}  // namespace
}  // namespace mrs::decision
