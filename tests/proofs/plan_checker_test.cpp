// SPDX-License-Identifier: BSD-3-Clause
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
// GCC 12 false positive: -Wmaybe-uninitialized inside libstdc++'s std::string when ModuleLabel's
// std::variant<std::uint64_t, std::string> move assignment is inlined here (see graph/src/generators.cpp).
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
Configuration labelled(const std::vector<Cell>& c, const std::vector<std::vector<std::string>>& functions) {
  std::vector<mrs::graph::Module> modules(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    modules[i].label = mrs::graph::ModuleLabel(static_cast<std::uint64_t>(i));
    modules[i].cell = c[i];
    if (i < functions.size()) modules[i].functions = mrs::graph::FunctionSet(functions[i]);
  }
  return Configuration::from_design(mrs::graph::Design::with_face_links("l", std::move(modules)));
}
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12
#pragma GCC diagnostic pop
#endif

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

// Each illegal-move case below breaks exactly one of check_plan's rules (the others hold: the module exists and
// is at its origin, the target is empty, the move is geometrically legal, the others stay connected without the
// mover, the goal is what the move would give) and asserts that the checker names that rule. A legal move always
// ends touching a support or pivot, so "disconnected after the move" cannot be broken alone and has no case.

TEST(PlanChecker, RejectsASlideWithoutSupport) {
  // Module 0 is a leaf at (0,0,0) hanging from (-1,0,0); it slides to (0,1,0), next to (0,1,1), but no side of
  // the slide has both supports: -x has (-1,0,0) but not (-1,1,0); +z has (0,1,1) but not (0,0,1).
  const auto start = cells({{0, 0, 0}, {-1, 0, 0}, {-1, 0, 1}, {-1, 1, 1}, {0, 1, 1}});
  const auto goal = cells({{0, 1, 0}, {-1, 0, 0}, {-1, 0, 1}, {-1, 1, 1}, {0, 1, 1}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_plan(start, goal, steps);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_step, std::optional<std::size_t>{0});
  EXPECT_NE(r.reason.find("no legal slide from (0, 0, 0) to (0, 1, 0)"), std::string::npos) << r.reason;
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
  // (1,1,0) is reachable from (0,0,0) only by a convex transition, and both of its corners (1,0,0) and (0,1,0)
  // are full. The corners are joined over the top ((1,0,1) (1,1,1) (0,1,1)), so module 0 is no articulation
  // point, and at (1,1,0) it would touch three modules.
  const std::vector<Cell> rest{{1, 0, 0}, {0, 1, 0}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  std::vector<Cell> before{{0, 0, 0}};
  std::vector<Cell> after{{1, 1, 0}};
  before.insert(before.end(), rest.begin(), rest.end());
  after.insert(after.end(), rest.begin(), rest.end());
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {1, 1, 0}, StepKind::convex}};
  const auto r = check_plan(cells(before), cells(after), steps);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_step, std::optional<std::size_t>{0});
  EXPECT_NE(r.reason.find("no legal convex transition from (0, 0, 0) to (1, 1, 0)"), std::string::npos) << r.reason;
  // The control: with the corner (0,1,0) empty (and the top still joining everything) the same move is legal.
  const std::vector<Cell> open_before{{0, 0, 0}, {1, 0, 0}, {1, 0, 1}, {1, 1, 1}};
  const std::vector<Cell> open_after{{1, 1, 0}, {1, 0, 0}, {1, 0, 1}, {1, 1, 1}};
  EXPECT_TRUE(check_plan(cells(open_before), cells(open_after), steps).ok);
}

TEST(PlanChecker, RejectsMovingAnArticulationPoint) {
  // A U: (1,0,0) is the bottom middle, the only link between the two arms. Its slide to (1,1,0) along the
  // supports (0,0,0)-(0,1,0) is geometrically legal, the target is empty, and at (1,1,0) it would join both
  // arms again: only the articulation rule is broken.
  const auto u = cells({{0, 1, 0}, {0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {2, 1, 0}});
  const auto goal = cells({{0, 1, 0}, {0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {2, 1, 0}});
  const std::vector<PlanStep> steps{{ModuleId{2}, {1, 0, 0}, {1, 1, 0}, StepKind::slide}};
  const auto r = check_plan(u, goal, steps);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_step, std::optional<std::size_t>{0});
  EXPECT_NE(r.reason.find("the other modules are disconnected without the moving module at (1, 0, 0)"),
            std::string::npos)
      << r.reason;
}

TEST(PlanChecker, RejectsAnOccupiedTarget) {
  // A 2x2 square: module 0 at (0,0,0) "slides" onto (1,0,0) along the supports (0,1,0)-(1,1,0); no module of a
  // square is an articulation point; only the target is wrong.
  const auto start = cells({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {1, 0, 0}, StepKind::slide}};
  const auto r = check_plan(start, start, steps);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_step, std::optional<std::size_t>{0});
  EXPECT_NE(r.reason.find("target (1, 0, 0) is occupied"), std::string::npos) << r.reason;
}

