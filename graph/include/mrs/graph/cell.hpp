// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Cells of the cubic lattice (docs/design/model.md).

#include <array>
#include <compare>
#include <cstddef>
#include <cstdint>
#include <functional>

namespace mrs::graph {

/// Integer coordinates of one cell of the cubic lattice.
struct Cell {
  int x = 0;
  int y = 0;
  int z = 0;

  friend constexpr auto operator<=>(const Cell&, const Cell&) = default;
  friend constexpr Cell operator+(Cell a, Cell b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
  friend constexpr Cell operator-(Cell a, Cell b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
};

/// The six unit vectors of the lattice: +x, -x, +y, -y, +z, -z.
inline constexpr std::array<Cell, 6> kDirections{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

/// L1 (Manhattan) distance between two cells.
[[nodiscard]] constexpr int manhattan(Cell a, Cell b) {
  const auto abs = [](int v) { return v < 0 ? -v : v; };
  return abs(a.x - b.x) + abs(a.y - b.y) + abs(a.z - b.z);
}

/// Two cells are face-adjacent when they differ by one in exactly one coordinate.
[[nodiscard]] constexpr bool face_adjacent(Cell a, Cell b) { return manhattan(a, b) == 1; }

/// A hash for unordered containers of cells.
struct CellHash {
  std::size_t operator()(const Cell& c) const noexcept {
    std::uint64_t h = static_cast<std::uint32_t>(c.x);
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint32_t>(c.y);
    h = h * 0x9E3779B97F4A7C15ULL ^ static_cast<std::uint32_t>(c.z);
    return static_cast<std::size_t>(h ^ (h >> 29));
  }
};

}  // namespace mrs::graph
