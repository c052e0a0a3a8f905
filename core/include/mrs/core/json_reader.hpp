// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Reading JSON input with messages that name the file, the JSON path and what was expected.
/// Every reader of a JSON file in mrs (designs, plans, decision configs) goes through JsonCursor, so that all
/// of them reject unknown keys and wrong types the same way (docs/design/model.md).

#include <cstdint>
#include <initializer_list>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <string_view>

namespace mrs {

/// Parses JSON text; a syntax error throws InputError with `line L, column C` of the offending byte.
[[nodiscard]] nlohmann::json parse_json(std::string_view text, const std::string& source);

/// A position inside a parsed JSON document: the value, its path (`modules[3].cell`) and the file name.
/// Cheap to copy; it refers to the document, which must outlive it.
class JsonCursor {
 public:
  JsonCursor(const nlohmann::json& value, std::string source, std::string path = "");

  [[nodiscard]] const nlohmann::json& value() const noexcept { return *value_; }
  [[nodiscard]] const std::string& path() const noexcept { return path_; }
  [[nodiscard]] const std::string& source() const noexcept { return source_; }

  /// Throws InputError at this position with `message`.
  [[noreturn]] void fail(const std::string& message) const;

  /// Requires an object whose keys are all in `allowed`; an unknown key fails at that key's path.
  void expect_object(std::initializer_list<std::string_view> allowed) const;
  /// Requires an array (optionally of exactly `size` elements) and returns its size.
  std::size_t expect_array(std::optional<std::size_t> size = std::nullopt) const;

  [[nodiscard]] bool has(std::string_view key) const;
  /// The member `key` of an object; fails if it is missing.
  [[nodiscard]] JsonCursor at(std::string_view key) const;
  /// The member `key` of an object, or nothing if it is missing (or null when `null_is_missing`).
  [[nodiscard]] std::optional<JsonCursor> find(std::string_view key) const;
  /// Element `index` of an array.
  [[nodiscard]] JsonCursor at(std::size_t index) const;

  [[nodiscard]] std::string as_string() const;
  [[nodiscard]] bool as_bool() const;
  /// A finite number.
  [[nodiscard]] double as_number() const;
  /// An integer (no fraction) within [lo, hi].
  [[nodiscard]] std::int64_t as_integer(std::int64_t lo, std::int64_t hi) const;

 private:
  const nlohmann::json* value_;
  std::string source_;
  std::string path_;
};

}  // namespace mrs
