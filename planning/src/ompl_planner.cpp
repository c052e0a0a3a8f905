// SPDX-License-Identifier: BSD-3-Clause
// OMPL's own planners on lattice module moves (docs/design/planning.md): our planners behind ob::Planner, the
// factory of every row of kOmplPlanners, the search and the benchmark here; the control space in ompl_control.cpp,
// the move model in ompl_lattice.cpp, the problem and its ranked moves in ompl_problem.*, the geometric surface
// planner in ompl_surface.cpp. OMPL types stay in these files.
//
// The problem is an oc::SimpleSetup:
// - state space: labelled configurations (where each start module is), distance per colour the minimum-cost
//   matching of the two states' modules under move_distance (so the distance to a goal state is the goal distance);
// - control space: an oc::DiscreteControlSpace of 18·n values; value r names the r-th legal (module, offset) move
//   of the state it is applied in, the moves ranked by rank_moves (shortest surface routes of modules off the goal
//   first); applied for 1 to kMaxControlDuration steps, each step ranked anew;
// - propagator: applies a control only when it names a legal move (docs/design/moves.md: target empty,
//   sliding-cube support or pivot, not an articulation point, hence connected after); otherwise the result is
//   marked invalid, so that propagateWhileValid stops and no planner ever stores it;
// - control sampler: state-aware, draws among the legal moves only (70 % of the time among those that follow a
//   shortest surface route); state-free (SST's), mostly the top ranks;
// - goal: an ob::GoalSampleableRegion whose distance is the labelled lower bound (per colour, the minimum-cost
//   assignment under move_distance), zero exactly on the goal; its sample is the goal under the initial
//   assignment;
// - projection (KPIECE1, EST, PDST): (labelled lower bound to the goal, modules off a goal cell of their colour).
// OMPL's control-based planners (oc::RRT, oc::KPIECE1, oc::EST, oc::SST, oc::PDST) plan on it as they are. OMPL's
// geometric planners (og::RRTConnect, og::PRM) route one module at a time over the surface of the others (a state
// space of surface cells, motion validator = one legal move) inside a sequence planner. Our A* and greedy run
// behind the same ob::Planner API, so that ompl::tools::Benchmark compares them all on one setup.
#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <unordered_map>
#include <mutex>
#include <sstream>

#include <ompl/base/Goal.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/DiscreteControlSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "lattice.hpp"
#include "planner_runs.hpp"
#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/planning/ompl_benchmark.hpp"
#include "ompl_lattice.hpp"
#include "search.hpp"
#include "ompl_control.hpp"
#include "ompl_problem.hpp"

namespace mrs::planning::detail {

namespace {

// ---------------------------------------------------------------------------------------------------------------
// Our searches behind OMPL's Planner API (the problem's labels come with the planner).

class LatticePlanner : public LabelledPlanner {
 public:
  enum class Kind { astar, greedy };
  LatticePlanner(const oc::SpaceInformationPtr& si, Kind kind, const PlannerSettings& settings,
                 std::shared_ptr<const Problem> problem)
      : LabelledPlanner(si, kind == Kind::astar ? "LatticeAStar" : "LatticeGreedy", std::move(problem)),
        kind_(kind),
        seed_(settings.seed),
        node_limit_(settings.astar_node_limit) {}
  [[nodiscard]] std::uint64_t expanded() const { return expanded_; }
  static constexpr double kWeight = 2.0;

 protected:
  ob::PlannerStatus plan_moves(const ob::State* start, const ob::PlannerTerminationCondition& ptc,
                               std::vector<std::pair<std::size_t, Cell>>& labelled) override {
    const Problem& pb = problem();
    MRS_ASSERT(cells_of(start) == pb.start, "planner labels for another start");
    const StopFn stop = [&ptc] { return static_cast<bool>(ptc); };
    const SearchOutcome out = kind_ == Kind::astar
                                  ? astar_search(pb.start, pb.goal, pb.colours, kWeight, node_limit_, stop)
                                  : greedy_with_restarts(pb.start, pb.goal, pb.colours, seed_, stop,
                                                         pb.prices.empty() ? nullptr : &pb.prices);
    expanded_ = out.expanded;
    if (!out.moves) return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
    std::vector<Cell> cells = pb.start;
    for (const CellMove& m : *out.moves) {
      const auto i = static_cast<std::size_t>(std::find(cells.begin(), cells.end(), m.from) - cells.begin());
      MRS_ASSERT(i < cells.size(), "a planner moved a module from an empty cell");
      cells[i] = m.to;
      labelled.emplace_back(i, m.to);
    }
    return ob::PlannerStatus::EXACT_SOLUTION;
  }

