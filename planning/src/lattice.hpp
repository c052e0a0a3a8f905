// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private helpers of planning/: a dense occupancy grid and the single-module move generator of the
// sliding-cube model (docs/design/moves.md). The checker in proofs/ re-derives all of this on its own.

#include <algorithm>
#include <array>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include "mrs/graph/cell.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning::detail {

using graph::Cell;

inline constexpr std::array<Cell, 6> kUnit{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

inline bool perpendicular(Cell a, Cell b) { return a.x * b.x + a.y * b.y + a.z * b.z == 0; }

// Module index per cell (-1 empty) over a box; cells outside the box read as empty and are never written.
// Large boxes fall back to a hash map.
class Grid {
 public:
  Grid() = default;
  Grid(Cell low, Cell high) {
    const auto span = [](int a, int b) { return static_cast<std::int64_t>(b) - a + 1; };
    sx_ = span(low.x, high.x);
    sy_ = span(low.y, high.y);
    sz_ = span(low.z, high.z);
    low_ = low;
    const std::int64_t volume = sx_ * sy_ * sz_;
    dense_ = volume <= kDenseLimit;
    if (dense_) cells_.assign(static_cast<std::size_t>(volume), -1);
  }
  // Always inlined: the searches call these in their innermost loops (GCC otherwise kept them out of line, a
  // fifth of the greedy's time at 4000 modules).
  [[nodiscard, gnu::always_inline]] std::int32_t at(Cell c) const {
    if (dense_) {
      const std::int64_t i = index(c);
      return i < 0 ? -1 : cells_[static_cast<std::size_t>(i)];
    }
    const auto it = sparse_.find(c);
    return it == sparse_.end() ? -1 : it->second;
  }
  [[nodiscard, gnu::always_inline]] bool occupied(Cell c) const { return at(c) >= 0; }
  void set(Cell c, std::int32_t module) {
    if (dense_) {
      const std::int64_t i = index(c);
      if (i >= 0) cells_[static_cast<std::size_t>(i)] = module;
    } else if (module < 0) {
      sparse_.erase(c);
    } else {
      sparse_[c] = module;
    }
  }
  [[nodiscard]] bool inside(Cell c) const { return !dense_ || index(c) >= 0; }
  [[nodiscard]] bool dense() const { return dense_; }
  [[nodiscard]] std::int64_t volume() const { return sx_ * sy_ * sz_; }
  // Dense boxes only: the value at a box index (index() of a cell inside the box), and the index steps of one
  // cell along y and z (x steps by 1), for searches that walk the box by index instead of by cell.
  [[nodiscard, gnu::always_inline]] std::int32_t at_index(std::int64_t i) const {
    return cells_[static_cast<std::size_t>(i)];
  }
  void set_index(std::int64_t i, std::int32_t value) { cells_[static_cast<std::size_t>(i)] = value; }
  [[nodiscard]] std::int64_t step_of(Cell d) const { return (d.z * sy_ + d.y) * sx_ + d.x; }
  /// The cell's index in the box (x fastest), -1 outside it; dense or not.
  [[nodiscard, gnu::always_inline]] std::int64_t index(Cell c) const {
    const std::int64_t x = static_cast<std::int64_t>(c.x) - low_.x;
    const std::int64_t y = static_cast<std::int64_t>(c.y) - low_.y;
    const std::int64_t z = static_cast<std::int64_t>(c.z) - low_.z;
    if (x < 0 || y < 0 || z < 0 || x >= sx_ || y >= sy_ || z >= sz_) return -1;
    return (z * sy_ + y) * sx_ + x;
  }

 private:
  static constexpr std::int64_t kDenseLimit = std::int64_t{1} << 25;
  bool dense_ = true;
  Cell low_;
  std::int64_t sx_ = 0, sy_ = 0, sz_ = 0;
  std::vector<std::int32_t> cells_;
  std::unordered_map<Cell, std::int32_t, graph::CellHash> sparse_;
};

// A Grid of per-search values (distances, search trees) that remembers the cells it wrote, so that the next
// search clears only those instead of the whole box.
class ScratchGrid {
 public:
  ScratchGrid() = default;
  ScratchGrid(Cell low, Cell high) : grid_(low, high) {}
  // Always inlined: the searches call these in their innermost loops (GCC otherwise kept them out of line, a
  // fifth of the greedy's time at 4000 modules).
  [[nodiscard, gnu::always_inline]] std::int32_t at(Cell c) const { return grid_.at(c); }
  [[nodiscard]] bool inside(Cell c) const { return grid_.inside(c); }
  [[nodiscard]] std::int64_t index(Cell c) const { return grid_.index(c); }
  void set(Cell c, std::int32_t value) {
    if (!grid_.dense()) {
      grid_.set(c, value);
      written_.push_back(c);
      return;
    }
    const std::int64_t i = grid_.index(c);
    if (i >= 0) set_index(i, value);
  }
  // Dense boxes only (Grid::at_index).
  [[nodiscard, gnu::always_inline]] std::int32_t at_index(std::int64_t i) const { return grid_.at_index(i); }
  void set_index(std::int64_t i, std::int32_t value) {
    grid_.set_index(i, value);
    written_index_.push_back(i);
  }
  void clear() {
    for (const Cell c : written_) grid_.set(c, -1);
    for (const std::int64_t i : written_index_) grid_.set_index(i, -1);
    written_.clear();
    written_index_.clear();
  }

 private:
  Grid grid_;
  std::vector<Cell> written_;                // sparse boxes
  std::vector<std::int64_t> written_index_;  // dense boxes
};

// The 18 cells of the 3x3x3 block around a cell that a move can read (6 faces, 12 edges; no corner), as bits of a
// mask: for_each_move() asks `occupied` once per cell instead of once per condition (up to ~60 asks per cell).
namespace moves {
[[nodiscard]] constexpr int block_bit(Cell o) { return (o.z + 1) * 9 + (o.y + 1) * 3 + (o.x + 1); }
struct Pair {
  int n;      // bit of the face cell a + n (a slide's support beside the mover, a convex transition's pivot)
  int edge;   // bit of a + d + n (a slide's second support, a convex transition's target)
  Cell step;  // d + n
};
struct Table {
  std::array<int, 6> face{};                           // bit of a + d, per kUnit index
  std::array<std::array<Pair, 4>, 6> perpendicular{};  // the four n perpendicular to d, in kUnit order
  std::array<Cell, 18> cell{};                         // the 18 offsets the mask is gathered from
  std::array<int, 18> bit{};
};
constexpr Table make_table() {
  Table t;
  std::size_t k = 0;
  for (std::size_t i = 0; i < 6; ++i) {
    const Cell d = kUnit[i];
    t.face[i] = block_bit(d);
    t.cell[k] = d;
    t.bit[k++] = block_bit(d);
    std::size_t j = 0;
    for (const Cell n : kUnit) {
      if (d.x * n.x + d.y * n.y + d.z * n.z != 0) continue;
      const Cell e{d.x + n.x, d.y + n.y, d.z + n.z};
      t.perpendicular[i][j++] = Pair{block_bit(n), block_bit(e), e};
    }
  }
  // The 12 edges, each once (from the pairs d < n by kUnit index).
  for (std::size_t i = 0; i < 6; ++i)
    for (std::size_t j = i + 1; j < 6; ++j) {
      const Cell d = kUnit[i];
      const Cell n = kUnit[j];
      if (d.x * n.x + d.y * n.y + d.z * n.z != 0) continue;
      const Cell e{d.x + n.x, d.y + n.y, d.z + n.z};
      t.cell[k] = e;
      t.bit[k++] = block_bit(e);
    }
  return t;
}
inline constexpr Table kTable = make_table();
}  // namespace moves

// The cells of the 3x3x3 block around `from` that a move reads (moves::kTable.cell), as a mask of block bits:
// occupied(c) says whether c holds another module.
template <class Occupied>
[[nodiscard, gnu::always_inline]] inline std::uint32_t occupied_mask(Cell from, const Occupied& occupied) {
  const moves::Table& t = moves::kTable;
  std::uint32_t mask = 0;
  for (std::size_t k = 0; k < t.cell.size(); ++k) {
    if (occupied(from + t.cell[k])) mask |= std::uint32_t{1} << t.bit[k];
  }
  return mask;
}

// The legal moves of a module whose neighbourhood is `mask` (occupied_mask): f(i, -1) for the slide along
// kUnit[i], f(i, j) for the convex transition to kTable.perpendicular[i][j].step; slides first, by i, then the
// convex transitions by i, then j. A convex target a + d + n has two corners (d then n, or n then d), but their
// conditions exclude each other (one needs a + n occupied and a + d empty, the other the reverse), so every
// target is reported once.
template <class F>
[[gnu::always_inline]] inline void for_each_move_of_mask(std::uint32_t mask, F&& f) {
  const moves::Table& t = moves::kTable;
  const auto held = [mask](int bit) { return ((mask >> bit) & 1U) != 0; };
  for (std::size_t i = 0; i < 6; ++i) {
    if (held(t.face[i])) continue;
    bool slide = false;
    for (const moves::Pair& p : t.perpendicular[i]) slide = slide || (held(p.n) && held(p.edge));
    if (slide) f(i, -1);
  }
  for (std::size_t i = 0; i < 6; ++i) {
    if (held(t.face[i])) continue;
    for (std::size_t j = 0; j < 4; ++j) {
      const moves::Pair& p = t.perpendicular[i][j];
      if (held(p.n) && !held(p.edge)) f(i, static_cast<int>(j));
    }
  }
}

// Calls f(to, kind) for every legal move of a module at `from`, where `occupied(c)` says whether c holds
// another module (the caller makes the mover itself read as empty). Targets are distinct. Order: the slides by
// kUnit's d, then the convex transitions by d, then n.
template <class Occupied, class F>
void for_each_move(Cell from, const Occupied& occupied, F&& f) {
  const moves::Table& t = moves::kTable;
  for_each_move_of_mask(occupied_mask(from, occupied), [&](std::size_t i, int j) {
    if (j < 0) {
      f(from + kUnit[i], MoveKind::slide);
    } else {
      f(from + t.perpendicular[i][static_cast<std::size_t>(j)].step, MoveKind::convex);
    }
  });
}

// True when the occupied face neighbours of v are joined by occupied cells of the 3x3x3 block around v, v
// itself excluded: then the others stay connected when the module on v leaves (every component of the rest holds
// a neighbour of v). A sufficient condition, not a necessary one; `occupied(c)` as for for_each_move.
template <class Occupied>
bool neighbours_joined_locally(Cell v, const Occupied& occupied) {
  std::array<char, 27> held{};
  std::array<char, 27> seen{};
  const auto index_of = [](Cell o) { return static_cast<std::size_t>((o.z + 1) * 9 + (o.y + 1) * 3 + o.x + 1); };
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const Cell o{dx, dy, dz};
        held[index_of(o)] = (dx != 0 || dy != 0 || dz != 0) && occupied(v + o) ? 1 : 0;
      }
  std::array<std::size_t, 27> stack{};
  std::size_t top = 0;
  std::size_t neighbours = 0;
  for (const Cell d : kUnit) {
    if (held[index_of(d)] == 0) continue;
    if (neighbours++ == 0) {
      stack[top++] = index_of(d);
      seen[index_of(d)] = 1;
    }
  }
  if (neighbours <= 1) return true;
  while (top > 0) {
    const std::size_t i = stack[--top];
    const Cell c{static_cast<int>(i % 3) - 1, static_cast<int>(i / 3 % 3) - 1, static_cast<int>(i / 9) - 1};
    for (const Cell d : kUnit) {
      const Cell o = c + d;
      if (o.x < -1 || o.x > 1 || o.y < -1 || o.y > 1 || o.z < -1 || o.z > 1) continue;
      const std::size_t j = index_of(o);
      if (held[j] == 0 || seen[j] != 0) continue;
      seen[j] = 1;
      stack[top++] = j;
    }
  }
  for (const Cell d : kUnit) {
    if (held[index_of(d)] != 0 && seen[index_of(d)] == 0) return false;
  }
  return true;
}

