// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/graph/json.hpp"

#include <limits>

namespace mrs::graph {

nlohmann::json to_json(const ModuleLabel& label) {
  return label.is_number() ? nlohmann::json(label.number()) : nlohmann::json(label.text());
}

nlohmann::json to_json(Cell cell) { return nlohmann::json::array({cell.x, cell.y, cell.z}); }

ModuleLabel label_from_json(const JsonCursor& cursor) {
  const auto& v = cursor.value();
  if (v.is_string()) {
    auto text = v.get<std::string>();
    if (text.empty()) cursor.fail("expected a non-empty string or a non-negative integer as module id");
    return ModuleLabel(std::move(text));
  }
  if (v.is_number_unsigned()) return ModuleLabel(v.get<std::uint64_t>());
  // -0 is the number 0, as -0.0 is below.
  if (v.is_number_integer() && v.get<std::int64_t>() == 0) return ModuleLabel(std::uint64_t{0});
  if (v.is_number_integer())
    cursor.fail("expected a non-negative integer or a string as module id, found a negative number");
  if (v.is_number_float()) {
    const double d = v.get<double>();
    if (d >= 0 && d <= 9007199254740992.0 && static_cast<double>(static_cast<std::uint64_t>(d)) == d)
      return ModuleLabel(static_cast<std::uint64_t>(d));
  }
  cursor.fail("expected a non-negative integer or a string as module id");
}

Cell cell_from_json(const JsonCursor& cursor) {
  cursor.expect_array(3);
  // ±2^20 per axis: far beyond any robot (10^6 modules in a line), safe from overflow in cell arithmetic, and
  // small enough that two designs at opposite corners are a bounded amount of work (2^28 apart, mrs plan ran out of
  // memory).
  constexpr std::int64_t kLimit = std::int64_t{1} << 20;
  return Cell{static_cast<int>(cursor.at(std::size_t{0}).as_integer(-kLimit, kLimit)),
              static_cast<int>(cursor.at(std::size_t{1}).as_integer(-kLimit, kLimit)),
              static_cast<int>(cursor.at(std::size_t{2}).as_integer(-kLimit, kLimit))};
}

}  // namespace mrs::graph
