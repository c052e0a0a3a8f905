// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A bridge from a start that does not touch its goal (planning/README.md, "Portfolio"): when no empty goal cell
// lies next to the start (a goal as given beside the robot, not on it), the greedy has no first move. The
// bridge is a shortest chain of empty cells from beside the start to beside the nearest goal cell; modules that
// are not articulation points fill it one at a time, tip last, those farthest from the goal first (the robot
// flows towards its goal), each along a legal route over the others (reshaper.hpp). The greedy then plans the
// bridged robot into the goal as usual: the bridge's modules are off the goal and move on like the others.

#include <optional>
#include <vector>

#include "search.hpp"

namespace mrs::planning::detail {

// The moves that build the bridge, or nothing: the start already touches an empty goal cell (or overlaps the
// goal), the chain would need more than half the modules, or some cell of it found no module with a route.
std::optional<std::vector<CellMove>> bridge_towards(const std::vector<graph::Cell>& start,
                                                    const std::vector<graph::Cell>& goal);

}  // namespace mrs::planning::detail
