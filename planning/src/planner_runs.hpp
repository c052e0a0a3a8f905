// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// planning/src/planner_runs.hpp (private to planning/): what plan_placed() hands a planner, and the dispatch from
// Planner to its runner, both derived from the rows of MRS_PLANNING_PLANNERS (plan.hpp). A planner's runner lives
// in the planner's own file (astar.cpp, complete.cpp, ompl_planner.cpp; the greedy's and auto's in planner_runs.cpp
// beside the greedy's portfolio driver). OMPL-free, like every header of planning/.
#include <array>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "search.hpp"

namespace mrs::planning::detail {

// One run of one planner on one placement of the goal: the cells, their colours, the caller's parameters and
// what the planner may report besides its moves.
struct PlannerRun {
  const std::vector<graph::Cell>& start;
  const std::vector<graph::Cell>& goal;
  const Colours& colours;
  const PlanParams& params;
  const StopFn& stop;
  const Prices* priced = nullptr;           // the optimal assignment's prices for priced greedy rounds, or null
  std::vector<PlanAttempt>* log = nullptr;  // every attempt is recorded here (may be null)
  Planner used;                             // the planner that answered (auto: the one it chose); preset to asked
  std::string note;                         // how the planner was routed (auto's fall-back), before its outcome's note
  std::size_t bound = 0;                    // the plan's lower bound (the min-cost assignment), 0 when unknown

  // Runs `search` as the attempt named `by`: its outcome says so and the attempt is recorded in `log`.
  template <class Search>
  SearchOutcome timed(const std::string& by, const Search& search) {
    const auto since = Clock::now();
    SearchOutcome outcome = search();
    outcome.by = by;
    record_attempt(log, outcome.by, outcome, since);
    return outcome;
  }
};

// One runner per row of MRS_PLANNING_PLANNERS, e.g. SearchOutcome run_astar(PlannerRun&).
#define MRS_PLANNING_PLANNER_RUNNER(value, name, help, runner) SearchOutcome runner(PlannerRun& run);
MRS_PLANNING_PLANNERS(MRS_PLANNING_PLANNER_RUNNER)
#undef MRS_PLANNING_PLANNER_RUNNER

using PlannerFn = SearchOutcome (*)(PlannerRun&);

// The runners in the order of the rows, hence of the enum: kPlannerRunners[planner] runs `planner`.
inline constexpr std::array kPlannerRunners = {
#define MRS_PLANNING_PLANNER_DISPATCH(value, name, help, runner) PlannerFn{&runner},
    MRS_PLANNING_PLANNERS(MRS_PLANNING_PLANNER_DISPATCH)
#undef MRS_PLANNING_PLANNER_DISPATCH
};
static_assert(kPlannerRunners.size() == kPlanners.size(), "one runner per planner row");

// Runs run.used (preset to params.planner) through its row's runner.
inline SearchOutcome run_planner(PlannerRun& run) { return kPlannerRunners[static_cast<std::size_t>(run.used)](run); }

}  // namespace mrs::planning::detail
