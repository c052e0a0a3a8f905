// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/planning/schedule.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <string>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/step_checker.hpp"
#include "front_portfolio.hpp"

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
using mrs::graph::ModuleId;
namespace planning = mrs::planning;

Configuration polycube(std::size_t n, std::uint64_t seed) {
  return Configuration::from_design(mrs::graph::random_polycube(n, seed));
}

// Cells with functions per module (face links): the first `gripping` modules grip.
Configuration with_grippers(const Configuration& c, std::size_t gripping) {
  std::vector<mrs::graph::Module> modules(c.design().modules().begin(), c.design().modules().end());
  for (std::size_t i = 0; i < modules.size() && i < gripping; ++i)
    modules[i].functions = mrs::graph::FunctionSet({"grip"});
  return Configuration::from_design(mrs::graph::Design::with_face_links("g", std::move(modules)));
}

// Plans start -> goal (as given) and schedules the plan.
struct Scheduled {
  planning::PlanResult sequential;
  planning::ScheduleResult parallel;
};

Scheduled plan_and_schedule(const Configuration& start, const Configuration& goal) {
  Scheduled s;
  s.sequential = planning::plan(start, goal);
  if (s.sequential.status == planning::Status::solved) s.parallel = planning::schedule(start, s.sequential.plan);
  return s;
}

RC_GTEST_PROP(Schedule, EveryScheduledPlanPassesTheStepCheckerAndTheSequentialChecker, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 40);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const Configuration start = polycube(n, seed);
  const Configuration goal = polycube(n, seed + 7919);
  const Scheduled s = plan_and_schedule(start, goal);
  RC_ASSERT(s.sequential.status == planning::Status::solved);
  const planning::Plan& p = s.parallel.plan;
  RC_ASSERT(p.steps.has_value());
  // Never the fallback: a packing the step checker refused would land here as one move a step.
  RC_ASSERT(!s.parallel.sequential);
  const auto verdict = mrs::proofs::check_steps(start, planning::to_steps(p), *p.steps);
  RC_ASSERT(verdict.ok);
  // The reordered moves are a valid sequential plan to the same labelled goal.
  RC_ASSERT(!planning::verify_labelled(start, goal, p).has_value());
  RC_ASSERT(p.moves.size() == s.sequential.plan.moves.size());
  RC_ASSERT(p.steps->size() <= p.moves.size());
  RC_ASSERT(p.steps->size() >= s.parallel.critical_path || s.parallel.sequential);
  // The bottleneck bound is a true lower bound: no step moves a module twice.
  const auto bound = planning::bottleneck_bound(start, goal, p.placement);
  RC_ASSERT(bound.has_value());
  RC_ASSERT(*bound <= p.steps->size());
}

