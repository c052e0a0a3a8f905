// SPDX-License-Identifier: BSD-3-Clause
// Goals with fewer modules (planning::plan_fewer): every solved answer is re-checked here from the moves alone,
// not from what plan_fewer() reports about itself: the moves replayed on the robot (proofs::check_plan against
// the replayed end), the placed target cells held by the stated modules with their functions, the end connected,
// and the witness re-checked by proofs::check_embedding against the replayed end.
#include "mrs/planning/fewer.hpp"

#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <deque>
#include <set>
#include <string>
#include <tuple>
#include <unordered_map>
#include <unordered_set>

#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/test_support/design_generators.hpp"

namespace {

namespace planning = mrs::planning;
using mrs::graph::Cell;
using mrs::graph::Configuration;
using mrs::graph::ModuleId;

Configuration shape(const std::string& name, std::size_t n) {
  return Configuration::from_design(mrs::graph::make_design(name, n));
}

Configuration polycube(std::size_t n, std::uint64_t seed) {
  return Configuration::from_design(mrs::graph::random_polycube(n, seed));
}

// The first k cells of a breadth-first walk of `c` from its module 0 (connected), moved by `placement`.
Configuration piece_of(const Configuration& c, std::size_t k, const mrs::graph::Pose& placement) {
  std::unordered_set<Cell, mrs::graph::CellHash> all;
  for (const Cell x : c.cells()) all.insert(x);
  std::vector<Cell> order{c.cells().front()};
  std::unordered_set<Cell, mrs::graph::CellHash> seen{order.front()};
  for (std::size_t i = 0; i < order.size() && order.size() < k; ++i) {
    for (const Cell d : mrs::graph::kDirections) {
      const Cell n = order[i] + d;
      if (all.contains(n) && seen.insert(n).second && order.size() < k) order.push_back(n);
    }
  }
  for (Cell& x : order) x = placement.apply(x);
  return Configuration::from_cells("piece", order);
}

// Re-checks a solved answer from its moves; returns what is wrong, or "".
std::string independent_problem(const Configuration& robot, const Configuration& target,
                                const planning::FewerResult& r) {
  if (r.status != planning::Status::solved) return "not solved: " + r.note;
  if (!r.witness) return "no witness";
  std::vector<Cell> where = robot.cells();
  for (const planning::Move& m : r.plan.plan.moves) {
    if (where[m.module.index()] != m.from) return "a move does not start where its module is";
    where[m.module.index()] = m.to;
  }
  std::vector<mrs::graph::Module> modules(robot.design().modules().begin(), robot.design().modules().end());
  for (std::size_t i = 0; i < modules.size(); ++i) modules[i].cell = where[i];
  const Configuration end =
      Configuration::from_design(mrs::graph::Design::with_face_links("replayed", std::move(modules)));
  if (!mrs::graph::is_connected(end.design())) return "the end is not connected";
  const auto check = mrs::proofs::check_plan(robot, end, planning::to_steps(r.plan.plan), r.plan.plan.actions);
  if (!check.ok) return "plan checker: " + check.reason;
  if (r.target_assignment.size() != target.module_count()) return "target assignment of the wrong size";
  std::set<std::uint32_t> holders;
  for (std::size_t i = 0; i < target.module_count(); ++i) {
    const ModuleId t{static_cast<std::uint32_t>(i)};
    const ModuleId h = r.target_assignment[i];
    if (!holders.insert(h.value).second) return "a module holds two target cells";
    if (!r.already_embedded && end.cell(h) != r.placement.apply(target.cell(t))) {
      return "target module " + std::to_string(i) + " is not held on its placed cell";
    }
    if (!target.design().module(t).functions.subset_of(robot.design().module(h).functions)) {
      return "a holder lacks the target module's functions";
    }
  }
  const auto w = mrs::proofs::check_embedding(target.design(), end.design(), *r.witness);
  if (!w.ok) return "embedding checker: " + w.reason;
  if (!r.lower_bound || *r.lower_bound > r.plan.plan.moves.size()) return "the bound exceeds the moves";
  return "";
}

TEST(Fewer, AChairOfThirtyIsFormedInsideAHundredModuleChair) {
  const Configuration robot = shape("chair", 100);
  const Configuration target = shape("table", 30);
  const planning::FewerResult r = planning::plan_fewer(robot, target);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_EQ(independent_problem(robot, target, r), "");
  EXPECT_TRUE(r.witness_checked);
  EXPECT_FALSE(r.already_embedded);
  EXPECT_GE(r.placements_tried, 1U);
  EXPECT_EQ(r.final_configuration.module_count(), 100U);
  EXPECT_LE(r.plan.plan.moves.size(), 2 * *r.lower_bound + 2);
}

TEST(Fewer, APolycubeOfAHundredIsFormedInsideFiveHundred) {
  const Configuration robot = polycube(500, 3);
  const Configuration target = polycube(100, 4);
  const planning::FewerResult r = planning::plan_fewer(robot, target);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_EQ(independent_problem(robot, target, r), "");
}

TEST(Fewer, APieceOfTheRobotRotatedAndMovedAwayNeedsNoMove) {
  const Configuration robot = polycube(60, 7);
  const mrs::graph::Pose away{mrs::graph::lattice_rotations()[5], Cell{40, -7, 3}};
  const Configuration target = piece_of(robot, 20, away);
  const planning::FewerResult r = planning::plan_fewer(robot, target);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_EQ(*r.lower_bound, 0U);
  EXPECT_TRUE(r.plan.plan.moves.empty());
  EXPECT_EQ(independent_problem(robot, target, r), "");
}

TEST(Fewer, AGivenWitnessMeansZeroMovesAndIsReturned) {
  const Configuration robot = polycube(40, 2);
  const Configuration target = piece_of(robot, 12, {});
  std::unordered_map<Cell, ModuleId, mrs::graph::CellHash> at;
  for (std::uint32_t i = 0; i < robot.module_count(); ++i) at.emplace(robot.cell(ModuleId{i}), ModuleId{i});
  std::vector<ModuleId> holder;
  for (const Cell c : target.cells()) holder.push_back(at.at(c));
  planning::PlanParams p;
  p.witness = planning::placement_witness(target, holder);
  const planning::FewerResult r = planning::plan_fewer(robot, target, p);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_TRUE(r.already_embedded);
  EXPECT_TRUE(r.plan.plan.moves.empty());
  EXPECT_EQ(r.witness, p.witness);
  EXPECT_EQ(independent_problem(robot, target, r), "");
}

TEST(Fewer, ARejectedWitnessIsNotTakenForZeroMoves) {
  const Configuration robot = polycube(40, 2);
  const Configuration target = polycube(12, 9);
  planning::PlanParams p;
  std::vector<ModuleId> holder;
  for (std::uint32_t i = 0; i < target.module_count(); ++i) holder.push_back(ModuleId{i});
  p.witness = planning::placement_witness(target, holder);  // module ids, not an embedding of these shapes
  if (mrs::proofs::check_embedding(target.design(), robot.design(), *p.witness).ok) GTEST_SKIP() << "by chance valid";
  const planning::FewerResult r = planning::plan_fewer(robot, target, p);
  EXPECT_FALSE(r.already_embedded);
  EXPECT_NE(r.note.find("rejected"), std::string::npos) << r.note;
  EXPECT_EQ(independent_problem(robot, target, r), "");
}

TEST(Fewer, AFunctionTheRobotLacksIsInfeasibleAndNamed) {
  const Configuration robot = polycube(50, 1);  // no functions
  const Configuration target = shape("chair", 30);
  const planning::FewerResult r = planning::plan_fewer(robot, target);
  EXPECT_EQ(r.status, planning::Status::infeasible);
  EXPECT_NE(r.note.find("short by"), std::string::npos) << r.note;
  EXPECT_FALSE(r.lower_bound.has_value());
}

TEST(Fewer, ATargetLargerThanTheRobotIsAnInputError) {
  EXPECT_THROW((void)planning::plan_fewer(polycube(10, 1), polycube(11, 1)), mrs::InputError);
}

TEST(Fewer, ADisconnectedTargetIsAnInputError) {
  const Configuration target = Configuration::from_cells("apart", {{0, 0, 0}, {2, 0, 0}});
  EXPECT_THROW((void)planning::plan_fewer(polycube(10, 1), target), mrs::InputError);
}

TEST(Fewer, ATargetOfTheRobotsOwnSizeThatFitsNeedsNoMove) {
  const Configuration robot = Configuration::from_cells("r", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}});
  const Configuration target = Configuration::from_cells("t", {{0, 0, 0}, {0, 1, 0}, {0, 2, 0}});
  const planning::FewerResult r = planning::plan_fewer(robot, target);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_EQ(*r.lower_bound, 0U);
  EXPECT_TRUE(r.plan.plan.moves.empty());
  EXPECT_EQ(independent_problem(robot, target, r), "");
}

