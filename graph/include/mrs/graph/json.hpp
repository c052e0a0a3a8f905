// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Opt-in JSON conversions of graph values, for other layers' file formats (plans, witnesses). Including this
/// header brings nlohmann/json in; the rest of graph/ does not need it.

#include <nlohmann/json.hpp>

#include "mrs/core/json_reader.hpp"
#include "mrs/graph/cell.hpp"
#include "mrs/graph/module.hpp"

namespace mrs::graph {

[[nodiscard]] nlohmann::json to_json(const ModuleLabel& label);
[[nodiscard]] nlohmann::json to_json(Cell cell);
/// A non-negative integer or a string; anything else fails at the cursor.
[[nodiscard]] ModuleLabel label_from_json(const JsonCursor& cursor);
/// An array of three integers.
[[nodiscard]] Cell cell_from_json(const JsonCursor& cursor);

}  // namespace mrs::graph
