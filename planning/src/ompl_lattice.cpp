// SPDX-License-Identifier: BSD-3-Clause
// The move model of OMPL's control space (ompl_lattice.hpp), without OMPL types.
#include "ompl_lattice.hpp"

#include <algorithm>

#include "lattice.hpp"
#include "mrs/core/assert.hpp"

namespace mrs::planning::detail {

// ---------------------------------------------------------------------------------------------------------------
// The control model (no OMPL types).

const std::vector<Cell>& offsets() {
  static const std::vector<Cell> all = [] {
    std::vector<Cell> out(kUnit.begin(), kUnit.end());
    for (std::size_t a = 0; a < kUnit.size(); ++a) {
      for (std::size_t b = a + 1; b < kUnit.size(); ++b) {
        if (perpendicular(kUnit[a], kUnit[b])) out.push_back(kUnit[a] + kUnit[b]);
      }
    }
    return out;
  }();
  return all;
}

int offset_index(Cell d) {
  const auto& all = offsets();
  const auto it = std::find(all.begin(), all.end(), d);
  return it == all.end() ? -1 : static_cast<int>(it - all.begin());
}

bool contains(const std::vector<Cell>& sorted, Cell c) { return std::binary_search(sorted.begin(), sorted.end(), c); }

bool connected_without(const std::vector<Cell>& sorted, std::optional<Cell> skip) {
  std::vector<Cell> rest;
  rest.reserve(sorted.size());
  for (const Cell c : sorted) {
    if (!skip || c != *skip) rest.push_back(c);
  }
  if (rest.size() <= 1) return true;
  std::vector<char> seen(rest.size(), 0);
  std::vector<std::size_t> stack{0};
  seen[0] = 1;
  std::size_t count = 1;
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    for (const Cell d : kUnit) {
      const auto it = std::lower_bound(rest.begin(), rest.end(), rest[i] + d);
      if (it == rest.end() || *it != rest[i] + d) continue;
      const auto j = static_cast<std::size_t>(it - rest.begin());
      if (seen[j] == 0) {
        seen[j] = 1;
        ++count;
        stack.push_back(j);
      }
    }
  }
  return count == rest.size();
}

std::vector<Cell> sorted_copy(const std::vector<Cell>& cells) {
  std::vector<Cell> s = cells;
  std::sort(s.begin(), s.end());
  return s;
}

std::optional<MoveKind> move_kind(const std::vector<Cell>& sorted, Cell from, Cell to) {
  std::optional<MoveKind> found;
  const auto occ = [&](Cell c) { return c != from && contains(sorted, c); };
  for_each_move(from, occ, [&](Cell target, MoveKind kind) {
    if (target == to) found = kind;
  });
  return found;
}

std::vector<char> articulation_by_module(const std::vector<Cell>& cells, const std::vector<Cell>& sorted) {
  const std::vector<char> ap_sorted =
      articulation_points(sorted.size(), [&sorted](std::size_t v, std::size_t k) -> std::int64_t {
        const Cell next = sorted[v] + kUnit[k];
        const auto it = std::lower_bound(sorted.begin(), sorted.end(), next);
        return it == sorted.end() || *it != next ? -1 : static_cast<std::int64_t>(it - sorted.begin());
      });
  std::vector<char> ap(cells.size(), 0);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ap[i] =
        ap_sorted[static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), cells[i]) - sorted.begin())];
  }
  return ap;
}

Cell move_offset(int k) {
  MRS_ASSERT(k >= 0 && k < kMoveOffsets, "move offset out of range");
  return offsets()[static_cast<std::size_t>(k)];
}

std::optional<CellMove> legal_control(const std::vector<Cell>& cells, std::size_t module, int k) {
  if (module >= cells.size() || k < 0 || k >= kMoveOffsets) return std::nullopt;
  const std::vector<Cell> sorted = sorted_copy(cells);
  const Cell from = cells[module];
  const Cell to = from + move_offset(k);
  const std::optional<MoveKind> kind = move_kind(sorted, from, to);
  // Connected after the move: the others are connected without the mover, and its target touches one of them
  // (a slide's target touches its support b + n, a convex target its pivot a + n), so the whole is.
  if (!kind || !connected_without(sorted, from)) return std::nullopt;
  return CellMove{from, to, *kind};
}

std::vector<int> legal_controls(const std::vector<Cell>& cells) {
  const std::vector<Cell> sorted = sorted_copy(cells);
  const std::vector<char> ap = articulation_by_module(cells, sorted);
  std::vector<int> out;
  std::vector<int> mine;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    // Connected after a move exactly when the mover is not an articulation point (see legal_control).
    if (ap[i] != 0) continue;
    const Cell from = cells[i];
    const auto occ = [&](Cell c) { return c != from && contains(sorted, c); };
    mine.clear();
    for_each_move(from, occ, [&](Cell to, MoveKind) { mine.push_back(offset_index(to - from)); });
    std::sort(mine.begin(), mine.end());
    for (const int k : mine) out.push_back(static_cast<int>(i) * kMoveOffsets + k);
  }
  return out;
}

}  // namespace mrs::planning::detail
