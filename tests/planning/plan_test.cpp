// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/planning/plan.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <chrono>
#include <deque>
#include <map>
#include <set>
#include <string>

#include "mrs/core/error.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/ompl_benchmark.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/plan_oracle.hpp"
#include "mrs/test_support/design_generators.hpp"

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
namespace planning = mrs::planning;

Configuration cells(const std::vector<Cell>& c) { return Configuration::from_cells("c", c); }

Configuration polycube(std::size_t n, std::uint64_t seed) {
  return Configuration::from_design(mrs::graph::random_polycube(n, seed));
}

// Not the gate again (plan() ran the labelled check_plan under the placement it chose, on steps it converted
// itself): the cells-only overload, on the goal exactly as the caller gave it, on steps converted here from the
// returned moves. Empty when the checker accepts.
std::string cells_only_problem(const Configuration& start, const Configuration& goal, const planning::PlanResult& r) {
  std::vector<mrs::proofs::PlanStep> steps;
  for (const auto& m : r.plan.moves) {
    steps.push_back(
        {m.module, m.from, m.to,
         m.kind == planning::MoveKind::slide ? mrs::proofs::StepKind::slide : mrs::proofs::StepKind::convex});
  }
  const auto check = mrs::proofs::check_plan(start, goal, steps, r.plan.actions);
  return check.ok ? std::string{} : check.reason;
}

// rapidcheck: a random polycube of n modules whose every growth step is a pick (test support), so that a failing
// property shrinks the shape rather than a seed.
Configuration shrinking_polycube(std::size_t n) {
  return Configuration::from_design(*mrs::test_support::gen_polycube_design(n));
}

// Checks a solved result (cells_only_problem), and the bound.
void expect_valid(const Configuration& start, const Configuration& goal, const planning::PlanResult& r) {
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_TRUE(r.plan.verified);
  EXPECT_EQ(cells_only_problem(start, goal, r), "");
  EXPECT_LE(r.plan.lower_bound, r.plan.moves.size());
}

// Plans start -> goal with the greedy planner and checks the result (expect_valid).
planning::PlanResult plan_greedy_and_check(const Configuration& start, const Configuration& goal) {
  planning::PlanParams p;
  p.planner = planning::Planner::greedy;
  planning::PlanResult r = planning::plan(start, goal, p);
  expect_valid(start, goal, r);
  return r;
}

// Oracle: proofs::optimal_moves, breadth-first search over unlabelled configurations with its own move generator
// written from the definitions of docs/design/moves.md (not planning/'s), returning the optimal number of moves.
std::optional<std::size_t> bfs_moves(std::vector<Cell> start, std::vector<Cell> goal, std::size_t limit) {
  return mrs::proofs::optimal_moves(std::move(start), std::move(goal), limit);
}

TEST(Planning, MoveDistanceCountsDiagonalStepsAsOneMove) {
  EXPECT_EQ(planning::move_distance({0, 0, 0}, {0, 0, 0}), 0);
  EXPECT_EQ(planning::move_distance({0, 0, 0}, {1, 1, 0}), 1);
  EXPECT_EQ(planning::move_distance({0, 0, 0}, {3, 0, 0}), 3);
  EXPECT_EQ(planning::move_distance({0, 0, 0}, {2, 2, 2}), 3);
}

