// SPDX-License-Identifier: BSD-3-Clause
// The gathering into a given goal (planning/src/compaction.hpp, gather_into; planning/README.md, "Gathering into a
// goal"): every plan it returns, and every partial run it gives up on, replays under proofs/; a returned plan ends
// exactly on the goal; runs are deterministic; and through plan() it answers the SWAT 2024 task (a random polycube
// into the method's own compacted shape) in fewer moves than the method.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "mrs/graph/generators.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "compaction.hpp"
#include "complete.hpp"
#include "search.hpp"

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
namespace planning = mrs::planning;
namespace detail = mrs::planning::detail;

// The checker's verdict on `moves` from `start`, against the configuration they end in; "" when it holds.
std::string replay_problem(const Configuration& start, const std::vector<detail::CellMove>& moves) {
  planning::Plan plan;
  plan.moves = detail::label_moves(start, moves);
  if (plan.moves.size() != moves.size()) return "a move from an empty cell";
  plan.actions.assign(start.module_count(), 0);
  for (const planning::Move& m : plan.moves) ++plan.actions[m.module.index()];
  const Configuration end = detail::final_of(start, plan, "end");
  const auto check = mrs::proofs::check_plan(start, end, planning::to_steps(plan), plan.actions);
  return check.ok ? std::string() : check.reason;
}

std::vector<Cell> sorted(std::vector<Cell> cells) {
  std::sort(cells.begin(), cells.end());
  return cells;
}

Configuration random_start(std::size_t n, std::uint64_t seed, bool tree) {
  return Configuration::from_design(tree ? mrs::graph::random_polycube_tree(n, seed)
                                         : mrs::graph::random_polycube(n, seed));
}

// Into the compacted shape of the start (the SWAT 2024 task, any goal in the start's box's low corner).
RC_GTEST_PROP(Gather, IntoTheCompactedShapeIsCheckedExactAndDeterministicUpTo80Modules, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 81);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const Configuration start = random_start(n, seed, *rc::gen::arbitrary<bool>());
  const std::vector<Cell> goal = planning::compact(start).final_configuration.cells();
  const detail::SearchOutcome o = detail::gather_into(start.cells(), goal, {}, 1'000'000);
  RC_CLASSIFY(o.moves.has_value(), "reached the goal");
  const std::vector<detail::CellMove>& moves = o.moves ? *o.moves : o.partial;
  RC_ASSERT(replay_problem(start, moves) == std::string());
  if (o.moves) RC_ASSERT(sorted(detail::replay(start.cells(), moves)) == sorted(goal));
  const detail::SearchOutcome again = detail::gather_into(start.cells(), goal, {}, 1'000'000);
  RC_ASSERT(again.moves.has_value() == o.moves.has_value());
  RC_ASSERT((again.moves ? *again.moves : again.partial).size() == moves.size());
}

// Into an unrelated random polycube (a goal that is not a down-set of anything): the same guarantees.
RC_GTEST_PROP(Gather, IntoRandomGoalsIsCheckedAndExactUpTo60Modules, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(2, 61);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const Configuration start = random_start(n, seed, false);
  const std::vector<Cell> goal = random_start(n, seed + 1, *rc::gen::arbitrary<bool>()).cells();
  const detail::SearchOutcome o = detail::gather_into(start.cells(), goal, {}, 1'000'000);
  RC_CLASSIFY(o.moves.has_value(), "reached the goal");
  const std::vector<detail::CellMove>& moves = o.moves ? *o.moves : o.partial;
  RC_ASSERT(replay_problem(start, moves) == std::string());
  if (o.moves) RC_ASSERT(sorted(detail::replay(start.cells(), moves)) == sorted(goal));
}

TEST(Gather, StopsAtTheMoveCap) {
  const Configuration start = random_start(60, 5, false);
  const std::vector<Cell> goal = planning::compact(start).final_configuration.cells();
  const detail::SearchOutcome o = detail::gather_into(start.cells(), goal, {}, 10);
  EXPECT_FALSE(o.moves.has_value());
  EXPECT_GE(o.partial.size(), 10U);
  EXPECT_NE(o.note.find("the move cap"), std::string::npos) << o.note;
  EXPECT_EQ(replay_problem(start, o.partial), "");
}

TEST(Gather, AGoalAlreadyReachedNeedsNoMove) {
  const Configuration start = random_start(40, 2, false);
  const detail::SearchOutcome o = detail::gather_into(start.cells(), start.cells(), {}, 1'000'000);
  ASSERT_TRUE(o.moves.has_value()) << o.note;
  EXPECT_TRUE(o.moves->empty());
}

// The issue-21 target on the bench's first 300-module instance: plan() (the portfolio, goal as given) answers
// with the gathering, in fewer moves than the method that computed the goal, and the answer is checked.
TEST(Gather, PortfolioBeatsTheMethodOnItsOwnCompaction) {
  const Configuration start = random_start(300, 1, false);
  const planning::Compaction c = planning::compact(start);
  const planning::PlanResult r = planning::plan(start, c.final_configuration);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_TRUE(r.plan.verified);
  EXPECT_EQ(r.answered_by, "gather");
  EXPECT_LT(r.plan.moves.size(), c.plan.moves.size());
  const bool recorded = std::any_of(r.attempts.begin(), r.attempts.end(), [](const planning::PlanAttempt& a) {
    return a.name == "gather" && a.outcome == planning::Status::solved;
  });
  EXPECT_TRUE(recorded);
}

}  // namespace