TEST(PlanChecker, RejectsAWrongOrigin) {
  // The legal slide of AcceptsALegalSlide, with the wrong origin stated.
  const auto start = cells(kL);
  const std::vector<PlanStep> steps{{ModuleId{0}, {5, 0, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_plan(start, cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}}), steps);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_step, std::optional<std::size_t>{0});
  EXPECT_NE(r.reason.find("not at the stated origin"), std::string::npos) << r.reason;
}

TEST(PlanChecker, RejectsAModuleThatDoesNotExist) {
  const auto start = cells(kL);
  const std::vector<PlanStep> steps{{ModuleId{3}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_plan(start, cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}}), steps);
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.failed_step, std::optional<std::size_t>{0});
  EXPECT_NE(r.reason.find("module id 3 does not exist"), std::string::npos) << r.reason;
}

TEST(PlanChecker, RejectsAFinalConfigurationOtherThanTheGoal) {
  const auto start = cells(kL);
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  const auto r = check_plan(start, goal, {});
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.failed_step.has_value());
  EXPECT_NE(r.reason.find("misses 1 goal cells"), std::string::npos) << r.reason;
}

TEST(PlanChecker, RejectsWrongActionCounts) {
  const auto start = cells(kL);
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  const auto wrong = check_plan(start, goal, steps, std::vector<std::size_t>{0, 1, 0});
  EXPECT_FALSE(wrong.ok);
  EXPECT_NE(wrong.reason.find("module 0 is stated to make 0 moves but makes 1"), std::string::npos) << wrong.reason;
  const auto short_list = check_plan(start, goal, steps, std::vector<std::size_t>{1, 0});
  EXPECT_FALSE(short_list.ok);
  EXPECT_NE(short_list.reason.find("action counts name 2 modules"), std::string::npos) << short_list.reason;
}

TEST(PlanChecker, RejectsAStatedKindThatDoesNotMatchTheMove) {
  const auto start = cells(kL);
  const auto goal = cells({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::convex}};
  const auto r = check_plan(start, goal, steps);
  EXPECT_FALSE(r.ok);
  EXPECT_NE(r.reason.find("no legal convex transition"), std::string::npos) << r.reason;
}

TEST(PlanChecker, RejectsDifferentModuleCounts) {
  EXPECT_FALSE(check_plan(cells(kL), cells({{0, 0, 0}, {1, 0, 0}}), {}).ok);
}

// The labelled check (docs/design/planning.md): an L whose corner module 0 has `sense`; the goal wants `sense` at
// (0,1,0). Module 0 slides there: accepted. A plain module on the sense cell instead: rejected with the reason.
TEST(PlanChecker, LabelledAcceptsTheSenseModuleOnTheSenseCell) {
  const auto start = labelled(kL, {{"sense"}, {}, {}});
  const auto goal = labelled({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}}, {{"sense"}, {}, {}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  const auto r = check_plan(start, goal, mrs::graph::Pose{}, {ModuleId{0}, ModuleId{1}, ModuleId{2}}, steps,
                            std::vector<std::size_t>{1, 0, 0});
  EXPECT_TRUE(r.ok) << r.reason;
}

TEST(PlanChecker, LabelledRejectsAPlainModuleEndingOnASenseCell) {
  // Same cells, but the sense module is module 2 (at (1,1,0)); module 0 (plain) ends on the sense cell.
  const auto start = labelled(kL, {{}, {}, {"sense"}});
  const auto goal = labelled({{0, 1, 0}, {1, 0, 0}, {1, 1, 0}}, {{"sense"}, {}, {}});
  const std::vector<PlanStep> steps{{ModuleId{0}, {0, 0, 0}, {0, 1, 0}, StepKind::slide}};
  // The honest assignment (goal 0 <- module 0) fails the function check.
  const auto r = check_plan(start, goal, mrs::graph::Pose{}, {ModuleId{0}, ModuleId{1}, ModuleId{2}}, steps);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.failed_step.has_value());
  EXPECT_NE(r.reason.find("goal module 0 needs functions [sense] but module 0 with [] ends on its cell"),
            std::string::npos)
      << r.reason;
  // Claiming the sense module took the sense cell fails the cell check: module 2 ends on (1,1,0).
  const auto lie = check_plan(start, goal, mrs::graph::Pose{}, {ModuleId{2}, ModuleId{1}, ModuleId{0}}, steps);
  EXPECT_FALSE(lie.ok);
  EXPECT_NE(lie.reason.find("is assigned module 2, which ends on (1, 1, 0)"), std::string::npos) << lie.reason;
  // The unlabelled check cannot see either problem.
  EXPECT_TRUE(check_plan(start, goal, steps).ok);
}