// Moving a move of step k+1 into step k when it shares a start or target cell with a move of step k (a chain, a
// swap, two moves into one cell), or moves the module a slide of step k leans on, must be rejected by the checker
// itself (no gate in between).
RC_GTEST_PROP(Schedule, MergingAConflictingMoveIntoTheStepBeforeIsRejected, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(6, 40);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const Configuration start = polycube(n, seed);
  const Configuration goal = polycube(n, seed + 104729);
  const Scheduled s = plan_and_schedule(start, goal);
  RC_ASSERT(s.sequential.status == planning::Status::solved);
  const planning::Plan& p = s.parallel.plan;
  const auto moves = planning::to_steps(p);
  // The configuration at each step's start, to find the supports of its slides.
  std::vector<Cell> where = start.cells();
  std::size_t tampered = 0;
  for (std::size_t k = 0; k + 1 < p.steps->size(); ++k) {
    const auto& step = (*p.steps)[k];
    std::vector<Cell> used;
    std::vector<ModuleId> movers;
    for (const std::size_t i : step) {
      used.push_back(moves[i].from);
      used.push_back(moves[i].to);
      movers.push_back(moves[i].module);
    }
    // Cells of modules that a slide of step k could lean on: every neighbour of its start or target.
    std::vector<Cell> leaned;
    for (const std::size_t i : step) {
      if (moves[i].kind != mrs::proofs::StepKind::slide) continue;
      const Cell d = moves[i].to - moves[i].from;
      std::vector<Cell> pairs;
      for (const Cell nrm :
           {Cell{1, 0, 0}, Cell{-1, 0, 0}, Cell{0, 1, 0}, Cell{0, -1, 0}, Cell{0, 0, 1}, Cell{0, 0, -1}}) {
        if (nrm.x * d.x + nrm.y * d.y + nrm.z * d.z != 0) continue;
        const Cell a = moves[i].from + nrm;
        const Cell b = moves[i].to + nrm;
        const bool a_held = std::find(where.begin(), where.end(), a) != where.end();
        const bool b_held = std::find(where.begin(), where.end(), b) != where.end();
        // Only a slide with a single support pair really depends on both of them.
        if (a_held && b_held) {
          pairs.push_back(a);
          pairs.push_back(b);
        }
      }
      // Several support pairs: moving one module need not break the slide.
      if (pairs.size() == 2) leaned.insert(leaned.end(), pairs.begin(), pairs.end());
    }
    for (const std::size_t j : (*p.steps)[k + 1]) {
      if (std::find(movers.begin(), movers.end(), moves[j].module) != movers.end()) continue;
      const bool shares = std::find(used.begin(), used.end(), moves[j].from) != used.end() ||
                          std::find(used.begin(), used.end(), moves[j].to) != used.end();
      const bool moves_support = std::find(leaned.begin(), leaned.end(), moves[j].from) != leaned.end();
      if (!shares && !moves_support) continue;
      std::vector<std::vector<std::size_t>> steps = *p.steps;
      steps[k].push_back(j);
      steps[k + 1].erase(std::find(steps[k + 1].begin(), steps[k + 1].end(), j));
      if (steps[k + 1].empty()) steps.erase(steps.begin() + static_cast<std::ptrdiff_t>(k + 1));
      const auto verdict = mrs::proofs::check_steps(start, moves, steps);
      RC_ASSERT(!verdict.ok);
      RC_ASSERT(verdict.failed_step == std::optional<std::size_t>(k));
      ++tampered;
    }
    for (const std::size_t i : step) where[moves[i].module.index()] = moves[i].to;
  }
  RC_TAG(tampered > 0 ? "tampered" : "nothing to tamper");
}

// The front planner's plans, complete or not, go through the checkers here directly (plan_parallel gates them).
RC_GTEST_PROP(Fronts, EveryStepTheFrontPlannerMakesPassesTheStepChecker, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 60);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const Configuration start = polycube(n, seed);
  const Configuration goal = polycube(n, seed + 15485863);
  planning::FrontParams fp;
  fp.targets = *rc::gen::element(planning::FrontParams::Targets::nearest, planning::FrontParams::Targets::assigned,
                                 planning::FrontParams::Targets::claimed);
  fp.power = *rc::gen::inRange(1, 7);
  fp.through_holes = *rc::gen::arbitrary<bool>();
  fp.claim_rounds = *rc::gen::inRange<std::size_t>(1, 5);
  fp.connectivity_searches = *rc::gen::element<std::size_t>(0, 16, SIZE_MAX);
  fp.stall_window = *rc::gen::inRange<std::size_t>(0, 4);
  fp.stall_settled = *rc::gen::inRange<std::size_t>(0, 6);
  const auto f = planning::plan_fronts(start, goal, {}, {}, SIZE_MAX, fp);
  if (!f) {
    RC_TAG("past its step cap");  // modules chasing one another: plan_parallel then keeps the packed plan
    return;
  }
  const auto moves = planning::to_steps(f->plan);
  const auto steps = mrs::proofs::check_steps(start, moves, *f->plan.steps);
  RC_ASSERT(steps.ok);
  RC_TAG(f->complete ? "complete" : "walled in");
  if (f->complete) {
    const auto whole =
        mrs::proofs::check_plan(start, goal, f->plan.placement, f->plan.assignment, moves, f->plan.actions);
    RC_ASSERT(whole.ok);
  }
}

