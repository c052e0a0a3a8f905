// SPDX-License-Identifier: BSD-3-Clause
// OMPL's own planners on lattice moves: every planner returns a checked labelled plan, the seed makes runs identical,
// unknown names are refused, and the propagator's control model never allows an illegal move (checked against
// proofs::check_plan's own step rules).
#include <gtest/gtest.h>
#include <chrono>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <stdexcept>
#include <string>
#include <vector>

#include "ompl_lattice.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/ompl_benchmark.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/test_support/design_generators.hpp"

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
namespace planning = mrs::planning;

// A random polycube whose first modules carry functions (grip, sense), so that plans are labelled.
Configuration functional_polycube(std::size_t n, std::uint64_t seed, std::size_t shift) {
  const Configuration plain = Configuration::from_design(mrs::graph::random_polycube(n, seed));
  std::vector<mrs::graph::Module> modules(plain.design().modules().begin(), plain.design().modules().end());
  modules[shift % n].functions = mrs::graph::FunctionSet(std::vector<std::string>{"grip"});
  modules[(shift + 1) % n].functions = mrs::graph::FunctionSet(std::vector<std::string>{"sense"});
  return Configuration::from_design(mrs::graph::Design::with_face_links("f", std::move(modules)));
}

planning::PlanParams ompl_params(const std::string& name, std::uint64_t seed = 1) {
  planning::PlanParams p;
  p.planner = planning::Planner::ompl;
  const auto planner = planning::ompl_planner_from_string(name);
  if (!planner) throw std::invalid_argument("no OMPL planner named " + name);
  p.ompl_planner = *planner;
  p.placement = planning::Placement::overlap;
  p.deadline = mrs::Deadline::after(60.0);  // generous: this is not a timing test
  p.seed = seed;
  return p;
}

TEST(OmplPlanners, EveryPlannerReturnsALabelledPlanTheCheckerAccepts) {
  const Configuration start = functional_polycube(7, 3, 0);
  const Configuration goal = functional_polycube(7, 4, 3);
  for (const auto& row : planning::kOmplPlanners) {
    const std::string name(row.name);
    const planning::PlanResult r = planning::plan(start, goal, ompl_params(name));
    ASSERT_EQ(r.status, planning::Status::solved) << name << ": " << r.note;
    EXPECT_TRUE(r.plan.verified) << name;
    EXPECT_GE(r.plan.moves.size(), r.plan.lower_bound) << name;
    EXPECT_EQ(r.planner, planning::Planner::ompl);
  }
}

TEST(OmplPlanners, TheListNamesOmplsControlAndGeometricPlannersAndOurs) {
  const std::vector<std::string> names = mrs::names_of(planning::kOmplPlanners);
  for (const std::string want :
       {"auto", "LatticeAStar", "LatticeGreedy", "RRT", "KPIECE1", "EST", "SST", "PDST", "RRTConnect", "PRM"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), want), names.end()) << want;
  }
}

TEST(OmplPlanners, TheSameSeedGivesTheSamePlanAndAnotherSeedMayNot) {
  const Configuration start = functional_polycube(8, 11, 0);
  const Configuration goal = functional_polycube(8, 12, 2);
  for (const std::string name : {"RRT", "KPIECE1", "RRTConnect"}) {
    const planning::PlanResult a = planning::plan(start, goal, ompl_params(name, 7));
    const planning::PlanResult b = planning::plan(start, goal, ompl_params(name, 7));
    ASSERT_EQ(a.status, planning::Status::solved) << name << ": " << a.note;
    ASSERT_EQ(b.status, planning::Status::solved) << name << ": " << b.note;
    EXPECT_EQ(a.plan.moves, b.plan.moves) << name;
  }
  // Different seeds reach OMPL's RNG: over a few seeds RRT does not always return the same plan.
  std::vector<std::vector<planning::Move>> plans;
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const planning::PlanResult r = planning::plan(start, goal, ompl_params("RRT", seed));
    ASSERT_EQ(r.status, planning::Status::solved) << r.note;
    plans.push_back(r.plan.moves);
  }
  EXPECT_TRUE(std::any_of(plans.begin(), plans.end(), [&](const auto& p) { return p != plans.front(); }));
}

TEST(OmplPlanners, EveryRowRoundTripsAndAnUnknownNameHasNoValue) {
  for (const auto& row : planning::kOmplPlanners) {
    EXPECT_EQ(planning::to_string(row.value), std::string(row.name));
    EXPECT_EQ(planning::ompl_planner_from_string(std::string(row.name)), row.value);
  }
  EXPECT_FALSE(planning::ompl_planner_from_string("RRTStar").has_value());
}

TEST(OmplPlanners, ATimeoutIsUndecidedWithNoPlan) {
  const Configuration start = functional_polycube(30, 21, 0);
  const Configuration goal = functional_polycube(30, 22, 5);
  planning::PlanParams p = ompl_params("EST");
  p.deadline = mrs::Deadline::after(0.05);
  const planning::PlanResult r = planning::plan(start, goal, p);
  if (r.status == planning::Status::solved) {
    EXPECT_TRUE(r.plan.verified);
  } else {
    EXPECT_EQ(r.status, planning::Status::failed);
    EXPECT_TRUE(r.plan.moves.empty());
  }
}