TEST(PlanChecker, LabelledChecksThePlacementAndTheAssignment) {
  const auto start = labelled(kL, {{"sense"}, {}, {}});
  // The goal as designed sits elsewhere, rotated by a quarter turn about z and translated back onto the start.
  mrs::graph::Pose quarter;
  quarter.rotation.m = {{{0, -1, 0}, {1, 0, 0}, {0, 0, 1}}};
  quarter.translation = {0, 0, 0};
  // Goal cells g with quarter.apply(g) = the start's cells: (0,0,0) <- (0,0,0), (1,0,0) <- (0,-1,0),
  // (1,1,0) <- (1,-1,0).
  const auto goal = labelled({{0, 0, 0}, {0, -1, 0}, {1, -1, 0}}, {{"sense"}, {}, {}});
  const std::vector<ModuleId> same{ModuleId{0}, ModuleId{1}, ModuleId{2}};
  EXPECT_TRUE(check_plan(start, goal, quarter, same, {}).ok);
  EXPECT_FALSE(check_plan(start, goal, mrs::graph::Pose{}, same, {}).ok);  // not placed: cells differ
  mrs::graph::Pose mirror;
  mirror.rotation.m = {{{-1, 0, 0}, {0, 1, 0}, {0, 0, 1}}};  // determinant -1: not a rotation
  EXPECT_NE(check_plan(start, goal, mirror, same, {}).reason.find("not a proper lattice rotation"), std::string::npos);
  EXPECT_NE(
      check_plan(start, goal, quarter, {ModuleId{0}, ModuleId{0}, ModuleId{2}}, {}).reason.find("two goal modules"),
      std::string::npos);
  EXPECT_FALSE(check_plan(start, goal, quarter, {ModuleId{0}, ModuleId{1}}, {}).ok);
}

// --- The checker against a brute-force oracle -------------------------------------------------------------------
// The checker decides articulation locally when it can and by a full search otherwise; the oracle below applies
// docs/design/moves.md's definitions literally (breadth-first search over the whole set for every question), on random
// small configurations and random step sequences, legal or not. Both must reject the same first step.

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

// --- Mutation properties ------------------------------------------------------------------------------------------
// A random legal plan (every step chosen among the moves the oracle above allows) is accepted; the same plan with
// one step altered in one way is rejected at that step, for the rule the alteration breaks. Alterations are
// chosen so that the checker's earlier rules still hold at that step (it checks, in order: the module exists,
// it is at the origin, the target is empty, the move is legal, the mover is no articulation point).

struct LegalPlan {
  std::vector<Cell> start;  // per module
  std::vector<PlanStep> steps;
  std::vector<std::vector<Cell>> before;  // before[k]: every module's cell before step k
  std::vector<Cell> final_cells;
  std::vector<std::size_t> actions;
};