// The catalogue designs at 100 modules, and the goal placed for overlap (as the README's parallel table plans them).
struct CataloguePair {
  Configuration start;
  Configuration goal;
  planning::PlanParams params;
};

CataloguePair catalogue_pair(const char* from, const char* to) {
  CataloguePair p{Configuration::from_design(mrs::graph::make_design(from, 100)),
                  Configuration::from_design(mrs::graph::make_design(to, 100)),
                  {}};
  p.params.placement = planning::Placement::overlap;
  return p;
}

TEST(Fronts, FormsATableFromAChairInFewerStepsThanThePackedSequentialPlan) {
  const auto [start, goal, params] = catalogue_pair("chair", "table");
  const auto sequential = planning::plan(start, goal, params);
  ASSERT_EQ(sequential.status, planning::Status::solved);
  const auto packed = planning::schedule(start, sequential.plan);
  const auto f = planning::plan_fronts(start, goal, sequential.plan.placement);
  ASSERT_TRUE(f.has_value());
  ASSERT_TRUE(f->complete) << f->unsettled << " modules left";
  const auto moves = planning::to_steps(f->plan);
  EXPECT_TRUE(mrs::proofs::check_steps(start, moves, *f->plan.steps).ok);
  EXPECT_TRUE(mrs::proofs::check_plan(start, goal, f->plan.placement, f->plan.assignment, moves, f->plan.actions).ok);
  // Measured: 53 steps against 104 (82 with every module down the nearest hole's field).
  EXPECT_LT(f->plan.steps->size(), packed.plan.steps->size());
}

// Stopped when it stalls, the fronts return the steps made so far, walled in, with the modules still to go.
TEST(Fronts, StopsWalledInWhenTooFewModulesSettle) {
  const auto [start, goal, params] = catalogue_pair("chair", "table");
  const auto sequential = planning::plan(start, goal, params);
  ASSERT_EQ(sequential.status, planning::Status::solved);
  planning::FrontParams fp;
  fp.targets = planning::FrontParams::Targets::claimed;
  const auto whole = planning::plan_fronts(start, goal, sequential.plan.placement, {}, SIZE_MAX, fp);
  ASSERT_TRUE(whole.has_value());
  ASSERT_GT(whole->plan.steps->size(), 3U);
  // 3 steps can never settle more modules than there are: it stops after the first 3.
  fp.stall_window = 3;
  fp.stall_settled = start.module_count() + 1;
  const auto stopped = planning::plan_fronts(start, goal, sequential.plan.placement, {}, SIZE_MAX, fp);
  ASSERT_TRUE(stopped.has_value());
  EXPECT_FALSE(stopped->complete);
  EXPECT_EQ(stopped->plan.steps->size(), 3U);
  EXPECT_GT(stopped->unsettled, 0U);
  EXPECT_TRUE(mrs::proofs::check_steps(start, planning::to_steps(stopped->plan), *stopped->plan.steps).ok);
}

// A front step moves a module only down its field and only when no other move of the step took its cells, so one
// module held up delays its whole route: the same moves re-packed by schedule() run as soon as their cells are free.
TEST(Fronts, ReTimedByTheSchedulerAFrontPlanTakesFewerSteps) {
  const auto [start, goal, params] = catalogue_pair("table", "cane");
  const auto placement = planning::choose_placement(start, goal, params.placement);
  const auto f = planning::plan_fronts(start, goal, placement);
  ASSERT_TRUE(f.has_value());
  ASSERT_TRUE(f->complete) << f->unsettled << " modules left";
  const auto s = planning::schedule(start, f->plan);
  ASSERT_FALSE(s.sequential) << s.note;
  const auto moves = planning::to_steps(s.plan);
  EXPECT_TRUE(mrs::proofs::check_steps(start, moves, *s.plan.steps).ok);
  EXPECT_TRUE(mrs::proofs::check_plan(start, goal, s.plan.placement, s.plan.assignment, moves, s.plan.actions).ok);
  // Measured: 92 steps as planned, 75 re-timed (the dependency chain 74).
  EXPECT_LT(s.plan.steps->size(), f->plan.steps->size());
  EXPECT_LE(s.critical_path, f->plan.steps->size());
}

