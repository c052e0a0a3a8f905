// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Name tables: one row per value of a choice (an algorithm, a stage, a job kind) with the name that the command
/// line, JSON and campaign files use and one line of help. to_string, from_string, the command line's choices and
/// help and the campaign's parameter checks are all derived from the one table, so adding a value is adding a
/// row (CaDiCaL's options.hpp is the model). Declare a table with std::to_array<NameRow<E>>({...}) so that its
/// size follows its rows. Tables are small: every look-up is a linear scan, O(rows).

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/core/assert.hpp"

namespace mrs {

/// One row of a name table.
template <class E>
struct NameRow {
  E value;
  std::string_view name;  ///< the one spelling the command line, JSON and campaign files use
  std::string_view help;  ///< one line for --help, error messages and the docs
};

/// The name of `value`. Precondition: `table` has a row for it (a missing row is a bug, caught by MRS_ASSERT and
/// by each table's round-trip test).
template <class E, std::size_t N>
[[nodiscard]] std::string name_of(const std::array<NameRow<E>, N>& table, E value) {
  for (const NameRow<E>& row : table) {
    if (row.value == value) return std::string(row.name);
  }
  MRS_ASSERT(false, "a value without a row in its name table");
  return std::string(table.front().name);
}

/// The value named `name`, or nullopt when no row has that name.
template <class E, std::size_t N>
[[nodiscard]] std::optional<E> value_named(const std::array<NameRow<E>, N>& table, std::string_view name) {
  for (const NameRow<E>& row : table) {
    if (row.name == name) return row.value;
  }
  return std::nullopt;
}

/// Every name, in table order (the choices of a command-line option or a campaign parameter).
template <class E, std::size_t N>
[[nodiscard]] std::vector<std::string> names_of(const std::array<NameRow<E>, N>& table) {
  std::vector<std::string> names;
  names.reserve(N);
  for (const NameRow<E>& row : table) names.emplace_back(row.name);
  return names;
}

/// "a, b or c": every name in table order, for messages.
template <class E, std::size_t N>
[[nodiscard]] std::string name_list(const std::array<NameRow<E>, N>& table) {
  std::string out;
  for (std::size_t i = 0; i < N; ++i) {
    if (i > 0) out += i + 1 == N ? " or " : ", ";
    out += table[i].name;
  }
  return out;
}

/// One line per row, "name: help", for --help.
template <class E, std::size_t N>
[[nodiscard]] std::string name_help(const std::array<NameRow<E>, N>& table) {
  std::string out;
  for (const NameRow<E>& row : table) {
    if (!out.empty()) out += '\n';
    out += std::string(row.name) + ": " + std::string(row.help);
  }
  return out;
}

}  // namespace mrs