// Articulation points of a connected module graph with face adjacency (iterative Hopcroft–Tarjan from module 0):
// n modules, neighbour(v, k) the index of the module behind face kUnit[k] of module v, or -1. Shared by the
// greedy (a dense grid lookup) and OMPL's state space (a sorted cell list).
template <class Neighbour>
std::vector<char> articulation_points(std::size_t n, const Neighbour& neighbour) {
  std::vector<char> ap(n, 0);
  if (n < 3) return ap;
  std::vector<int> disc(n, -1), low(n, 0);
  struct Frame {
    std::size_t v;
    std::int64_t parent;
    std::size_t dir;
    int children;
  };
  int timer = 0;
  std::vector<Frame> stack{{0, -1, 0, 0}};
  disc[0] = low[0] = timer++;
  while (!stack.empty()) {
    Frame& f = stack.back();
    if (f.dir < kUnit.size()) {
      const std::int64_t w = neighbour(f.v, f.dir++);
      if (w < 0 || w == f.parent) continue;
      const auto wi = static_cast<std::size_t>(w);
      if (disc[wi] < 0) {
        disc[wi] = low[wi] = timer++;
        ++f.children;
        stack.push_back({wi, static_cast<std::int64_t>(f.v), 0, 0});
      } else {
        low[f.v] = std::min(low[f.v], disc[wi]);
      }
      continue;
    }
    const Frame done = f;
    stack.pop_back();
    if (stack.empty()) {
      if (done.children > 1) ap[done.v] = 1;
    } else {
      Frame& p = stack.back();
      low[p.v] = std::min(low[p.v], low[done.v]);
      if (p.parent >= 0 && low[done.v] >= disc[p.v]) ap[p.v] = 1;
    }
  }
  return ap;
}

}  // namespace mrs::planning::detail