// Without --time-limit an OMPL run gets 10 s for the whole call: before, every overlap retry after a failed run
// got 10 s again (up to 110 s). 20 s leaves room for a loaded machine and still catches that.
TEST(OmplPlanners, WithoutALimitTheWholeCallGetsTenSeconds) {
  const Configuration start = functional_polycube(30, 21, 0);
  const Configuration goal = functional_polycube(30, 22, 5);
  planning::PlanParams p = ompl_params("SST");
  p.deadline = mrs::Deadline{};
  p.placement = planning::Placement::overlap;
  const auto t0 = std::chrono::steady_clock::now();
  const planning::PlanResult r = planning::plan(start, goal, p);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_LT(seconds, 20.0) << r.note;
  if (r.status == planning::Status::solved) {
    EXPECT_TRUE(r.plan.verified);
  }
}

// The control model: every control the model calls legal is a step proofs::check_plan accepts, and every legal
// control is listed by legal_controls.
RC_GTEST_PROP(OmplPlanners, ThePropagatorNeverAllowsAnIllegalMove, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 12);
  const Configuration start = Configuration::from_design(*mrs::test_support::gen_polycube_design(n));  // shrinks
  const std::vector<Cell> cells = start.cells();
  const std::vector<int> listed = mrs::planning::detail::legal_controls(cells);
  for (std::size_t i = 0; i < n; ++i) {
    for (int k = 0; k < mrs::planning::detail::kMoveOffsets; ++k) {
      const auto m = mrs::planning::detail::legal_control(cells, i, k);
      const int value = static_cast<int>(i) * mrs::planning::detail::kMoveOffsets + k;
      RC_ASSERT(std::binary_search(listed.begin(), listed.end(), value) == m.has_value());
      if (!m) continue;
      RC_ASSERT(m->from == cells[i]);
      RC_ASSERT(m->to == cells[i] + mrs::planning::detail::move_offset(k));
      // The goal is where the step leads; the checker re-derives the step rules on its own.
      std::vector<Cell> after = cells;
      after[i] = m->to;
      const Configuration goal = Configuration::from_cells("after", after);
      const mrs::proofs::PlanStep step{
          mrs::graph::ModuleId{static_cast<std::uint32_t>(i)}, m->from, m->to,
          m->kind == planning::MoveKind::slide ? mrs::proofs::StepKind::slide : mrs::proofs::StepKind::convex};
      std::vector<std::size_t> actions(n, 0);
      actions[i] = 1;
      const auto check = mrs::proofs::check_plan(start, goal, {step}, actions);
      RC_ASSERT(check.ok);
    }
  }
}

// Conversely: a step the checker accepts from a random configuration is a legal control (nothing legal is missed).
RC_GTEST_PROP(OmplPlanners, EveryMoveTheCheckerAcceptsIsALegalControl, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 10);
  const Configuration start = Configuration::from_design(*mrs::test_support::gen_polycube_design(n));  // shrinks
  const std::vector<Cell> cells = start.cells();
  const auto i = *rc::gen::inRange<std::size_t>(0, n);
  const auto k = *rc::gen::inRange<int>(0, mrs::planning::detail::kMoveOffsets);
  const Cell to = cells[i] + mrs::planning::detail::move_offset(k);
  RC_PRE(std::find(cells.begin(), cells.end(), to) == cells.end());
  std::vector<Cell> after = cells;
  after[i] = to;
  const Configuration goal = Configuration::from_cells("after", after);
  std::vector<std::size_t> actions(n, 0);
  actions[i] = 1;
  const auto kind = k < 6 ? mrs::proofs::StepKind::slide : mrs::proofs::StepKind::convex;
  const auto check = mrs::proofs::check_plan(
      start, goal, {mrs::proofs::PlanStep{mrs::graph::ModuleId{static_cast<std::uint32_t>(i)}, cells[i], to, kind}},
      actions);
  RC_ASSERT(check.ok == mrs::planning::detail::legal_control(cells, i, k).has_value());
}

TEST(OmplPlanners, TheBenchmarkLogsEveryPlannerWithCheckedPlans) {
  const Configuration start = functional_polycube(6, 5, 0);
  const Configuration goal = planning::place_goal(start, functional_polycube(6, 6, 1), planning::Placement::overlap);
  planning::OmplBenchmarkParams p;
  p.planners = {planning::OmplPlanner::lattice_greedy, planning::OmplPlanner::rrt, planning::OmplPlanner::kpiece1,
                planning::OmplPlanner::rrt_connect};
  p.runs = 2;
  p.max_seconds = 20.0;
  const auto runs = planning::read_ompl_benchmark_log(planning::run_ompl_benchmark(start, goal, p));
  ASSERT_EQ(runs.size(), p.planners.size());
  for (const auto& r : runs) {
    EXPECT_EQ(r.solved.size(), 2U) << r.planner;
    EXPECT_EQ(r.checked.size(), 2U) << r.planner;
    EXPECT_DOUBLE_EQ(r.checked_rate(), 1.0) << r.planner;
    ASSERT_TRUE(r.bound.has_value()) << r.planner;
    for (const double m : r.moves) EXPECT_GE(m, static_cast<double>(*r.bound)) << r.planner;
  }
}

}  // namespace
