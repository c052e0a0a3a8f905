// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// Start/goal pairs that are hard for reconfiguration planners (planning/README.md, "Hard shapes"), for tests and
/// benchmarks: shapes that share little, need a whole shape turned, hollow shapes, cycles into trees, mirrored
/// combs, permuted functional modules, and random labelled polycubes. Deterministic.

#include <cstdint>
#include <string>
#include <vector>

#include "mrs/graph/configuration.hpp"

namespace mrs::graph {

/// A named pair of configurations with the same module count, both face-connected.
struct HardPair {
  std::string name;
  Configuration start;
  Configuration goal;
};

/// The hard pairs: a 50-module line into the same line turned 90° about one end; a 5×5×5 block into a
/// 125-module line; a hollow 5×5×5 shell into a 7×7×2 slab; a 36-module ring into a tree; a comb into its mirror;
/// a 3×3×3 block whose eight labelled corner modules are permuted; random 100-module polycubes with 5, 10 and 20 %
/// functional modules (half 'wheel', half 'sense'). O(total modules).
[[nodiscard]] std::vector<HardPair> hard_pairs();

/// The configuration with `each` modules given 'wheel' and `each` others 'sense' (chosen by the seed), the other
/// modules' functions cleared; links are face adjacency. Precondition 2·each <= modules.
[[nodiscard]] Configuration with_functions(const Configuration& c, std::size_t each, std::uint64_t seed);

}  // namespace mrs::graph
