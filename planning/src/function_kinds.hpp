// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The distinct function sets of a pair of designs, numbered in order of first appearance, so that
// compatibility becomes a small table (bottleneck.cpp, front.cpp).

#include <algorithm>
#include <cstddef>
#include <vector>

#include "mrs/graph/module.hpp"

namespace mrs::planning::detail {

struct FunctionKinds {
  std::vector<graph::FunctionSet> sets;  // kind k's function set
  // The kind of `f`, numbered on first sight.
  std::size_t of(const graph::FunctionSet& f) {
    const auto it = std::find(sets.begin(), sets.end(), f);
    if (it != sets.end()) return static_cast<std::size_t>(it - sets.begin());
    sets.push_back(f);
    return sets.size() - 1;
  }
  [[nodiscard]] std::size_t size() const { return sets.size(); }
};

}  // namespace mrs::planning::detail
