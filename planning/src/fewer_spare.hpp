// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Goals with fewer modules: the full goal of one placement, the target's cells plus where the spare modules end
// (the spare-cell rules of fewer.cpp's opening comment).

#include <vector>

#include "mrs/graph/configuration.hpp"
#include "mrs/graph/rotation.hpp"

namespace mrs::planning::detail {

// How the full goal's spare cells are chosen: `peel` gives up the leaving modules' cells, then the cells farthest
// from T; `grow` gives up every leaving cell that can go and keeps cells beside the displaced modules;
// `peel_near` is `peel` whose extra cells are given up nearest to the leaving modules' cells that had to stay
// (cuts), so that what fills those cells comes from close by. plan_fewer scores all three.
enum class SpareRule { peel, grow, peel_near };

// T (the target placed) plus n_p − n_b spare cells, connected; `holder` is the robot module that plays each target
// module. Target modules keep their ids 0..n_b−1 and functions; the spare modules follow, plain.
graph::Configuration full_goal_of(const graph::Configuration& robot, const graph::Configuration& target,
                                  const graph::Pose& placement, const std::vector<graph::ModuleId>& holder,
                                  SpareRule rule);

}  // namespace mrs::planning::detail
