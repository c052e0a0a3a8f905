// SPDX-License-Identifier: BSD-3-Clause
// The runners of the greedy and of auto (rows of MRS_PLANNING_PLANNERS, plan.hpp): the greedy with its restarts
// (portfolio.cpp), and auto's choice between A* on small instances and the greedy.
#include "planner_runs.hpp"

namespace mrs::planning::detail {

SearchOutcome run_greedy(PlannerRun& run) {
  run.used = Planner::greedy;
  return greedy_with_restarts(run.start, run.goal, run.colours, run.params.seed, run.stop, run.priced, run.log,
                              run.params.placement == Placement::as_given, run.bound);
}

// A* when the instance is small (params.astar_max_modules), the greedy when it is not or when A* gave up.
SearchOutcome run_automatic(PlannerRun& run) {
  if (run.start.size() <= run.params.astar_max_modules) {
    SearchOutcome outcome = run_astar(run);
    if (outcome.moves) return outcome;
    run.note += (run.note.empty() ? "" : "; ") + outcome.note + ", greedy used instead";
  }
  return run_greedy(run);
}

}  // namespace mrs::planning::detail