 private:
  Kind kind_;
  std::uint64_t seed_;
  std::size_t node_limit_;
  std::uint64_t expanded_ = 0;
};

// One of OMPL's control planners with its goal bias (the share of samples drawn from the goal region).
template <class OmplPlanner>
ob::PlannerPtr with_goal_bias(const oc::SpaceInformationPtr& si, double bias) {
  auto p = std::make_shared<OmplPlanner>(si);
  p->setGoalBias(bias);
  return p;
}

ob::PlannerPtr make_planner(OmplPlanner planner, const ControlSetup& setup, const PlannerSettings& settings) {
  const oc::SpaceInformationPtr& si = setup.ss->getSpaceInformation();
  switch (planner) {
    case OmplPlanner::lattice_astar:
      return std::make_shared<LatticePlanner>(si, LatticePlanner::Kind::astar, settings, setup.problem);
    case OmplPlanner::lattice_greedy:
      return std::make_shared<LatticePlanner>(si, LatticePlanner::Kind::greedy, settings, setup.problem);
    case OmplPlanner::rrt:
      return with_goal_bias<oc::RRT>(si, 0.2);
    case OmplPlanner::kpiece1:
      return with_goal_bias<oc::KPIECE1>(si, 0.3);
    case OmplPlanner::est:
      return with_goal_bias<oc::EST>(si, 0.2);
    case OmplPlanner::sst:
      return with_goal_bias<oc::SST>(si, 0.5);
    case OmplPlanner::pdst:
      return with_goal_bias<oc::PDST>(si, 0.2);
    case OmplPlanner::rrt_connect:
      return make_surface_planner(si, true, setup.problem);
    case OmplPlanner::prm:
      return make_surface_planner(si, false, setup.problem);
    case OmplPlanner::automatic:
      break;  // resolved by run_ompl before any OMPL object is made
  }
  throw InputError("plan", "ompl_planner", "'auto' names no OMPL planner here: LatticeAStar or LatticeGreedy");
}

}  // namespace

SearchOutcome ompl_search(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                          OmplPlanner planner_kind, const mrs::Deadline& deadline, const PlannerSettings& settings,
                          const Prices* prices) {
  const std::string planner_name = to_string(planner_kind);
  // Before any OMPL object exists, so that every RNG of this run descends from the seed.
  seed_ompl(settings.seed);
  SearchOutcome out;
  const ControlSetup setup = make_control_setup(start, goal, colours, prices);
  const ob::PlannerPtr planner = make_planner(planner_kind, setup, settings);
  setup.ss->setPlanner(planner);
  setup.ranks->rank_until(deadline);
  const ob::PlannerStatus status =
      setup.ss->solve(ob::PlannerTerminationCondition([&deadline] { return deadline.expired(); }));
  setup.ranks->rank_until(mrs::Deadline{});
  out.expanded = setup.propagations();
  if (const auto* ours = dynamic_cast<const LatticePlanner*>(planner.get())) out.expanded = ours->expanded();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !setup.ss->haveExactSolutionPath()) {
    out.note = "ompl " + planner_name + ": " + status.asString();
    return out;
  }
  out.moves =
      moves_of(setup.ss->getSolutionPath(), setup.ss->getSpaceInformation()->getPropagationStepSize(), *setup.ranks);
  out.note = out.moves ? "ompl " + planner_name : "ompl " + planner_name + ": the solution replays an illegal control";
  return out;
}

