// SPDX-License-Identifier: BSD-3-Clause
// kAlgorithms and kStages, the one name table of each choice: one row per enumerator in enumerator order, names
// distinct, every name round-trips through to_string and back, and help is never empty.
#include <gtest/gtest.h>

#include <array>
#include <cstddef>
#include <set>
#include <string>

#include "mrs/embedding/embed.hpp"

namespace mrs::embedding {
namespace {

// `from_string` is the table's parser. The enum and the table are derived from the same X-macro rows, so row i
// must hold enumerator i (the dispatch tables index by enumerator).
template <class E, std::size_t N, class FromString>
void expect_one_row_per_value(const std::array<NameRow<E>, N>& table, FromString from_string) {
  std::set<std::string> seen;
  for (std::size_t i = 0; i < N; ++i) {
    const auto value = static_cast<E>(i);
    EXPECT_EQ(table[i].value, value) << "row " << i;
    const std::string name = to_string(value);
    EXPECT_EQ(from_string(name), value) << name;
    EXPECT_TRUE(seen.insert(name).second) << name << " twice";
    EXPECT_FALSE(table[i].help.empty()) << name;
  }
}

TEST(Names, EveryAlgorithmHasOneRowAndItsNameRoundTrips) {
  expect_one_row_per_value(kAlgorithms, algorithm_from_string);
  EXPECT_EQ(to_string(Algorithm::automatic), "auto");
  EXPECT_FALSE(algorithm_from_string("automatic").has_value());
}

TEST(Names, EveryStageHasOneRowAndItsNameRoundTrips) {
  expect_one_row_per_value(kStages, stage_from_string);
  EXPECT_EQ(to_string(Stage::set_rootings), "set-rootings");
  EXPECT_FALSE(stage_from_string("set_rootings").has_value());
}

}  // namespace
}  // namespace mrs::embedding
