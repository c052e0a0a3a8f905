// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Modules, their ids and their functions (docs/design/model.md).

#include <compare>
#include <functional>
#include <cstdint>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "mrs/graph/cell.hpp"

namespace mrs::graph {

/// The position of a module inside its Design: 0-based, dense, the index used by every algorithm.
/// A strong type so that it cannot be mixed with counts or with another design's ids by accident.
struct ModuleId {
  std::uint32_t value = 0;
  friend constexpr auto operator<=>(const ModuleId&, const ModuleId&) = default;
  [[nodiscard]] constexpr std::size_t index() const { return value; }
};

/// The id of a module as the user wrote it in a file: a non-negative integer or a string. Output always names
/// modules by their labels. Integers and strings never compare equal (`7` and `"7"` are different ids).
class ModuleLabel {
 public:
  ModuleLabel() = default;
  explicit ModuleLabel(std::uint64_t number) : value_(number) {}
  explicit ModuleLabel(std::string text) : value_(std::move(text)) {}

  [[nodiscard]] bool is_number() const { return std::holds_alternative<std::uint64_t>(value_); }
  [[nodiscard]] std::uint64_t number() const { return std::get<std::uint64_t>(value_); }
  [[nodiscard]] const std::string& text() const { return std::get<std::string>(value_); }
  /// For messages and pictures: the number in decimal, or the string as it is.
  [[nodiscard]] std::string to_string() const { return is_number() ? std::to_string(number()) : text(); }

  friend auto operator<=>(const ModuleLabel&, const ModuleLabel&) = default;
  friend bool operator==(const ModuleLabel&, const ModuleLabel&) = default;

 private:
  std::variant<std::uint64_t, std::string> value_{std::uint64_t{0}};
};

/// A hash for unordered containers of labels.
struct ModuleLabelHash {
  std::size_t operator()(const ModuleLabel& label) const noexcept {
    return label.is_number() ? std::hash<std::uint64_t>{}(label.number()) * 31 + 1
                             : std::hash<std::string>{}(label.text()) * 31;
  }
};

/// A set of function names (the thesis' unit block functionality φ), kept sorted and without repeats.
class FunctionSet {
 public:
  FunctionSet() = default;
  /// Sorts and removes repeats.
  explicit FunctionSet(std::vector<std::string> names);

  [[nodiscard]] const std::vector<std::string>& names() const { return names_; }
  [[nodiscard]] bool empty() const { return names_.empty(); }
  [[nodiscard]] std::size_t size() const { return names_.size(); }
  [[nodiscard]] bool contains(const std::string& name) const;
  /// functions(this) ⊆ functions(other): this block is subsumed by `other`. O(|this| + |other|).
  [[nodiscard]] bool subset_of(const FunctionSet& other) const;

  friend bool operator==(const FunctionSet&, const FunctionSet&) = default;

 private:
  std::vector<std::string> names_;
};

/// One module: its label, its functions, and optionally its lattice cell and residual energy.
struct Module {
  ModuleLabel label;
  FunctionSet functions;
  std::optional<Cell> cell;
  std::optional<double> energy;

  friend bool operator==(const Module&, const Module&) = default;
};

}  // namespace mrs::graph

template <>
struct std::hash<mrs::graph::ModuleId> {
  std::size_t operator()(mrs::graph::ModuleId id) const noexcept { return id.value; }
};
