// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The control space of OMPL's planners on lattice module moves (ompl_control.cpp): what the planners' file
// (ompl_planner.cpp) builds its planners and benchmark on. OMPL types stay in planning/src.
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <vector>

#include <ompl/base/State.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleSetup.h>

#include "ompl_problem.hpp"
#include "search.hpp"

namespace mrs::planning::detail {

// A state's cells, by start module.
const std::vector<Cell>& cells_of(const ob::State* s);
std::vector<Cell>& cells_of(ob::State* s);

// The labelled problem on OMPL's control space: its setup (state space, controls, propagator, goal), the rank
// cache its controls name moves by, and the propagator's count of applied controls.
struct ControlSetup {
  std::shared_ptr<const Problem> problem;
  std::shared_ptr<const RankCache> ranks;
  std::shared_ptr<oc::SimpleSetup> ss;
  std::function<std::uint64_t()> propagations;
};

// ompl::RNG's seed generator reseeded (OMPL's log quietened), before any OMPL object of a run is made.
void seed_ompl(std::uint64_t seed);

// The control setup of start -> goal; `prices` (may be null) reach LatticeGreedy's priced runs.
ControlSetup make_control_setup(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                                const Prices* prices);

// The labelled cell moves of a control path, replayed from its first state; nothing when a control is illegal.
std::optional<std::vector<CellMove>> moves_of(const oc::PathControl& path, double step, const RankCache& ranks);

}  // namespace mrs::planning::detail
