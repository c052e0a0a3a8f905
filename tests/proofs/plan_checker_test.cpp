#include "mrs/proofs/plan_checker.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
using mrs::graph::ModuleId;
using mrs::proofs::check_plan;
using mrs::proofs::PlanStep;
using mrs::proofs::StepKind;

Configuration cells(const std::vector<Cell>& c) { return Configuration::from_cells("c", c); }

// An L of three: (0,0,0) (1,0,0) (1,1,0).
const std::vector<Cell> kL{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};

TEST(PlanChecker, AcceptsALegalSlide) {
  // A 2x2 square minus one: module at (0,0,0) slides to (0,1,0) along (1,0,0)-(1,1,0).
  const auto start = cells(kL);
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_plan(start, goal, steps, std::vector<std::size_t>{1, 0, 0});
  EXPECT_TRUE(r.ok) << r.reason;
}

TEST(PlanChecker, RejectsASlideWithoutSupport) {
  // A line of two: the end cannot slide sideways, no face to slide along.
  const auto start = cells({{0, 0, 0}, {1, 0, 0}});
  const auto goal = cells({{1, 1, 0}, {1, 0, 0}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_plan(start, goal, steps);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_step, 0U);
}

TEST(PlanChecker, AcceptsAConvexTransitionOverAPivot) {
  // Module 0 at (0,0,0) rolls over the pivot (1,0,0) to (1,1,0) -- a + n = (1,0,0), a + d = (0,1,0) empty.
  const auto start = cells({{0, 0, 0}, {1, 0, 0}});
  const auto goal = cells({{1, 1, 0}, {1, 0, 0}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {1, 1, 0}, StepKind::convex}};
  const auto r = check_plan(start, goal, steps, std::vector<std::size_t>{1, 0});
  EXPECT_TRUE(r.ok) << r.reason;
}

TEST(PlanChecker, RejectsAConvexTransitionThroughAnOccupiedCorner) {
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 2, 0}, {1, 2, 0}});
  const auto goal = cells({{1, 1, 0}, {1, 0, 0}, {0, 1, 0}, {0, 2, 0}, {1, 2, 0}});
  // (1,1,0) is reachable from (0,0,0) only via a convex move whose both corners (1,0,0), (0,1,0) are full.
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {1, 1, 0}, StepKind::convex}};
  EXPECT_FALSE(check_plan(start, goal, steps).ok);
}

TEST(PlanChecker, RejectsMovingAnArticulationPoint) {
  // Line of three along x with a module on top of the middle; the middle one holds the ends together.
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}, {2, 1, 0}});
  // Middle (1,0,0) slides down to (1,-1,0)? Needs supports; instead try sliding it in z: (1,0,1) with supports
  // (0,0,0)/(0,0,1)? Not occupied, so test a legal-looking move of an articulation point: module 0 of a chain.
  const auto chain = cells({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}, {1, 1, 0}, {0, 1, 1}});
  (void)start;
  // In the chain, (1,1,0) links (2,1,0) and nothing else... build a clear case instead: a U shape.
  const auto u = cells({{0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}});
  // (1,0,0) is the bottom middle: removing it splits the U. Sliding it to (1,1,0) along (0,*)? Its supports
  // would be (0,0,0)-(0,1,0) with n = -x: a legal slide geometrically, but it is an articulation point.
  const auto goal = cells({{0, 1, 0}, {0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}});
  const std::vector<PlanStep> steps{{ModuleId{2}, {1, 0, 0}, {1, 1, 0}, StepKind::slide}};
  const auto r = check_plan(u, goal, steps);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("disconnected without"), std::string::npos) << r.reason;
  (void)chain;
}

TEST(PlanChecker, RejectsAnOccupiedTarget) {
  const auto start = cells(kL);
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {1, 0, 0}, StepKind::slide}};
  EXPECT_FALSE(check_plan(start, start, steps).ok);
}

TEST(PlanChecker, RejectsAWrongOrigin) {
  const auto start = cells(kL);
  const std::vector<PlanStep> steps{{ModuleId{0}, {5, 0, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_plan(start, cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}}), steps);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("not at the stated origin"), std::string::npos);
}

TEST(PlanChecker, RejectsAFinalConfigurationOtherThanTheGoal) {
  const auto start = cells(kL);
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  const auto r = check_plan(start, goal, {});
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.failed_step.has_value());
}

TEST(PlanChecker, RejectsWrongActionCounts) {
  const auto start = cells(kL);
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  EXPECT_FALSE(check_plan(start, goal, steps, std::vector<std::size_t>{0, 1, 0}).ok);
  EXPECT_FALSE(check_plan(start, goal, steps, std::vector<std::size_t>{1, 0}).ok);
}

TEST(PlanChecker, RejectsAStatedKindThatDoesNotMatchTheMove) {
  const auto start = cells(kL);
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::convex}};
  EXPECT_FALSE(check_plan(start, goal, steps).ok);
}

TEST(PlanChecker, RejectsDifferentModuleCounts) {
  EXPECT_FALSE(check_plan(cells(kL), cells({{0, 0, 0}, {1, 0, 0}}), {}).ok);
}

}  // namespace