TEST(Fewer, AnLInAChainOfFourTakesTheOneMoveItsBoundSays) {
  // No placement fits the L into the line: some module must move at least once (the bound is 1), and the end
  // module rolling over its neighbour onto the corner cell does it.
  const Configuration robot = Configuration::from_cells("r", {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}});
  const Configuration target = Configuration::from_cells("t", {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
  const planning::FewerResult r = planning::plan_fewer(robot, target);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_EQ(*r.lower_bound, 1U);
  EXPECT_EQ(r.plan.plan.moves.size(), 1U);
  EXPECT_EQ(independent_problem(robot, target, r), "");
}

RC_GTEST_PROP(Fewer, EveryFewerModulePlanOnRandomPolycubesIsReCheckedFromItsMoves, ()) {
  const auto np = *rc::gen::inRange<std::size_t>(2, 60);
  const auto nb = *rc::gen::inRange<std::size_t>(1, np + 1);
  const Configuration robot = Configuration::from_design(*mrs::test_support::gen_polycube_design(np));
  const Configuration target = Configuration::from_design(*mrs::test_support::gen_polycube_design(nb));
  const planning::FewerResult r = planning::plan_fewer(robot, target);
  RC_ASSERT(r.status == planning::Status::solved);
  RC_ASSERT(independent_problem(robot, target, r) == std::string{});
}

RC_GTEST_PROP(Fewer, TheBoundIsAtMostTheFullSizeBoundOfTheSameHolders, ()) {
  // Metamorphic: the fewer-module bound (over any n_b holders) never exceeds plan()'s bound to the full goal
  // built for it, which fixes the spare cells too.
  const auto np = *rc::gen::inRange<std::size_t>(4, 40);
  const auto nb = *rc::gen::inRange<std::size_t>(1, np);
  const Configuration robot = Configuration::from_design(*mrs::test_support::gen_polycube_design(np));
  const Configuration target = Configuration::from_design(*mrs::test_support::gen_polycube_design(nb));
  const planning::FewerResult r = planning::plan_fewer(robot, target);
  RC_ASSERT(r.status == planning::Status::solved);
  RC_ASSERT(r.plan.lower_bound.has_value());
  RC_ASSERT(*r.lower_bound <= *r.plan.lower_bound);
}

TEST(Fewer, CatalogueRobotsFormSmallerCatalogueDesignsOrNameTheShortFunction) {
  // Functions are hardware: a target cell needs a module with its functions, and a robot of one morphology may
  // lack some. Either answer is checked: solved from its moves, infeasible by the function it names.
  const std::vector<std::tuple<std::string, std::size_t, std::string, std::size_t>> pairs{{"table", 60, "chair", 20},
                                                                                          {"stroller", 80, "wall", 30},
                                                                                          {"wall", 80, "stroller", 30},
                                                                                          {"boat", 60, "snake", 20}};
  // Not here, for time: chair 60 -> table 20 and cane 60 -> chair 20 dead-end the greedy on every full goal and
  // are answered by the portfolio's fallbacks (8 s and 33 s; planning/README.md, "Goals with fewer modules").
  for (const auto& [robot_kind, np, target_kind, nb] : pairs) {
    SCOPED_TRACE(robot_kind + " " + std::to_string(np) + " -> " + target_kind + " " + std::to_string(nb));
    const Configuration robot = shape(robot_kind, np);
    const Configuration target = shape(target_kind, nb);
    const planning::FewerResult r = planning::plan_fewer(robot, target);
    if (r.status == planning::Status::infeasible) {
      EXPECT_NE(r.note.find("short by"), std::string::npos) << r.note;
      continue;
    }
    EXPECT_EQ(independent_problem(robot, target, r), "");
  }
}

TEST(Fewer, PlanUsesAGivenWitnessAsTheAssignmentAndSaysWhenThereIsNone) {
  const Configuration start = shape("table", 30);
  planning::PlanParams p;
  p.assignment = planning::Assignment::embedding;
  const planning::PlanResult without = planning::plan(start, start, p);
  ASSERT_EQ(without.status, planning::Status::solved);
  EXPECT_EQ(without.assignment, planning::Assignment::mincost);
  EXPECT_NE(without.note.find("no embedding witness given"), std::string::npos) << without.note;
  std::vector<ModuleId> identity;
  for (std::uint32_t i = 0; i < start.module_count(); ++i) identity.push_back(ModuleId{i});
  p.witness = planning::placement_witness(start, identity);
  const planning::PlanResult with = planning::plan(start, start, p);
  ASSERT_EQ(with.status, planning::Status::solved);
  EXPECT_EQ(with.assignment, planning::Assignment::embedding);
  EXPECT_TRUE(with.plan.moves.empty());
}

}  // namespace

// Without a time limit the work after the first full goal is bounded by counts, not by the clock: the same pair
// gives the same plan, move for move, however loaded the machine (before, later full goals ran inside a wall-clock
// budget, and a busy machine answered longer plans).
TEST(Fewer, WithoutATimeLimitTheAnswerIsTheSameEveryTime) {
  const Configuration robot = shape("mtran-chair", 100);
  const Configuration target = shape("stroller", 30);
  const planning::FewerResult a = planning::plan_fewer(robot, target);
  const planning::FewerResult b = planning::plan_fewer(robot, target);
  ASSERT_EQ(a.status, planning::Status::solved) << a.note;
  EXPECT_EQ(independent_problem(robot, target, a), "");
  ASSERT_EQ(a.plan.plan.moves.size(), b.plan.plan.moves.size());
  for (std::size_t i = 0; i < a.plan.plan.moves.size(); ++i) {
    EXPECT_EQ(a.plan.plan.moves[i].module, b.plan.plan.moves[i].module) << "move " << i;
    EXPECT_EQ(a.plan.plan.moves[i].to, b.plan.plan.moves[i].to) << "move " << i;
  }
  EXPECT_EQ(a.target_assignment, b.target_assignment);
}