// cane -> chair: with fields through the holes a module whose hole is in mid-air heads for the fillable hole that
// leads to it; the plan is checked, and shorter than with fields to the holes alone.
TEST(Fronts, ThroughTheHolesFormsAChairFromACaneInFewerSteps) {
  const auto [start, goal, params] = catalogue_pair("cane", "chair");
  const auto placement = planning::choose_placement(start, goal, params.placement);
  planning::FrontParams through;
  through.through_holes = true;
  const auto plain = planning::plan_fronts(start, goal, placement);
  const auto f = planning::plan_fronts(start, goal, placement, {}, SIZE_MAX, through);
  ASSERT_TRUE(plain.has_value() && f.has_value());
  ASSERT_TRUE(plain->complete && f->complete) << f->unsettled << " modules left";
  const auto moves = planning::to_steps(f->plan);
  EXPECT_TRUE(mrs::proofs::check_steps(start, moves, *f->plan.steps).ok);
  EXPECT_TRUE(mrs::proofs::check_plan(start, goal, f->plan.placement, f->plan.assignment, moves, f->plan.actions).ok);
  // Measured: 39 steps through the holes, 51 without.
  EXPECT_LT(f->plan.steps->size(), plain->plan.steps->size());
}

// table -> chair: the forward fronts wall themselves in; the fronts planned from the placed chair into the table and
// played backwards are a checked plan, and plan_parallel keeps them.
TEST(Fronts, PlanParallelKeepsTheFrontsPlayedBackwards) {
  const auto [start, goal, params] = catalogue_pair("table", "chair");
  const auto r = planning::plan_parallel(start, goal, params);
  ASSERT_EQ(r.status, planning::Status::solved);
  ASSERT_TRUE(r.plan.steps.has_value());
  EXPECT_FALSE(planning::verify_labelled(start, goal, r.plan).has_value());
  // Measured: 34 steps at a shallower placement (47 at the overlap placement; the packed sequential plan 107, the
  // nearest-hole fronts forwards 70).
  EXPECT_LE(r.plan.steps->size(), 60U) << r.note;
}

// The answer names what produced it: the fronts, not the sequential plan they beat, with an attempt of their own.
TEST(Fronts, PlanParallelSaysTheFrontsAnsweredWhenTheirPlanIsKept) {
  const auto [start, goal, params] = catalogue_pair("table", "chair");
  const auto r = planning::plan_parallel(start, goal, params);
  ASSERT_EQ(r.status, planning::Status::solved);
  EXPECT_EQ(r.answered_by.rfind("fronts", 0), 0U) << r.answered_by;
  ASSERT_FALSE(r.attempts.empty());
  EXPECT_EQ(r.attempts.back().name, r.answered_by);
  EXPECT_EQ(r.attempts.back().moves, r.plan.moves.size());
}

// The layers: a goal sharing every cell with the start has none; a bar of three beside one shared cell has two (the
// far end is filled after the middle), and dismantling counts as well as building.
TEST(Fronts, TheLayersCountTheDeepestHoleOrProtrusionFromTheSharedCells) {
  const auto line = [](int from, int to) {
    std::vector<mrs::graph::Cell> cells;
    for (int x = from; x <= to; ++x) cells.push_back({x, 0, 0});
    return Configuration::from_cells("line", cells);
  };
  EXPECT_EQ(planning::detail::layers(line(0, 3), line(0, 3)), 0U);
  EXPECT_EQ(planning::detail::layers(line(0, 1), line(1, 3)), 2U);  // holes 2, 3
  EXPECT_EQ(planning::detail::layers(line(0, 3), line(3, 3)), 3U);  // protrusions 2, 1, 0
  EXPECT_EQ(planning::detail::layers(line(0, 1), line(5, 6)), SIZE_MAX);
}

