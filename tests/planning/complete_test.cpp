// SPDX-License-Identifier: BSD-3-Clause
// The complete fallback and the portfolio (planning/README.md, "Complete fallback", "Portfolio"): every connected
// labelled pair with enough compatible modules is planned, by the fallback alone and by the portfolio; the hard
// shapes are planned and checked; the answer names the attempt that produced it.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <iostream>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "mrs/graph/generators.hpp"
#include "mrs/graph/hard_pairs.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/plan_checker.hpp"

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
namespace planning = mrs::planning;
namespace shapes = mrs::graph;

// An outside replay of the plan with the labelled checker of proofs/ (the plan's own check is plan()'s gate; this
// one also states what the test expects: the goal as given, the placement and the assignment the plan states).
void expect_checked(const Configuration& start, const Configuration& goal, const planning::PlanResult& r) {
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  const auto check = mrs::proofs::check_plan(start, goal, r.plan.placement, r.plan.assignment,
                                             planning::to_steps(r.plan), r.plan.actions);
  EXPECT_TRUE(check.ok) << check.reason;
}

planning::PlanResult complete_alone(const Configuration& start, const Configuration& goal) {
  planning::PlanParams p;
  p.planner = planning::Planner::complete;
  return planning::plan(start, goal, p);
}

// Random labelled polycube pairs: n modules, `functional` of them with 'wheel' and as many with 'sense', at
// random places in start and goal (same counts).
std::pair<Configuration, Configuration> random_labelled_pair(std::size_t n, std::size_t functional,
                                                             std::uint64_t seed) {
  const auto a = mrs::graph::random_polycube(n, seed);
  const auto b = mrs::graph::random_polycube(n, seed + 1000);
  return {shapes::with_functions(Configuration::from_design(a), functional, seed + 7),
          shapes::with_functions(Configuration::from_design(b), functional, seed + 13)};
}

RC_GTEST_PROP(CompleteFallback, PlansEveryConnectedLabelledPairUpTo60Modules, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 61);
  const auto functional = *rc::gen::inRange<std::size_t>(0, n / 2 + 1);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const auto [start, goal] = random_labelled_pair(n, functional / 2, seed);
  const planning::PlanResult r = complete_alone(start, goal);
  RC_ASSERT(r.status == planning::Status::solved);
  RC_ASSERT(r.answered_by == std::string("complete"));
  // 3n² is the target at 1000 modules (bench); small slabs cost a few dozen moves per module more.
  RC_ASSERT(r.plan.moves.size() <= 3 * n * n + 40 * n);
  RC_ASSERT(mrs::proofs::check_plan(start, goal, r.plan.placement, r.plan.assignment, planning::to_steps(r.plan),
                                    r.plan.actions)
                .ok);
}

RC_GTEST_PROP(Portfolio, NeverStuckOnAConnectedLabelledPairUpTo60Modules, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 61);
  const auto functional = *rc::gen::inRange<std::size_t>(0, n / 2 + 1);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const auto [start, goal] = random_labelled_pair(n, functional / 2, seed);
  planning::PlanParams p;
  p.placement = *rc::gen::element(planning::Placement::as_given, planning::Placement::overlap);
  const planning::PlanResult r = planning::plan(start, goal, p);
  RC_ASSERT(r.status == planning::Status::solved);
  RC_ASSERT(!r.attempts.empty());
  // The attempt named as the answer is in the log, solved, with the answer's move count.
  const auto it = std::find_if(r.attempts.begin(), r.attempts.end(), [&](const planning::PlanAttempt& a) {
    return a.outcome == planning::Status::solved && r.answered_by.rfind(a.name, 0) == 0;
  });
  RC_ASSERT(it != r.attempts.end());
}

TEST(CompleteFallback, ALackingFunctionIsStillAnAnswerNotAPlan) {
  auto [start, goal] = random_labelled_pair(30, 0, 5);
  goal = shapes::with_functions(goal, 2, 3);  // the start has no wheel at all
  const planning::PlanResult r = complete_alone(start, goal);
  EXPECT_EQ(r.status, planning::Status::infeasible);
  EXPECT_NE(r.note.find("short by"), std::string::npos) << r.note;
}

