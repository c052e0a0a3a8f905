// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The distinct function sets of a pair of designs, numbered in order of first appearance, so that
// compatibility becomes a small table (bottleneck.cpp, front.cpp).

#include <algorithm>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "mrs/graph/configuration.hpp"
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

// Which function `need` asks of more modules than `have` has, and by how many ("function 'wheel' is short by 3
// (the goal needs 3 modules with it, the start has 0)", `need_name` and `have_name` naming the two sides); empty
// when every count suffices. Counts only: a matching can still fail (assignment.cpp says which set then).
std::string function_shortage(const graph::Configuration& have, const graph::Configuration& need,
                              std::string_view have_name, std::string_view need_name);

}  // namespace mrs::planning::detail
