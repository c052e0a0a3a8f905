// SPDX-License-Identifier: BSD-3-Clause
#include "mrs/proofs/step_checker.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <string>
#include <vector>

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
using mrs::graph::ModuleId;
using mrs::proofs::check_steps;
using mrs::proofs::PlanStep;
using mrs::proofs::StepKind;

Configuration cells(const std::vector<Cell>& c) { return Configuration::from_cells("c", c); }

bool mentions(const std::string& reason, const std::string& what) { return reason.find(what) != std::string::npos; }

// A floor x = 0..3 (y = 0) with a module on each end (y = 1): modules 4 and 5.
const std::vector<Cell> kFloor{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {0, 1, 0}, {3, 1, 0}};

TEST(StepChecker, AcceptsTwoSlidesAlongTheFloorAtOnce) {
  const std::vector<PlanStep> moves{{ModuleId{4}, {0, 1, 0}, {1, 1, 0}, StepKind::slide},
                                    {ModuleId{5}, {3, 1, 0}, {2, 1, 0}, StepKind::slide}};
  const auto r = check_steps(cells(kFloor), moves, {{0, 1}});
  EXPECT_TRUE(r.ok) << r.reason;
}

TEST(StepChecker, AcceptsOneMoveAStepOfALegalPlan) {
  const std::vector<PlanStep> moves{{ModuleId{4}, {0, 1, 0}, {1, 1, 0}, StepKind::slide},
                                    {ModuleId{5}, {3, 1, 0}, {2, 1, 0}, StepKind::slide}};
  const auto r = check_steps(cells(kFloor), moves, {{1}, {0}});
  EXPECT_TRUE(r.ok) << r.reason;
}

TEST(StepChecker, RejectsTwoMovesIntoOneCell) {
  // Floor of three, a module on each end, both sliding onto the middle.
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {0, 1, 0}, {2, 1, 0}});
  const std::vector<PlanStep> moves{{ModuleId{3}, {0, 1, 0}, {1, 1, 0}, StepKind::slide},
                                    {ModuleId{4}, {2, 1, 0}, {1, 1, 0}, StepKind::slide}};
  const auto r = check_steps(start, moves, {{0, 1}});
  ASSERT_FALSE(r.ok);
  EXPECT_EQ(r.failed_step, 0U);
  EXPECT_TRUE(mentions(r.reason, "both use cell (1, 1, 0)")) << r.reason;
  // Each alone is legal: one after the other is accepted.
  EXPECT_TRUE(check_steps(start, {moves[0]}, {{0}}).ok);
}

TEST(StepChecker, RejectsAMoveIntoTheCornerOfAConvexTransition) {
  // Module 3 on (1,2,0) rolls over the pivot (0,2,0) to (0,3,0) through the corner (1,3,0); module 4 on (2,3,0)
  // slides into that corner along the static row z = 1 ((2,3,1)-(1,3,1)). Each alone is legal; together the
  // corner is shared.
  const auto start = cells({{0, 0, 0},
                            {0, 1, 0},
                            {0, 2, 0},
                            {1, 2, 0},
                            {2, 3, 0},
                            {2, 2, 0},
                            {1, 1, 0},
                            {2, 1, 0},
                            {1, 3, 1},
                            {2, 3, 1},
                            {2, 2, 1}});
  const std::vector<PlanStep> moves{{ModuleId{3}, {1, 2, 0}, {0, 3, 0}, StepKind::convex},
                                    {ModuleId{4}, {2, 3, 0}, {1, 3, 0}, StepKind::slide}};
  const auto roll = check_steps(start, {moves[0]}, {{0}});
  const auto slide = check_steps(start, {moves[1]}, {{0}});
  EXPECT_TRUE(roll.ok) << roll.reason;
  EXPECT_TRUE(slide.ok) << slide.reason;
  const auto r = check_steps(start, moves, {{0, 1}});
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r.reason, "both use cell (1, 3, 0)")) << r.reason;
}

TEST(StepChecker, RejectsASlideWhoseSupportMovesInTheSameStep) {
  // A floor x = 0..3 at y = 0 with a bridge x = 0..2 above it at z = 1, and module 7 on (0,1,0). Module 7 slides
  // to (1,1,0) along (0,0,0)-(1,0,0) (its only supports); module 1 on (1,0,0) rolls over (2,0,0) to (2,-1,0).
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {0, 0, 1}, {1, 0, 1}, {2, 0, 1}, {0, 1, 0}});
  const PlanStep slide{ModuleId{7}, {0, 1, 0}, {1, 1, 0}, StepKind::slide};
  const PlanStep roll{ModuleId{1}, {1, 0, 0}, {2, -1, 0}, StepKind::convex};
  ASSERT_TRUE(check_steps(start, {slide}, {{0}}).ok);
  ASSERT_TRUE(check_steps(start, {roll}, {{0}}).ok) << check_steps(start, {roll}, {{0}}).reason;
  const auto r = check_steps(start, {roll, slide}, {{0, 1}});
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r.reason, "move 1: no slide")) << r.reason;
  EXPECT_TRUE(mentions(r.reason, "stay in this step")) << r.reason;
}

TEST(StepChecker, RejectsAConvexTransitionWhosePivotMoves) {
  // Module 3 on (0,1,0) rolls over pivot (0,0,0)... the pivot is module 0, which slides away in the same step.
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}});
  const PlanStep roll{ModuleId{3}, {0, 1, 0}, {-1, 0, 0}, StepKind::convex};
  const PlanStep away{ModuleId{0}, {0, 0, 0}, {0, -1, 0}, StepKind::slide};
  ASSERT_TRUE(check_steps(start, {roll}, {{0}}).ok) << check_steps(start, {roll}, {{0}}).reason;
  const auto r = check_steps(start, {roll, away}, {{0, 1}});
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r.reason, "pivot that stays")) << r.reason;
}

