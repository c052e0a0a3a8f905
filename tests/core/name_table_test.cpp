// SPDX-License-Identifier: BSD-3-Clause
// Name tables: names and values round-trip, an unknown name has no value, and the derived lists keep the order.
#include <gtest/gtest.h>

#include <array>
#include <string>
#include <vector>

#include "mrs/core/name_table.hpp"

namespace {

enum class Colour { red, green, blue };

constexpr auto kColours = std::to_array<mrs::NameRow<Colour>>({
    {Colour::red, "red", "the first"},
    {Colour::green, "green", "the second"},
    {Colour::blue, "blue", "the third"},
});

TEST(NameTable, NamesAndValuesRoundTrip) {
  for (const auto& row : kColours) {
    EXPECT_EQ(mrs::name_of(kColours, row.value), row.name);
    EXPECT_EQ(mrs::value_named(kColours, row.name), row.value);
  }
  EXPECT_EQ(mrs::name_of(kColours, Colour::green), "green");
}

TEST(NameTable, AnUnknownOrMisspelledNameHasNoValue) {
  EXPECT_FALSE(mrs::value_named(kColours, "purple").has_value());
  EXPECT_FALSE(mrs::value_named(kColours, "Red").has_value());
  EXPECT_FALSE(mrs::value_named(kColours, "").has_value());
}

TEST(NameTable, DerivedListsKeepTheTableOrder) {
  EXPECT_EQ(mrs::names_of(kColours), (std::vector<std::string>{"red", "green", "blue"}));
  EXPECT_EQ(mrs::name_list(kColours), "red, green or blue");
  EXPECT_EQ(mrs::name_help(kColours), "red: the first\ngreen: the second\nblue: the third");
}

}  // namespace