TEST(Planning, MinCostAssignmentMatchesCommonCellsToThemselves) {
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  const auto goal = cells({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  const auto a = planning::min_cost_assignment(start, goal);
  EXPECT_TRUE(a.exact);
  EXPECT_EQ(a.cost, 1U);
  EXPECT_EQ(a.assigned_cell[0], (Cell{0, 0, 0}));
  EXPECT_EQ(a.assigned_cell[2], (Cell{1, 1, 0}));
}

// The approximation used above the exact limit: its assignment costs at least the optimum and its bound is at
// most the optimum (forced here with a limit of 0 on pairs the exact solver also handles).
TEST(Planning, ApproximateAssignmentBracketsTheExactOptimum) {
  for (const std::size_t n : {20U, 100U, 300U}) {
    const auto start = polycube(n, 5);
    const auto goal = planning::place_goal(start, polycube(n, 6), planning::Placement::overlap);
    const auto exact = planning::min_cost_assignment(start, goal);
    const auto approx = planning::min_cost_assignment(start, goal, 0);
    ASSERT_TRUE(exact.exact);
    EXPECT_FALSE(approx.exact);
    EXPECT_EQ(exact.lower_bound, exact.cost);
    EXPECT_GE(approx.cost, exact.cost) << "n " << n;
    EXPECT_LE(approx.lower_bound, exact.cost) << "n " << n;
    EXPECT_GT(approx.lower_bound, 0U);
  }
}

TEST(Planning, AStarFindsTheOneMovePlanOfAnL) {
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  planning::PlanParams p;
  p.planner = planning::Planner::astar;
  const auto r = planning::plan(start, goal, p);
  expect_valid(start, goal, r);
  EXPECT_EQ(r.plan.moves.size(), 1U);
  EXPECT_EQ(r.plan.actions[0], 1U);
}

// planning::verify and verify_labelled (public; plan() gates through the labelled one): both accept the plan as
// returned and both name the fault once one move is sent to a cell it cannot reach.
TEST(Planning, VerifyAndVerifyLabelledRejectAPlanWithATamperedMove) {
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  const auto r = planning::plan(start, goal);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  ASSERT_EQ(r.plan.moves.size(), 1U);
  EXPECT_EQ(planning::verify(start, goal, r.plan), std::nullopt);
  EXPECT_EQ(planning::verify_labelled(start, goal, r.plan), std::nullopt);
  planning::Plan tampered = r.plan;
  tampered.moves[0].to = Cell{0, 3, 0};
  EXPECT_NE(planning::verify(start, goal, tampered), std::nullopt);
  EXPECT_NE(planning::verify_labelled(start, goal, tampered), std::nullopt);
}

TEST(Planning, RejectsDifferentModuleCountsAsInputError) {
  EXPECT_THROW((void)planning::plan(cells({{0, 0, 0}, {1, 0, 0}}), cells({{0, 0, 0}})), mrs::InputError);
}

TEST(Planning, RejectsADisconnectedGoalAsInputError) {
  EXPECT_THROW((void)planning::plan(cells({{0, 0, 0}, {1, 0, 0}}), cells({{0, 0, 0}, {2, 0, 0}})), mrs::InputError);
}

TEST(Planning, AStarEqualsBreadthFirstSearchOnTinyInstances) {
  std::size_t compared = 0;
  for (std::uint64_t seed = 1; seed <= 40; ++seed) {
    const std::size_t n = 3 + seed % 3;
    const auto start = polycube(n, seed);
    const auto goal = planning::place_goal(start, polycube(n, seed + 1000), planning::Placement::overlap);
    const auto oracle = bfs_moves(start.cells(), goal.cells(), 200'000);
    if (!oracle) continue;
    planning::PlanParams p;
    p.planner = planning::Planner::astar;
    const auto r = planning::plan(start, goal, p);
    expect_valid(start, goal, r);
    EXPECT_EQ(r.plan.moves.size(), *oracle) << "seed " << seed;
    ++compared;
  }
  EXPECT_GE(compared, 30U);
}

RC_GTEST_PROP(Planning, EveryGreedyPlanOnRandomPolycubesPassesTheChecker, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 80);
  const auto start = shrinking_polycube(n);
  const auto goal = planning::place_goal(start, shrinking_polycube(n), planning::Placement::overlap);
  planning::PlanParams p;
  p.planner = planning::Planner::greedy;
  const auto r = planning::plan(start, goal, p);
  RC_ASSERT(r.status == planning::Status::solved);
  RC_ASSERT(r.plan.verified);
  RC_ASSERT(cells_only_problem(start, goal, r) == std::string{});  // see cells_only_problem: not the gate again
  RC_ASSERT(r.plan.lower_bound <= r.plan.moves.size());
}

TEST(Planning, GreedySolvesRandomPairsUpTo200Modules) {
  for (const std::size_t n : {10U, 50U, 100U, 200U}) {
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      const auto start = polycube(n, seed);
      const auto goal = planning::place_goal(start, polycube(n, seed + 100), planning::Placement::overlap);
      planning::PlanParams p;
      p.planner = planning::Planner::greedy;
      SCOPED_TRACE("n " + std::to_string(n) + ", seed " + std::to_string(seed));
      expect_valid(start, goal, planning::plan(start, goal, p));
    }
  }
}

// Two modules on an 8 x 8 plate cross it diagonally to the far corner. Alone, each module slides (a convex
// transition needs a pivot beside it): 12 moves each, 24 in all. Rolling over each other they need about one
// move per diagonal step, close to the bound of 6 each.
TEST(Planning, PairTravelCrossesAFlatFaceDiagonally) {
  std::vector<Cell> plate;
  for (int x = 0; x < 8; ++x) {
    for (int y = 0; y < 8; ++y) plate.push_back({x, y, 0});
  }
  std::vector<Cell> s = plate;
  s.insert(s.end(), {{0, 0, 1}, {1, 0, 1}});
  std::vector<Cell> g = plate;
  g.insert(g.end(), {{6, 7, 1}, {7, 7, 1}});
  const auto r = plan_greedy_and_check(cells(s), cells(g));
  EXPECT_EQ(r.plan.lower_bound, 14U);
  EXPECT_LE(r.plan.moves.size(), 18U);
  const auto convex = std::count_if(r.plan.moves.begin(), r.plan.moves.end(),
                                    [](const planning::Move& m) { return m.kind == planning::MoveKind::convex; });
  EXPECT_GE(convex, 8);
}

// A 5 x 5 x 5 cube whose goal moves the top face's centre module into the enclosed centre: nothing can reach
// the enclosed empty goal cell, so the planner pushes the chain between them, one cell each: two moves, the bound.
TEST(Planning, AnEnclosedGoalCellIsFilledByPushingTheChainToAnOffGoalModule) {
  std::vector<Cell> s;
  std::vector<Cell> g;
  for (int x = 0; x < 5; ++x) {
    for (int y = 0; y < 5; ++y) {
      for (int z = 0; z < 5; ++z) {
        const Cell c{x, y, z};
        if (c != Cell{2, 2, 2}) s.push_back(c);
        if (c != Cell{2, 2, 4}) g.push_back(c);
      }
    }
  }
  const auto r = plan_greedy_and_check(cells(s), cells(g));
  EXPECT_EQ(r.plan.lower_bound, 2U);
  EXPECT_EQ(r.plan.moves.size(), 2U);
}

TEST(Planning, PlanJsonRoundTrips) {
  const auto start = polycube(12, 3);
  const auto goal = planning::place_goal(start, polycube(12, 4), planning::Placement::overlap);
  const auto r = planning::plan(start, goal);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  const std::string text = planning::format_plan(r.plan, start, &goal);
  EXPECT_EQ(planning::parse_plan(text, start, "<string>", &goal), r.plan);
  EXPECT_NE(text.find("\"placement\""), std::string::npos);
  EXPECT_NE(text.find("\"assignment\""), std::string::npos);
}

TEST(Planning, PlanJsonRejectsAnUnknownModule) {
  const auto start = cells({{0, 0, 0}, {1, 0, 0}});
  EXPECT_THROW((void)planning::parse_plan(
                   R"({"moves": [{"module": 9, "from": [0,0,0], "to": [1,1,0], "kind": "convex"}]})", start),
               mrs::InputError);
  EXPECT_THROW((void)planning::parse_plan(R"({"moves": [], "extra": 1})", start), mrs::InputError);
}

TEST(Planning, FramesReplayThePlan) {
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  const auto r = planning::plan(start, goal);
  const auto f = planning::frames(start, r.plan);
  ASSERT_EQ(f.size(), r.plan.moves.size() + 1);
  auto last = f.back().cells();
  auto want = goal.cells();
  std::sort(last.begin(), last.end());
  std::sort(want.begin(), want.end());
  EXPECT_EQ(last, want);
}

TEST(Planning, OmplPlannersSolveThroughOmplsPlannerApi) {
  const auto start = polycube(8, 11);
  const auto goal = planning::place_goal(start, polycube(8, 12), planning::Placement::overlap);
  for (const auto planner : {planning::OmplPlanner::lattice_astar, planning::OmplPlanner::lattice_greedy}) {
    planning::PlanParams p;
    p.planner = planning::Planner::ompl;
    p.ompl_planner = planner;
    p.deadline = mrs::Deadline::after(20.0);
    expect_valid(start, goal, planning::plan(start, goal, p));
  }
}

TEST(Planning, OmplBenchmarkLogReadsBack) {
  const auto start = polycube(6, 5);
  const auto goal = planning::place_goal(start, polycube(6, 6), planning::Placement::overlap);
  planning::OmplBenchmarkParams p;
  p.runs = 2;
  p.max_seconds = 10.0;
  const std::string log = planning::run_ompl_benchmark(start, goal, p);
  const auto runs = planning::read_ompl_benchmark_log(log);
  ASSERT_EQ(runs.size(), 2U);
  for (const auto& r : runs) {
    EXPECT_EQ(r.solved.size(), 2U);
    EXPECT_DOUBLE_EQ(r.success_rate(), 1.0) << r.planner;
    EXPECT_EQ(r.moves.size(), 2U);
  }
  EXPECT_THROW((void)planning::read_ompl_benchmark_log("not a log"), mrs::InputError);
}

TEST(Planning, ATenMillisecondLimitOn4000ModulesIsUndecidedAndKeptInEveryPlacementMode) {
  // The limit was overrun by 3 s. Every phase polls the deadline now (placement votes, the assignment matrix and
  // Hungarian rows, greedy rounds, the checker), measured at about 0.02 s inside plan(). The bound asserted here is 2
  // s, not 10 % + 50 ms, so that a loaded CI machine (2 cores shared by parallel builds) cannot make it flaky; it still
  // fails on the old behaviour (3.2 s and more).
  const Configuration start = Configuration::from_design(mrs::graph::random_polycube(4000, 1));
  const Configuration goal = Configuration::from_design(mrs::graph::random_polycube(4000, 2));
  for (const auto placement :
       {planning::Placement::as_given, planning::Placement::overlap, planning::Placement::best}) {
    planning::PlanParams params;
    params.placement = placement;
    params.deadline = mrs::Deadline::after(0.01);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = planning::plan(start, goal, params);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r.status, planning::Status::failed) << planning::to_string(placement);
    EXPECT_TRUE(r.plan.moves.empty());
    EXPECT_FALSE(r.plan.verified);
    EXPECT_LT(seconds, 2.0) << planning::to_string(placement) << ": " << r.note;
  }
}

}  // namespace

