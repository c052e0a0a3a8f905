// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The configuration while parallel steps are built (schedule.cpp, front.cpp): who holds each cell, which modules
// move in the step being built, and the connectivity tests that keep the modules that stay connected.
#include <algorithm>
#include <array>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <limits>
#include <optional>
#include <unordered_map>
#include <vector>

#include "mrs/graph/cell.hpp"

namespace mrs::planning::detail {

using graph::Cell;

inline constexpr std::array<Cell, 6> kUnitSteps{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

// Which module holds a cell: a dense box around every cell of the plan (one cell of margin) when it is of modest
// volume, a hash map otherwise.
class Holders {
 public:
  static constexpr std::uint32_t kEmpty = std::numeric_limits<std::uint32_t>::max();
  Holders(Cell low, Cell high) {
    const auto span = [](int a, int b) { return static_cast<std::int64_t>(b) - a + 1; };
    const std::int64_t volume = span(low.x, high.x) * span(low.y, high.y) * span(low.z, high.z);
    if (volume <= (std::int64_t{1} << 24)) {
      low_ = low;
      sx_ = span(low.x, high.x);
      sy_ = span(low.y, high.y);
      sz_ = span(low.z, high.z);
      dense_.assign(static_cast<std::size_t>(volume), kEmpty);
    }
  }
  [[nodiscard]] std::uint32_t get(Cell c) const {
    if (!dense_.empty()) {
      const std::int64_t i = index(c);
      return i < 0 ? kEmpty : dense_[static_cast<std::size_t>(i)];
    }
    const auto it = sparse_.find(c);
    return it == sparse_.end() ? kEmpty : it->second;
  }
  void set(Cell c, std::uint32_t module) {
    if (!dense_.empty()) {
      dense_[static_cast<std::size_t>(index(c))] = module;
    } else if (module == kEmpty) {
      sparse_.erase(c);
    } else {
      sparse_[c] = module;
    }
  }

 private:
  [[nodiscard]] std::int64_t index(Cell c) const {
    const std::int64_t x = static_cast<std::int64_t>(c.x) - low_.x;
    const std::int64_t y = static_cast<std::int64_t>(c.y) - low_.y;
    const std::int64_t z = static_cast<std::int64_t>(c.z) - low_.z;
    if (x < 0 || y < 0 || z < 0 || x >= sx_ || y >= sy_ || z >= sz_) return -1;
    return (z * sy_ + y) * sx_ + x;
  }
  Cell low_;
  std::int64_t sx_ = 0, sy_ = 0, sz_ = 0;
  std::vector<std::uint32_t> dense_;
  std::unordered_map<Cell, std::uint32_t, graph::CellHash> sparse_;
};

struct Lattice {
  explicit Lattice(Holders h) : at(std::move(h)) {}
  Holders at;
  std::vector<char> moving;
  std::vector<std::uint32_t> seen;  // breadth-first search marks, by generation
  std::uint32_t generation = 0;

  [[nodiscard]] bool is_static(Cell c) const {
    const std::uint32_t m = at.get(c);
    return m != Holders::kEmpty && !moving[m];
  }

  // Whether the static face neighbours of v are joined by static paths inside the 3×3×3 block around v, not
  // through v: if so (and the static set is connected), the static set without v is connected.
  [[nodiscard]] bool joined_locally(Cell v) const {
    std::array<char, 27> held{};
    std::array<char, 27> mark{};
    const auto index_of = [](Cell o) { return (o.z + 1) * 9 + (o.y + 1) * 3 + o.x + 1; };
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell o{dx, dy, dz};
          const int i = index_of(o);
          held[static_cast<std::size_t>(i)] = i != 13 && is_static(v + o) ? 1 : 0;
        }
    int first = -1;
    for (const Cell d : kUnitSteps) {
      if (held[static_cast<std::size_t>(index_of(d))] && first < 0) first = index_of(d);
    }
    if (first < 0) return false;
    std::array<int, 27> stack{};
    std::size_t top = 0;
    stack[top++] = first;
    mark[static_cast<std::size_t>(first)] = 1;
    while (top > 0) {
      const int i = stack[--top];
      const Cell c{i % 3 - 1, i / 3 % 3 - 1, i / 9 - 1};
      for (const Cell d : kUnitSteps) {
        const Cell o = c + d;
        if (std::abs(o.x) > 1 || std::abs(o.y) > 1 || std::abs(o.z) > 1) continue;
        const auto j = static_cast<std::size_t>(index_of(o));
        if (!held[j] || mark[j]) continue;
        mark[j] = 1;
        stack[top++] = static_cast<int>(j);
      }
    }
    for (const Cell d : kUnitSteps) {
      const auto j = static_cast<std::size_t>(index_of(d));
      if (held[j] && !mark[j]) return false;
    }
    return true;
  }

  // Biconnected blocks of the static modules (connected on entry; `cells` holds each module's cell): block_of[m]
  // is the block of static module m when it is not an articulation point, -1 otherwise (and for moving modules).
  // Removing at most one such module from each block keeps the static set connected: every block stays connected
  // and keeps its articulation points, so the block-cut tree stays whole. Iterative Tarjan, O(n).
  void blocks(const std::vector<Cell>& cells, std::vector<std::int32_t>& block_of) {
    const std::size_t n = cells.size();
    block_of.assign(n, -1);
    std::vector<std::uint32_t> disc(n, 0), low(n, 0);
    std::vector<char> cut(n, 0);
    std::uint32_t time = 0;
    std::int32_t next_block = 0;
    std::size_t root = n;
    for (std::size_t m = 0; m < n && root == n; ++m) {
      if (!moving[m]) root = m;
    }
    if (root == n) return;
    struct Frame {
      std::uint32_t module;
      std::uint32_t parent;
      std::uint8_t next;  // next direction to try
    };
    std::vector<Frame> stack{{static_cast<std::uint32_t>(root), Holders::kEmpty, 0}};
    std::vector<std::uint32_t> members;  // vertices not yet assigned to a block, in discovery order
    disc[root] = low[root] = ++time;
    members.push_back(static_cast<std::uint32_t>(root));
    std::size_t root_children = 0;
    while (!stack.empty()) {
      Frame& f = stack.back();
      if (f.next < 6) {
        const std::uint32_t w = at.get(cells[f.module] + kUnitSteps[f.next++]);
        if (w == Holders::kEmpty || moving[w] || w == f.parent) continue;
        if (disc[w] == 0) {
          disc[w] = low[w] = ++time;
          members.push_back(w);
          stack.push_back({w, f.module, 0});
        } else {
          low[f.module] = std::min(low[f.module], disc[w]);
        }
        continue;
      }
      const std::uint32_t child = f.module;
      const std::uint32_t parent = f.parent;
      stack.pop_back();
      if (parent == Holders::kEmpty) break;
      low[parent] = std::min(low[parent], low[child]);
      if (low[child] >= disc[parent]) {
        // parent closes a block: the members from child onwards, plus parent.
        const std::int32_t b = next_block++;
        while (true) {
          const std::uint32_t x = members.back();
          members.pop_back();
          block_of[x] = b;
          if (x == child) break;
        }
        if (parent == root) {
          ++root_children;
          if (block_of[parent] < 0) block_of[parent] = b;
        } else {
          cut[parent] = 1;
        }
      }
    }
    if (root_children >= 2) cut[root] = 1;
    for (std::size_t m = 0; m < n; ++m) {
      if (cut[m] || moving[m]) block_of[m] = -1;
    }
  }

  // Whether the static set without v is connected, given that it is connected with v: exactly when v's static
  // face neighbours are joined without v (every component of the rest holds one of them). A breadth-first search
  // from one neighbour that stops as soon as it has met the others; a full search only when it fails.
  bool static_connected_without(Cell v) {
    std::array<std::uint32_t, 6> wanted{};
    std::size_t wanted_count = 0;
    for (const Cell d : kUnitSteps) {
      const std::uint32_t m = at.get(v + d);
      if (m != Holders::kEmpty && !moving[m]) wanted[wanted_count++] = m;
    }
    if (wanted_count == 0) return false;
    if (wanted_count == 1) return true;
    ++generation;
    std::deque<Cell> queue;
    for (const Cell d : kUnitSteps) {
      if (at.get(v + d) == wanted[0]) queue.push_back(v + d);
    }
    seen[wanted[0]] = generation;
    std::size_t met = 1;
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      for (const Cell d : kUnitSteps) {
        const Cell o = c + d;
        if (o == v) continue;
        const std::uint32_t m = at.get(o);
        if (m == Holders::kEmpty || moving[m] || seen[m] == generation) continue;
        seen[m] = generation;
        for (std::size_t k = 1; k < wanted_count; ++k) met += wanted[k] == m ? 1 : 0;
        if (met == wanted_count) return true;
        queue.push_back(o);
      }
    }
    return false;
  }
};

}  // namespace mrs::planning::detail