// chair -> table at 100: the overlap placement puts the table's far legs 13 layers from the shared cells; 3 cells
// over (10 layers, the same bottleneck bound 7) the fronts take a third fewer steps. plan_parallel keeps that
// placement and states both bounds for it.
TEST(PlanParallel, BuildsTheTableWhereItHasFewerLayersAndStatesTheBoundsOfThatPlacement) {
  const auto [start, goal, params] = catalogue_pair("chair", "table");
  const auto r = planning::plan_parallel(start, goal, params);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  ASSERT_TRUE(r.plan.steps.has_value() && r.plan.makespan_lower_bound.has_value());
  const auto overlap = planning::choose_placement(start, goal, planning::Placement::overlap);
  EXPECT_NE(r.plan.placement, overlap) << r.note;
  EXPECT_LT(planning::detail::layers(start, planning::apply_placement(goal, r.plan.placement)),
            planning::detail::layers(start, planning::apply_placement(goal, overlap)));
  EXPECT_EQ(r.plan.makespan_lower_bound, planning::bottleneck_bound(start, goal, r.plan.placement));
  EXPECT_EQ(r.plan.lower_bound,
            planning::min_cost_assignment(start, planning::apply_placement(goal, r.plan.placement)).lower_bound);
  EXPECT_EQ(r.lower_bound, r.plan.lower_bound);
  EXPECT_FALSE(planning::verify_labelled(start, goal, r.plan).has_value());
  // Measured: 34 steps, bound 7 (4.9x; 47 steps, 6.7x, at the overlap placement).
  EXPECT_LE(r.plan.steps->size(), 5 * *r.plan.makespan_lower_bound) << r.note;
}

TEST(Schedule, OneMoveAStepOfAVerifiedPlanIsAccepted) {
  const Configuration start = polycube(30, 3);
  const Configuration goal = polycube(30, 4);
  const auto r = planning::plan(start, goal);
  ASSERT_EQ(r.status, planning::Status::solved);
  std::vector<std::vector<std::size_t>> steps;
  for (std::size_t i = 0; i < r.plan.moves.size(); ++i) steps.push_back({i});
  const auto verdict = mrs::proofs::check_steps(start, planning::to_steps(r.plan), steps);
  EXPECT_TRUE(verdict.ok) << verdict.reason;
}

TEST(Schedule, PacksManyMovesAStepOnAThousandModules) {
  const Configuration start = polycube(1000, 1);
  const Configuration goal = polycube(1000, 2);
  const Scheduled s = plan_and_schedule(start, goal);
  ASSERT_EQ(s.sequential.status, planning::Status::solved);
  ASSERT_FALSE(s.parallel.sequential) << s.parallel.note;
  const std::size_t makespan = s.parallel.plan.steps->size();
  // Measured: 2320 moves in 105 steps; the bar is loose so that planner changes do not break it.
  EXPECT_LE(20 * makespan, 2 * s.parallel.plan.moves.size())
      << makespan << " steps for " << s.parallel.plan.moves.size() << " moves";
  EXPECT_TRUE(mrs::proofs::check_steps(start, planning::to_steps(s.parallel.plan), *s.parallel.plan.steps).ok);
}

TEST(PlanParallel, StatesStepsAndBothBoundsOnACatalogueTransition) {
  const Configuration start = Configuration::from_design(mrs::graph::make_design("chair", 30));
  const Configuration goal = Configuration::from_design(mrs::graph::make_design("table", 30));
  planning::PlanParams params;
  params.placement = planning::Placement::overlap;
  const auto r = planning::plan_parallel(start, goal, params);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  ASSERT_TRUE(r.plan.steps.has_value());
  ASSERT_TRUE(r.plan.makespan_lower_bound.has_value());
  EXPECT_LE(*r.plan.makespan_lower_bound, r.plan.steps->size());
  EXPECT_LE(r.plan.steps->size(), r.plan.moves.size());
  EXPECT_TRUE(r.plan.verified);
  EXPECT_FALSE(planning::verify_labelled(start, goal, r.plan).has_value());
}

