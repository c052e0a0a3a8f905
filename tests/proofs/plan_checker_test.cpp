#include "mrs/proofs/plan_checker.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <set>

#include <string>
#include <vector>

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
using mrs::graph::ModuleId;
using mrs::proofs::check_plan;
using mrs::proofs::PlanStep;
using mrs::proofs::StepKind;

Configuration cells(const std::vector<Cell>& c) { return Configuration::from_cells("c", c); }

// Cells with functions per module (face links).
Configuration labelled(const std::vector<Cell>& c, const std::vector<std::vector<std::string>>& functions) {
  std::vector<mrs::graph::Module> modules(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    modules[i].label = mrs::graph::ModuleLabel(static_cast<std::uint64_t>(i));
    modules[i].cell = c[i];
    if (i < functions.size()) modules[i].functions = mrs::graph::FunctionSet(functions[i]);
  }
  return Configuration::from_design(mrs::graph::Design::with_face_links("l", std::move(modules)));
}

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

// The labelled check (SPEC §5): an L whose corner module 0 has `sense`; the goal wants `sense` at (0,1,0).
// Module 0 slides there: accepted. A plain module on the sense cell instead: rejected with the reason.
TEST(PlanChecker, LabelledAcceptsTheSenseModuleOnTheSenseCell) {
  const auto start = labelled(kL, {{"sense"}, {}, {}});
  const auto goal = labelled({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}}, {{"sense"}, {}, {}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_plan(start, goal, mrs::graph::Placement{}, {ModuleId{0}, ModuleId{1}, ModuleId{2}}, steps,
                            std::vector<std::size_t>{1, 0, 0});
  EXPECT_TRUE(r.ok) << r.reason;
}

TEST(PlanChecker, LabelledRejectsAPlainModuleEndingOnASenseCell) {
  // Same cells, but the sense module is module 2 (at (1,1,0)); module 0 (plain) ends on the sense cell.
  const auto start = labelled(kL, {{}, {}, {"sense"}});
  const auto goal = labelled({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}}, {{"sense"}, {}, {}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  // The honest assignment (goal 0 <- module 0) fails the function check.
  const auto r = check_plan(start, goal, mrs::graph::Placement{}, {ModuleId{0}, ModuleId{1}, ModuleId{2}}, steps);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.failed_step.has_value());
  EXPECT_NE(r.reason.find("goal module 0 needs functions [sense] but module 0 with [] ends on its cell"),
            std::string::npos)
      << r.reason;
  // Claiming the sense module took the sense cell fails the cell check: module 2 ends on (1,1,0).
  const auto lie = check_plan(start, goal, mrs::graph::Placement{}, {ModuleId{2}, ModuleId{1}, ModuleId{0}}, steps);
  EXPECT_FALSE(lie.ok);
  EXPECT_NE(lie.reason.find("is assigned module 2, which ends on (1, 1, 0)"), std::string::npos) << lie.reason;
  // The unlabelled check cannot see either problem.
  EXPECT_TRUE(check_plan(start, goal, steps).ok);
}

TEST(PlanChecker, LabelledChecksThePlacementAndTheAssignment) {
  const auto start = labelled(kL, {{"sense"}, {}, {}});
  // The goal as designed sits elsewhere, rotated by a quarter turn about z and translated back onto the start.
  mrs::graph::Placement quarter;
  quarter.rotation.m = {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  quarter.translation = {0, 0, 0};
  // Goal cells g with quarter.apply(g) = the start's cells: (0,0,0) <- (0,0,0), (1,0,0) <- (0,-1,0),
  // (1,1,0) <- (1,-1,0).
  const auto goal = labelled({{0, 0, 0}, {0, -1, 0}, {1, -1, 0}}, {{"sense"}, {}, {}});
  const std::vector<ModuleId> same{ModuleId{0}, ModuleId{1}, ModuleId{2}};
  EXPECT_TRUE(check_plan(start, goal, quarter, same, {}).ok);
  EXPECT_FALSE(check_plan(start, goal, mrs::graph::Placement{}, same, {}).ok);  // not placed: cells differ
  mrs::graph::Placement mirror;
  mirror.rotation.m = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // determinant -1: not a rotation
  EXPECT_NE(check_plan(start, goal, mirror, same, {}).reason.find("not a proper lattice rotation"), std::string::npos);
  EXPECT_NE(check_plan(start, goal, quarter, {ModuleId{0}, ModuleId{0}, ModuleId{2}}, {}).reason.find("two goal modules"),
            std::string::npos);
  EXPECT_FALSE(check_plan(start, goal, quarter, {ModuleId{0}, ModuleId{1}}, {}).ok);
}

// --- The checker against a brute-force oracle -------------------------------------------------------------------
// The checker decides articulation locally when it can and by a full search otherwise; the oracle below applies
// SPEC §5's definitions literally (breadth-first search over the whole set for every question), on random small
// configurations and random step sequences, legal or not. Both must reject the same first step.

bool oracle_connected(const std::set<Cell>& cells) {
  if (cells.empty()) return true;
  std::set<Cell> seen{*cells.begin()};
  std::vector<Cell> stack{*cells.begin()};
  const std::vector<Cell> units{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    for (const Cell d : units) {
      const Cell n = c + d;
      if (cells.contains(n) && seen.insert(n).second) stack.push_back(n);
    }
  }
  return seen.size() == cells.size();
}

// Whether the step is valid on `cells` by the definitions (the mover never supports itself).
bool oracle_valid(const std::set<Cell>& cells, Cell from, Cell to, StepKind kind) {
  if (!cells.contains(from) || cells.contains(to)) return false;
  std::set<Cell> rest = cells;
  rest.erase(from);
  const std::vector<Cell> units{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const auto dot = [](Cell a, Cell b) { return a.x * b.x + a.y * b.y + a.z * b.z; };
  bool legal = false;
  for (const Cell d : units) {
    for (const Cell n : units) {
      if (dot(d, n) != 0) continue;
      if (kind == StepKind::slide && to == from + d && rest.contains(from + n) && rest.contains(to + n)) legal = true;
      if (kind == StepKind::convex && to == from + d + n && rest.contains(from + n) && !rest.contains(from + d)) {
        legal = true;
      }
    }
  }
  if (!legal || !oracle_connected(rest)) return false;
  rest.insert(to);
  return oracle_connected(rest);
}

RC_GTEST_PROP(PlanChecker, AgreesWithABruteForceOracleOnRandomStepSequences, ()) {
  // Grown from one cell, each draw adding a face neighbour of a cell already in (a fixed number of draws, so
  // that shrinking cannot loop).
  std::vector<Cell> grown{{1, 1, 1}};
  const std::vector<Cell> units{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const auto draws = *rc::gen::inRange<std::size_t>(1, 16);
  for (std::size_t i = 0; i < draws; ++i) {
    const Cell c = grown[*rc::gen::inRange<std::size_t>(0, grown.size())] + units[*rc::gen::inRange<std::size_t>(0, 6)];
    if (std::find(grown.begin(), grown.end(), c) == grown.end()) grown.push_back(c);
  }
  std::set<Cell> cells(grown.begin(), grown.end());
  RC_PRE(cells.size() >= 2);
  std::vector<Cell> start_cells(cells.begin(), cells.end());
  const auto start = Configuration::from_cells("s", start_cells);
  // Steps: mostly legal moves per the oracle (so that sequences get long), sometimes any neighbour cell.
  std::vector<Cell> where = start_cells;
  std::set<Cell> now = cells;
  std::vector<PlanStep> steps;
  std::optional<std::size_t> first_bad;
  const auto length = *rc::gen::inRange<std::size_t>(1, 12);
  for (std::size_t k = 0; k < length && !first_bad; ++k) {
    const auto m = *rc::gen::inRange<std::size_t>(0, where.size());
    const Cell d{*rc::gen::inRange(-1, 2), *rc::gen::inRange(-1, 2), *rc::gen::inRange(-1, 2)};
    const int l1 = std::abs(d.x) + std::abs(d.y) + std::abs(d.z);
    if (l1 == 0 || l1 == 3) continue;
    const StepKind kind = l1 == 1 ? StepKind::slide : StepKind::convex;
    const Cell to = where[m] + d;
    const bool valid = oracle_valid(now, where[m], to, kind);
    if (!valid && *rc::gen::inRange(0, 4) != 0) continue;  // keep a quarter of the invalid ones
    steps.push_back({ModuleId{static_cast<std::uint32_t>(m)}, where[m], to, kind});
    if (!valid) {
      first_bad = steps.size() - 1;
      break;
    }
    now.erase(where[m]);
    now.insert(to);
    where[m] = to;
  }
  const auto goal = Configuration::from_cells("g", std::vector<Cell>(now.begin(), now.end()));
  const auto r = check_plan(start, goal, steps);
  if (first_bad) {
    RC_ASSERT(!r.ok);
    RC_ASSERT(r.failed_step == first_bad);
  } else {
    RC_ASSERT(r.ok);
  }
}

}  // namespace
