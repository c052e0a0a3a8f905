// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/cell_index.hpp  (private to embedding/)
// Super modules by cell for the lattice stages (placement, stretch): a dense grid over the design's bounding box
// when it is small enough, else the design's own hash map. The stages look up cells millions of times on a failing
// search (stretch on wall 30 into wall 100: 22 % of the whole process's instructions went to the hash map).
#pragma once

#include <cstdint>
#include <limits>
#include <vector>

#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/design.hpp"

namespace mrs::embedding::detail {

inline constexpr std::int64_t kMaxGridCells = 1 << 22;  // 4 M entries (16 MB) before falling back to the hash map
inline constexpr std::uint32_t kNoCell = std::numeric_limits<std::uint32_t>::max();

struct Box {
  graph::Cell low;
  graph::Cell high;
  [[nodiscard]] bool contains(graph::Cell c) const {
    return c.x >= low.x && c.x <= high.x && c.y >= low.y && c.y <= high.y && c.z >= low.z && c.z <= high.z;
  }
};

/// The bounding box of a design with cells.
inline Box box_of(const graph::Design& d) {
  const auto b = graph::bounding_box(d);
  return Box{b->low, b->high};
}

/// Super modules by cell: a dense grid over the bounding box when it is small enough, else the hash map.
class CellIndex {
 public:
  explicit CellIndex(const graph::Design& super) : super_(super), box_(box_of(super)) {
    const std::int64_t sx = box_.high.x - box_.low.x + 1;
    const std::int64_t sy = box_.high.y - box_.low.y + 1;
    const std::int64_t sz = box_.high.z - box_.low.z + 1;
    if (sx * sy * sz <= kMaxGridCells) {
      sx_ = sx;
      sy_ = sy;
      grid_.assign(static_cast<std::size_t>(sx * sy * sz), kNoCell);
      for (const graph::ModuleId m : super.ids()) grid_[offset(*super.module(m).cell)] = m.value;
    }
  }
  [[nodiscard]] const Box& box() const { return box_; }
  /// The module on `c`, or kNoCell.
  [[nodiscard]] std::uint32_t at(graph::Cell c) const {
    if (!box_.contains(c)) return kNoCell;
    if (!grid_.empty()) return grid_[offset(c)];
    const auto m = super_.module_at(c);
    return m ? m->value : kNoCell;
  }

 private:
  [[nodiscard]] std::size_t offset(graph::Cell c) const {
    return static_cast<std::size_t>((static_cast<std::int64_t>(c.z - box_.low.z) * sy_ + (c.y - box_.low.y)) * sx_ +
                                    (c.x - box_.low.x));
  }
  const graph::Design& super_;
  Box box_;
  std::int64_t sx_ = 0;
  std::int64_t sy_ = 0;
  std::vector<std::uint32_t> grid_;
};

}  // namespace mrs::embedding::detail