LegalPlan gen_legal_plan() {
  const std::vector<Cell> units{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  std::vector<Cell> grown{{0, 0, 0}};
  const auto size = *rc::gen::inRange<std::size_t>(2, 10);
  while (grown.size() < size) {  // every draw adds a cell: pick one of the free face neighbours
    std::vector<Cell> free;
    for (const Cell c : grown) {
      for (const Cell d : units) {
        if (std::find(grown.begin(), grown.end(), c + d) == grown.end() &&
            std::find(free.begin(), free.end(), c + d) == free.end()) {
          free.push_back(c + d);
        }
      }
    }
    grown.push_back(free[*rc::gen::inRange<std::size_t>(0, free.size())]);
  }
  LegalPlan plan;
  plan.start = grown;
  plan.actions.assign(grown.size(), 0);
  std::vector<Cell> where = grown;
  const auto length = *rc::gen::inRange<std::size_t>(1, 10);
  for (std::size_t k = 0; k < length; ++k) {
    const std::set<Cell> now(where.begin(), where.end());
    std::vector<PlanStep> legal;
    for (std::size_t m = 0; m < where.size(); ++m) {
      for (const Cell d : units) {
        if (oracle_valid(now, where[m], where[m] + d, StepKind::slide)) {
          legal.push_back({ModuleId{static_cast<std::uint32_t>(m)}, where[m], where[m] + d, StepKind::slide});
        }
        for (const Cell n : units) {
          const Cell to = where[m] + d + n;
          if (d.x * n.x + d.y * n.y + d.z * n.z == 0 && !(d == n) &&
              oracle_valid(now, where[m], to, StepKind::convex) &&
              std::none_of(legal.begin(), legal.end(), [&](const PlanStep& s) {
                return s.module.index() == m && s.to == to && s.kind == StepKind::convex;
              })) {
            legal.push_back({ModuleId{static_cast<std::uint32_t>(m)}, where[m], to, StepKind::convex});
          }
        }
      }
    }
    if (legal.empty()) break;
    const PlanStep step = legal[*rc::gen::inRange<std::size_t>(0, legal.size())];
    plan.before.push_back(where);
    plan.steps.push_back(step);
    where[step.module.index()] = step.to;
    ++plan.actions[step.module.index()];
  }
  plan.final_cells = where;
  return plan;
}

RC_GTEST_PROP(PlanCheckerMutations, ARandomLegalPlanIsAccepted, ()) {
  const LegalPlan plan = gen_legal_plan();
  const auto r = check_plan(cells(plan.start), cells(plan.final_cells), plan.steps, plan.actions);
  RC_ASSERT(r.ok);
}

RC_GTEST_PROP(PlanCheckerMutations, OneAlteredStepIsRejectedAtThatStepForTheRuleItBreaks, ()) {
  const LegalPlan plan = gen_legal_plan();
  RC_PRE(!plan.steps.empty());
  const auto k = *rc::gen::inRange<std::size_t>(0, plan.steps.size());
  std::vector<PlanStep> steps = plan.steps;
  PlanStep& s = steps[k];
  const std::vector<Cell>& where = plan.before[k];
  const std::set<Cell> occupied(where.begin(), where.end());
  std::string expected;
  switch (*rc::gen::element(0, 1, 2, 3, 4)) {  // element: uniform, where inRange favours small values
    case 0:                                    // a module id that does not exist
      s.module = ModuleId{static_cast<std::uint32_t>(where.size() + *rc::gen::inRange<std::size_t>(0, 3))};
      expected = "does not exist";
      break;
    case 1: {  // another origin than where the module is
      const Cell shift{*rc::gen::inRange(1, 4), *rc::gen::inRange(-3, 4), *rc::gen::inRange(-3, 4)};
      s.from = s.from + shift;
      expected = "not at the stated origin";
      break;
    }
    case 2: {  // a target some other module stands on
      std::vector<Cell> others;
      for (std::size_t i = 0; i < where.size(); ++i) {
        if (i != s.module.index()) others.push_back(where[i]);
      }
      s.to = others[*rc::gen::inRange<std::size_t>(0, others.size())];
      expected = "is occupied";
      break;
    }
    case 3:  // the other kind: a slide's target is one unit away, a convex transition's is diagonal
      s.kind = s.kind == StepKind::slide ? StepKind::convex : StepKind::slide;
      expected = s.kind == StepKind::slide ? "no legal slide" : "no legal convex transition";
      break;
    default: {  // an empty target that no single move reaches (two or more cells along one axis further)
      const int far = *rc::gen::inRange(2, 5);
      const Cell axis = std::vector<Cell>{{1, 0, 0}, {0, 1, 0}, {0, 0, 1}}[*rc::gen::inRange<std::size_t>(0, 3)];
      Cell to = s.from + Cell{axis.x * far, axis.y * far, axis.z * far};
      while (occupied.contains(to)) to = to + axis;
      s.to = to;
      expected = "no legal";
      break;
    }
  }
  RC_TAG(expected);
  // The goal is what the original plan builds: only the altered step is wrong.
  const auto r = check_plan(cells(plan.start), cells(plan.final_cells), steps, plan.actions);
  RC_ASSERT(!r.ok);
  RC_ASSERT(r.failed_step == std::optional<std::size_t>{k});
  RC_ASSERT(r.reason.find(expected) != std::string::npos);
}

RC_GTEST_PROP(PlanCheckerMutations, AWrongActionCountOrAMissingLastStepIsRejectedForThePlan, ()) {
  const LegalPlan plan = gen_legal_plan();
  RC_PRE(!plan.steps.empty());
  const auto start = cells(plan.start);
  const auto goal = cells(plan.final_cells);
  if (*rc::gen::arbitrary<bool>()) {
    std::vector<std::size_t> actions = plan.actions;
    actions[*rc::gen::inRange<std::size_t>(0, actions.size())] += *rc::gen::inRange<std::size_t>(1, 3);
    const auto r = check_plan(start, goal, plan.steps, actions);
    RC_ASSERT(!r.ok);
    RC_ASSERT(!r.failed_step.has_value());
    RC_ASSERT(r.reason.find("is stated to make") != std::string::npos);
  } else {
    // Every step moves a module from a full cell to an empty one, so without the last one a goal cell is missed.
    std::vector<PlanStep> steps = plan.steps;
    steps.pop_back();
    const auto r = check_plan(start, goal, steps);
    RC_ASSERT(!r.ok);
    RC_ASSERT(!r.failed_step.has_value());
    RC_ASSERT(r.reason.find("misses") != std::string::npos);
  }
}

}  // namespace
