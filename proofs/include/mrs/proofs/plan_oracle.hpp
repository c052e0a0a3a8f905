// SPDX-License-Identifier: BSD-3-Clause
#pragma once
/// \file
/// A brute-force oracle for plans on tiny instances: the least number of moves from one unlabelled configuration
/// to another, by breadth-first search over configurations with its own move generator written from
/// docs/design/moves.md's definitions (slides along a neighbour's face, convex moves around a corner, the rest
/// connected), sharing nothing with planning/. For tests and oracle campaigns (a few modules: the state space grows
/// fast).
#include <cstddef>
#include <optional>
#include <vector>

#include "mrs/graph/cell.hpp"

namespace mrs::proofs {

/// The optimal number of moves from `start` to `goal` (cell sets of equal size, each connected), or nullopt when
/// more than `state_limit` configurations were stored before the goal was reached (or it is unreachable).
/// O(states · n² · 36) time, O(states · n) memory.
[[nodiscard]] std::optional<std::size_t> optimal_moves(std::vector<graph::Cell> start, std::vector<graph::Cell> goal,
                                                       std::size_t state_limit);

}  // namespace mrs::proofs