// Brute force: the least largest distance over every compatible bijection.
std::size_t bottleneck_by_permutations(const Configuration& start, const Configuration& goal) {
  const std::size_t n = start.module_count();
  std::vector<std::size_t> perm(n);
  std::iota(perm.begin(), perm.end(), 0);
  std::size_t best = SIZE_MAX;
  do {
    std::size_t worst = 0;
    bool fits = true;
    for (std::size_t g = 0; g < n && fits; ++g) {
      const auto& wanted = goal.design().modules()[g];
      const auto& given = start.design().modules()[perm[g]];
      fits = wanted.functions.subset_of(given.functions);
      worst = std::max(worst, static_cast<std::size_t>(planning::move_distance(*given.cell, *wanted.cell)));
    }
    if (fits) best = std::min(best, worst);
  } while (std::next_permutation(perm.begin(), perm.end()));
  return best;
}

RC_GTEST_PROP(BottleneckBound, AgreesWithEveryPermutationOnSmallInstances, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 7);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const auto grippers = *rc::gen::inRange<std::size_t>(0, n + 1);
  const auto dx = *rc::gen::inRange(-4, 5);
  const Configuration start = with_grippers(polycube(n, seed), grippers);
  mrs::graph::Pose shift;
  shift.translation = {dx, 0, 0};
  const Configuration goal = with_grippers(planning::apply_placement(polycube(n, seed + 31), shift), grippers);
  const auto bound = planning::bottleneck_bound(start, goal);
  RC_ASSERT(bound.has_value());
  RC_ASSERT(*bound == bottleneck_by_permutations(start, goal));
}

TEST(BottleneckBound, IsNothingWhenAFunctionIsShort) {
  const Configuration start = polycube(5, 1);
  const Configuration goal = with_grippers(polycube(5, 2), 1);
  EXPECT_FALSE(planning::bottleneck_bound(start, goal).has_value());
}

TEST(PlanJson, StepsAndMakespanReadBackAndATamperedMakespanIsRefused) {
  const Configuration start = polycube(20, 5);
  const Configuration goal = polycube(20, 6);
  const auto r = planning::plan_parallel(start, goal);
  ASSERT_EQ(r.status, planning::Status::solved);
  const std::string text = planning::format_plan(r.plan, start, &goal);
  EXPECT_NE(text.find("\"makespan\": " + std::to_string(r.plan.steps->size())), std::string::npos);
  const planning::Plan back = planning::parse_plan(text, start, "plan", &goal);
  EXPECT_EQ(back.steps, r.plan.steps);
  EXPECT_EQ(back.makespan_lower_bound, r.plan.makespan_lower_bound);
  EXPECT_FALSE(planning::verify_labelled(start, goal, back).has_value());
  // A stated makespan that is not the number of steps, and a move index past the moves, are input errors.
  std::string wrong = text;
  const std::string key = "\"makespan\": " + std::to_string(r.plan.steps->size());
  wrong.replace(wrong.find(key), key.size(), "\"makespan\": " + std::to_string(r.plan.steps->size() + 1));
  EXPECT_THROW((void)planning::parse_plan(wrong, start, "plan", &goal), mrs::InputError);
  std::string past = text;
  const std::string first_step = "\"steps\": [\n    [";
  past.replace(past.find(first_step), first_step.size(), first_step + std::to_string(r.plan.moves.size()) + ", ");
  EXPECT_THROW((void)planning::parse_plan(past, start, "plan", &goal), mrs::InputError);
}

TEST(PlanJson, VerifyRejectsStepsMergedAcrossADependency) {
  const Configuration start = polycube(40, 11);
  const Configuration goal = polycube(40, 12);
  auto r = planning::plan_parallel(start, goal);
  ASSERT_EQ(r.status, planning::Status::solved);
  ASSERT_GE(r.plan.steps->size(), 2U);
  // All moves in one step: some module moves twice, or some cell is used twice.
  planning::Plan all = r.plan;
  std::vector<std::size_t> every(all.moves.size());
  std::iota(every.begin(), every.end(), 0);
  all.steps = std::vector<std::vector<std::size_t>>{every};
  const auto problem = planning::verify_labelled(start, goal, all);
  ASSERT_TRUE(problem.has_value());
  EXPECT_NE(problem->find("parallel steps"), std::string::npos) << *problem;
}

}  // namespace