namespace {

// The assignment's Hungarian algorithm starts from a greedy matching at the row minima (hungarian.hpp): its
// bound must still be the exact minimum, here against every permutation on small random pairs.
RC_GTEST_PROP(Planning, TheLowerBoundIsTheMinimumOverEveryAssignment, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 8);
  const Configuration start = shrinking_polycube(n);
  const Cell shift{*rc::gen::inRange(-2, 3), *rc::gen::inRange(-2, 3), *rc::gen::inRange(-1, 2)};
  std::vector<Cell> goal_cells = shrinking_polycube(n).cells();
  for (Cell& c : goal_cells) c = c + shift;
  const Configuration goal = Configuration::from_cells("goal", goal_cells);
  std::vector<std::size_t> perm(n);
  for (std::size_t i = 0; i < n; ++i) perm[i] = i;
  const std::vector<Cell> s = start.cells();
  long best = std::numeric_limits<long>::max();
  do {
    long total = 0;
    for (std::size_t i = 0; i < n; ++i) total += planning::move_distance(s[i], goal_cells[perm[i]]);
    best = std::min(best, total);
  } while (std::next_permutation(perm.begin(), perm.end()));
  RC_ASSERT(static_cast<long>(planning::min_cost_assignment(start, goal).lower_bound) == best);
}

}  // namespace