TEST(StepChecker, NamesASwap) {
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
  const std::vector<PlanStep> moves{{ModuleId{2}, {0, 1, 0}, {1, 1, 0}, StepKind::slide},
                                    {ModuleId{3}, {1, 1, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_steps(start, moves, {{0, 1}});
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r.reason, "swap")) << r.reason;
}

TEST(StepChecker, RejectsAChainWhereOneMoveEntersTheCellAnotherLeaves) {
  // Modules 4 and 5 on the floor's left: 5 follows 4 into the cell 4 leaves, in the same step.
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const std::vector<PlanStep> moves{{ModuleId{4}, {1, 1, 0}, {2, 1, 0}, StepKind::slide},
                                    {ModuleId{5}, {0, 1, 0}, {1, 1, 0}, StepKind::slide}};
  EXPECT_TRUE(check_steps(start, moves, {{0}, {1}}).ok);
  const auto r = check_steps(start, moves, {{0, 1}});
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r.reason, "both use cell (1, 1, 0)")) << r.reason;
}

TEST(StepChecker, RejectsMovesThatTogetherDisconnectTheModulesThatStay) {
  // A ring of eight around (1,1,0): each of the two middle modules (1,0,0) and (1,2,0) may roll out alone, but not
  // both at once (the ring falls into two arcs).
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {2, 2, 0}, {1, 2, 0}, {0, 2, 0}, {0, 1, 0}});
  const PlanStep low{ModuleId{1}, {1, 0, 0}, {2, -1, 0}, StepKind::convex};
  const PlanStep high{ModuleId{5}, {1, 2, 0}, {2, 3, 0}, StepKind::convex};
  ASSERT_TRUE(check_steps(start, {low}, {{0}}).ok);
  ASSERT_TRUE(check_steps(start, {high}, {{0}}).ok);
  const auto r = check_steps(start, {low, high}, {{0, 1}});
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r.reason, "do not move are disconnected")) << r.reason;
}

TEST(StepChecker, RejectsTwoMovesOfOneModuleInOneStep) {
  const std::vector<PlanStep> moves{{ModuleId{4}, {0, 1, 0}, {1, 1, 0}, StepKind::slide},
                                    {ModuleId{4}, {1, 1, 0}, {2, 1, 0}, StepKind::slide}};
  EXPECT_TRUE(check_steps(cells(kFloor), moves, {{0}, {1}}).ok);
  const auto r = check_steps(cells(kFloor), moves, {{0, 1}});
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r.reason, "two moves in one step")) << r.reason;
}

TEST(StepChecker, RejectsStepListsThatMissRepeatOrInventMoves) {
  const std::vector<PlanStep> moves{{ModuleId{4}, {0, 1, 0}, {1, 1, 0}, StepKind::slide},
                                    {ModuleId{5}, {3, 1, 0}, {2, 1, 0}, StepKind::slide}};
  EXPECT_TRUE(mentions(check_steps(cells(kFloor), moves, {{0}}).reason, "move 1 is in no step"));
  EXPECT_TRUE(mentions(check_steps(cells(kFloor), moves, {{0, 1}, {1}}).reason, "and in step 1"));
  EXPECT_TRUE(mentions(check_steps(cells(kFloor), moves, {{0, 1, 2}}).reason, "names move 2"));
  EXPECT_TRUE(mentions(check_steps(cells(kFloor), moves, {{0, 1}, {}}).reason, "moves no module"));
}

TEST(StepChecker, RejectsStepsThatReorderOneModulesMovesAwayFromTheListedEnd) {
  // Module 4 goes right then back; the steps run "back" first, which starts from the wrong cell.
  const std::vector<PlanStep> moves{{ModuleId{4}, {0, 1, 0}, {1, 1, 0}, StepKind::slide},
                                    {ModuleId{4}, {1, 1, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_steps(cells(kFloor), moves, {{1}, {0}});
  ASSERT_FALSE(r.ok);
  EXPECT_TRUE(mentions(r.reason, "not at the stated origin")) << r.reason;
}

// Property: on a random floor of width w with modules on top, all top modules sliding one cell in the same
// direction at once are accepted exactly when no two of them are adjacent along the row (otherwise one enters the
// cell the other leaves) and none slides off the floor.
RC_GTEST_PROP(StepChecker, SlidesAlongAFloorAreAcceptedExactlyWhenTheirCellsAreDisjoint, ()) {
  const int width = *rc::gen::inRange(3, 12);
  const auto tops = *rc::gen::container<std::vector<bool>>(static_cast<std::size_t>(width), rc::gen::arbitrary<bool>());
  std::vector<Cell> c;
  for (int x = 0; x < width; ++x) c.push_back({x, 0, 0});
  std::vector<PlanStep> moves;
  std::vector<std::size_t> step;
  bool disjoint = true;
  bool supported = true;
  for (int x = 0; x < width; ++x) {
    if (!tops[static_cast<std::size_t>(x)]) continue;
    const auto id = ModuleId{static_cast<std::uint32_t>(c.size())};
    c.push_back({x, 1, 0});
    if (x + 1 < width && tops[static_cast<std::size_t>(x + 1)]) disjoint = false;
    if (x + 1 >= width) supported = false;
    step.push_back(moves.size());
    moves.push_back({id, {x, 1, 0}, {x + 1, 1, 0}, StepKind::slide});
  }
  RC_PRE(!moves.empty());
  const auto r = check_steps(cells(c), moves, {step});
  RC_ASSERT(r.ok == (disjoint && supported));
}

}  // namespace
