// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// The design file format `mrs-design-1` (docs/design/model.md) and DOT export.
///
/// Reading either returns a complete Design or throws mrs::InputError naming the file, the JSON path and what
/// was expected; nothing is ever partly loaded. Writing is deterministic, and parse(format(d)) == d.

#include <string>
#include <string_view>

#include "mrs/graph/design.hpp"

namespace mrs::graph {

/// Largest module count a file may hold.
inline constexpr std::size_t kMaxModules = 1'000'000;

/// Parses mrs-design-1 text. `source` names the input in messages. Throws mrs::InputError.
[[nodiscard]] Design parse_design(std::string_view text, const std::string& source = "<string>");
/// Reads a file (`-` is standard input) and parses it.
[[nodiscard]] Design read_design(const std::string& path);

/// The mrs-design-1 text of a design: one module per line, links omitted when they are the face adjacency.
[[nodiscard]] std::string format_design(const Design& design);
/// Writes format_design(design) atomically (`-` is standard output).
void write_design(const Design& design, const std::string& path);

/// Graphviz DOT text: modules named by label, functions in the node label, positions from cells when present.
[[nodiscard]] std::string to_dot(const Design& design);

}  // namespace mrs::graph