// The row `ompl` of MRS_PLANNING_PLANNERS (planner_runs.hpp): params.ompl_planner through OMPL ("auto": ours,
// LatticeAStar on small instances, else LatticeGreedy), under params.deadline.
SearchOutcome run_ompl(PlannerRun& run) {
  OmplPlanner planner = run.params.ompl_planner;
  if (planner == OmplPlanner::automatic) {
    planner =
        run.start.size() <= run.params.astar_max_modules ? OmplPlanner::lattice_astar : OmplPlanner::lattice_greedy;
  }
  return run.timed("ompl " + to_string(planner), [&] {
    return ompl_search(run.start, run.goal, run.colours, planner, run.params.deadline,
                       {run.params.seed, run.params.astar_node_limit}, run.priced);
  });
}

}  // namespace mrs::planning::detail

namespace mrs::planning {

namespace {

// The plan of labelled cell moves, its assignment read off the final cells, checked against the (placed) goal.
Plan checked_plan(const graph::Configuration& start, const graph::Configuration& goal,
                  const std::vector<detail::CellMove>& cell_moves) {
  Plan p;
  std::vector<graph::Cell> where = start.cells();
  for (const detail::CellMove& m : cell_moves) {
    const auto i = static_cast<std::size_t>(std::find(where.begin(), where.end(), m.from) - where.begin());
    if (i >= where.size()) return Plan{};
    where[i] = m.to;
    p.moves.push_back({graph::ModuleId{static_cast<std::uint32_t>(i)}, m.from, m.to, m.kind});
  }
  p.actions.assign(start.module_count(), 0);
  for (const Move& m : p.moves) ++p.actions[m.module.index()];
  for (const graph::Cell g : goal.cells()) {
    const auto i = static_cast<std::size_t>(std::find(where.begin(), where.end(), g) - where.begin());
    p.assignment.push_back(graph::ModuleId{static_cast<std::uint32_t>(i)});
  }
  p.verified = !verify_labelled(start, goal, p).has_value();
  return p;
}

}  // namespace

std::string run_ompl_benchmark(const graph::Configuration& start, const graph::Configuration& goal,
                               const OmplBenchmarkParams& params) {
  detail::seed_ompl(params.seed);
  detail::Prices prices;
  const AssignmentResult assignment =
      detail::min_cost_assignment_until(start, goal, kExactAssignmentLimit, {}, &prices);
  if (assignment.shortage) throw InputError("ompl benchmark", "goal", *assignment.shortage);
  const detail::Colours colours = detail::colours_of(goal, assignment.goal_of);
  const detail::ControlSetup setup = detail::make_control_setup(start.cells(), goal.cells(), colours, &prices);
  ompl::tools::Benchmark bench(*setup.ss, params.experiment);
  for (const OmplPlanner planner : params.planners)
    bench.addPlanner(detail::make_planner(planner, setup, {params.seed, params.astar_node_limit}));
  // Our counters in the log, read back by read_ompl_benchmark_log: the solution's moves, whether the independent
  // plan checker (labelled, with the function check) accepted it, and the instance's lower bound.
  const std::size_t bound = assignment.lower_bound;
  bench.setPostRunEvent(
      [&setup, &start, &goal, bound](const ob::PlannerPtr&, ompl::tools::Benchmark::RunProperties& run) {
        run["bound INTEGER"] = std::to_string(bound);
        run["moves INTEGER"] = "";
        run["checked BOOLEAN"] = "0";
        if (!setup.ss->haveExactSolutionPath()) return;
        const auto moves = detail::moves_of(setup.ss->getSolutionPath(),
                                            setup.ss->getSpaceInformation()->getPropagationStepSize(), *setup.ranks);
        if (!moves) return;
        const Plan p = checked_plan(start, goal, *moves);
        run["moves INTEGER"] = std::to_string(p.moves.size());
        run["checked BOOLEAN"] = p.verified ? "1" : "0";
      });
  ompl::tools::Benchmark::Request request(params.max_seconds, params.max_memory_mb, params.runs);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = false;  // lattice paths have no shortcuts: a simplifier would interpolate between states
  bench.benchmark(request);
  std::ostringstream log;
  bench.saveResultsToStream(log);
  return log.str();
}

}  // namespace mrs::planning