TEST(CompleteFallback, ReportsItsThreePhasesAndStaysWithinThreeNSquared) {
  const auto [start, goal] = random_labelled_pair(200, 10, 42);
  const planning::PlanResult r = complete_alone(start, goal);
  expect_checked(start, goal, r);
  EXPECT_NE(r.note.find("into a"), std::string::npos) << r.note;
  EXPECT_NE(r.note.find("transpositions"), std::string::npos) << r.note;
  EXPECT_LE(r.plan.moves.size(), 3U * 200 * 200);
  EXPECT_GE(r.plan.moves.size(), r.plan.lower_bound);
}

// The hard shapes of planning/README.md, each planned by the portfolio and by the complete fallback alone.
struct HardCase {
  std::string name;
  Configuration start;
  Configuration goal;
};

std::vector<HardCase> hard_cases() {
  std::vector<HardCase> cases;
  for (const mrs::graph::HardPair& h : shapes::hard_pairs()) cases.push_back({h.name, h.start, h.goal});
  return cases;
}

class HardShapes : public testing::TestWithParam<std::size_t> {};

TEST_P(HardShapes, ThePortfolioPlansItAndNamesTheAttempt) {
  const HardCase c = hard_cases()[GetParam()];
  const planning::PlanResult r = planning::plan(c.start, c.goal);
  expect_checked(c.start, c.goal, r);
  EXPECT_FALSE(r.answered_by.empty()) << c.name;
  RecordProperty("moves", static_cast<int>(r.plan.moves.size()));
  std::cout << c.name << ": " << r.plan.moves.size() << " moves, bound " << r.plan.lower_bound << ", by "
            << r.answered_by << ", " << r.stats.seconds << " s\n";
}

TEST_P(HardShapes, TheCompleteFallbackAlonePlansIt) {
  const HardCase c = hard_cases()[GetParam()];
  const planning::PlanResult r = complete_alone(c.start, c.goal);
  expect_checked(c.start, c.goal, r);
  const std::size_t n = c.start.module_count();
  EXPECT_LE(r.plan.moves.size(), 3 * n * n) << c.name;
  std::cout << c.name << " (complete): " << r.plan.moves.size() << " moves, n^2 = " << n * n << ", bound "
            << r.plan.lower_bound << "\n";
}

INSTANTIATE_TEST_SUITE_P(Planning, HardShapes, testing::Range<std::size_t>(0, shapes::hard_pairs().size()),
                         [](const testing::TestParamInfo<std::size_t>& param) {
                           return shapes::hard_pairs()[param.param].name;
                         });

}  // namespace

namespace {

TEST(PlannerNames, EveryRowOfTheTableRoundTripsAndNamesAreDistinct) {
  std::set<std::string> names;
  for (const auto& row : planning::kPlanners) {
    EXPECT_EQ(planning::to_string(row.value), std::string(row.name));
    EXPECT_EQ(planning::planner_from_string(std::string(row.name)), row.value);
    EXPECT_TRUE(names.insert(std::string(row.name)).second) << row.name;
  }
  EXPECT_EQ(names.count("complete"), 1U);
  EXPECT_FALSE(planning::planner_from_string("portfolio").has_value());
}

TEST(AssignmentAndPlacementNames, EveryRowOfTheirTablesRoundTripsAndNamesAreDistinct) {
  std::set<std::string> names;
  for (const auto& row : planning::kAssignments) {
    EXPECT_EQ(planning::to_string(row.value), std::string(row.name));
    EXPECT_EQ(planning::assignment_from_string(std::string(row.name)), row.value);
    EXPECT_TRUE(names.insert(std::string(row.name)).second) << row.name;
  }
  for (const auto& row : planning::kPlacements) {
    EXPECT_EQ(planning::to_string(row.value), std::string(row.name));
    EXPECT_EQ(planning::placement_from_string(std::string(row.name)), row.value);
    EXPECT_TRUE(names.insert(std::string(row.name)).second) << row.name;
  }
  EXPECT_EQ(planning::to_string(planning::Placement::as_given), "as-given");
  EXPECT_FALSE(planning::placement_from_string("as_given").has_value());
  EXPECT_FALSE(planning::assignment_from_string("min-cost").has_value());
}

}  // namespace
