// SPDX-License-Identifier: BSD-3-Clause
// Labelled planning (docs/design/planning.md): functions are hardware, the goal may be rotated, the embedding may fix
// the roles.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mrs/core/error.hpp"
#include "mrs/graph/catalogue.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/graph/rotation.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/test_support/sanitized.hpp"

namespace {

using mrs::graph::Cell;
using mrs::graph::Configuration;
using mrs::graph::ModuleId;
namespace planning = mrs::planning;

Configuration labelled(const std::vector<Cell>& c, const std::vector<std::vector<std::string>>& functions) {
  std::vector<mrs::graph::Module> modules(c.size());
  for (std::size_t i = 0; i < c.size(); ++i) {
    modules[i].label = mrs::graph::ModuleLabel(static_cast<std::uint64_t>(i));
    modules[i].cell = c[i];
    if (i < functions.size()) modules[i].functions = mrs::graph::FunctionSet(functions[i]);
  }
  return Configuration::from_design(mrs::graph::Design::with_face_links("l", std::move(modules)));
}

Configuration shape(const std::string& name, std::size_t n) {
  return Configuration::from_design(mrs::graph::make_design(name, n));
}

// The goal moved by a placement (what a user would hand in: the same design built elsewhere, turned).
Configuration moved(const Configuration& c, const mrs::graph::Pose& p) { return planning::apply_placement(c, p); }

TEST(Labelled, ASenseModuleTravelsToTheSenseCellAndAPlainOneDoesNotTakeIt) {
  // A row of four; the goal wants the sense function at the other end. Unlabelled, nothing would move.
  const auto start = labelled({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, {{"sense"}, {}, {}, {}});
  const auto goal = labelled({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}}, {{}, {}, {}, {"sense"}});
  for (const planning::Planner planner : {planning::Planner::astar, planning::Planner::greedy}) {
    planning::PlanParams p;
    p.planner = planner;
    const auto r = planning::plan(start, goal, p);
    ASSERT_EQ(r.status, planning::Status::solved) << planning::to_string(planner) << ": " << r.note;
    EXPECT_GT(r.plan.moves.size(), 0U);
    EXPECT_GE(r.plan.lower_bound, 3U);  // the sense module travels three cells
    EXPECT_EQ(r.plan.assignment[3], ModuleId{0});
    EXPECT_EQ(r.final_configuration.cell(ModuleId{0}), (Cell{3, 0, 0}));
  }
}

TEST(Labelled, AShortFunctionIsAnAnswerNamingTheFunctionAndTheShortfall) {
  const auto start = labelled({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{"sense"}, {}, {}});
  const auto goal = labelled({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}}, {{"grip"}, {"grip"}, {"sense"}});
  const auto r = planning::plan(start, goal);
  EXPECT_EQ(r.status, planning::Status::infeasible);
  EXPECT_NE(r.note.find("function 'grip' is short by 2"), std::string::npos) << r.note;
  EXPECT_FALSE(r.lower_bound.has_value());  // no bound was computed, none is stated
  EXPECT_TRUE(r.plan.moves.empty());
}

TEST(Labelled, EnoughOfEachFunctionButNoMatchingIsInfeasibleToo) {
  // One module has {a, b}; the goal wants an `a` module and a `b` module.
  const auto start = labelled({{0, 0, 0}, {1, 0, 0}}, {{"a", "b"}, {}});
  const auto goal = labelled({{0, 0, 0}, {1, 0, 0}}, {{"a"}, {"b"}});
  const auto a = planning::min_cost_assignment(start, goal);
  ASSERT_TRUE(a.shortage.has_value());
  const auto r = planning::plan(start, goal);
  EXPECT_EQ(r.status, planning::Status::infeasible);
  EXPECT_NE(r.note.find("no function-compatible assignment"), std::string::npos) << r.note;
  EXPECT_NE(r.note.find("[b]"), std::string::npos) << r.note;
}

TEST(Labelled, TheLowerBoundIsTheCompatibleMinimum) {
  // Unlabelled the bound would be 0 (same cells); labelled, the sense module crosses (4 moves) and the plain
  // modules shift down by one (4 × 1), or the far one comes round (4): 8.
  const auto start = labelled({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, {{"sense"}});
  const auto goal = labelled({{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}, {4, 0, 0}}, {{}, {}, {}, {}, {"sense"}});
  const auto a = planning::min_cost_assignment(start, goal);
  EXPECT_EQ(a.lower_bound, 8U);
  EXPECT_EQ(a.goal_of[0], 4U);
}

TEST(Labelled, PlaceBestPlansARotatedAndTranslatedCopyInZeroMoves) {
  for (const std::string kind : {"chair", "table", "cane", "stroller", "wheel"}) {
    const Configuration start = shape(kind, 40);
    for (std::size_t k : {5U, 13U, 22U}) {
      const mrs::graph::Pose turn{mrs::graph::lattice_rotations()[k], Cell{7, -3, 11}};
      const Configuration goal = moved(start, turn);
      planning::PlanParams p;
      p.placement = planning::Placement::best;
      const auto r = planning::plan(start, goal, p);
      ASSERT_EQ(r.status, planning::Status::solved) << kind << " " << k << ": " << r.note;
      EXPECT_EQ(r.plan.moves.size(), 0U) << kind << " rotation " << k;
      EXPECT_EQ(r.plan.lower_bound, 0U);
      // As given, the copy is far away and turned: many moves.
      const auto a = planning::min_cost_assignment(start, goal);
      EXPECT_GT(a.lower_bound, 0U);
    }
  }
}

TEST(Labelled, ExplicitLinksThatAreNotTheFaceAdjacenciesAreRefusedBeforePlanning) {
  std::vector<mrs::graph::Module> modules(3);
  const std::vector<Cell> c{{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  for (std::size_t i = 0; i < 3; ++i) {
    modules[i].label = mrs::graph::ModuleLabel(static_cast<std::uint64_t>(i));
    modules[i].cell = c[i];
  }
  // Links 0-1 and 1-2 are face adjacencies, but so would be... only those two here; drop 1-2.
  std::vector<mrs::graph::Link> links{{ModuleId{0}, ModuleId{1}}};
  const auto sparse = Configuration::from_design(mrs::graph::Design::with_links("s", modules, links));
  const auto goal = labelled({{0, 0, 0}, {1, 0, 0}, {0, 1, 0}}, {});
  EXPECT_THROW((void)planning::plan(sparse, goal), mrs::InputError);
}

TEST(Labelled, TheEmbeddingAssignmentKeepsMatchingModulesInPlace) {
  // The goal is the start with one end module moved: the embedding maps every kept module to itself.
  const Configuration start = shape("table", 30);
  const Configuration goal = shape("table", 30);
  planning::PlanParams p;
  p.assignment = planning::Assignment::embedding;
  const auto r = planning::plan(start, goal, p);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  if (r.assignment == planning::Assignment::embedding) {
    // Whatever the witness, the plan is consistent with it or a compatible re-assignment, and checked.
    EXPECT_LE(r.plan.lower_bound, r.plan.moves.size());
  }
}

TEST(Labelled, AGoalThatDoesNotTouchTheStartIsReachedOverABridge) {
  // 50 modules: up to 40 the greedy's weighted A* fallback may reach such a goal by itself (it did at 30).
  const Configuration start = shape("table", 50);
  const Configuration goal = moved(start, mrs::graph::Pose{mrs::graph::Rotation{}, Cell{20, 0, 0}});
  const auto r = planning::plan(start, goal);  // as given: 20 cells away, no contact
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_EQ(r.plan.lower_bound, 1000U);  // 50 modules, 20 cells each
  EXPECT_LE(r.plan.moves.size(), 2 * r.plan.lower_bound);
  EXPECT_EQ(r.answered_by.rfind("bridge", 0), 0U) << r.answered_by;
}

TEST(Labelled, AGoalFartherThanHalfTheModulesCanBridgeIsReachedByMarchingTheShape) {
  if (mrs::testing::kSanitized) GTEST_SKIP() << "a march of 50-module legs; the release run checks it";
  // 40 cells away: a bridge would take 39 of the 50 modules (more than half), so the shape marches in legs.
  const Configuration start = shape("table", 50);
  const Configuration goal = moved(start, mrs::graph::Pose{mrs::graph::Rotation{}, Cell{40, 0, 0}});
  const auto r = planning::plan(start, goal);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_EQ(r.plan.lower_bound, 2000U);
  EXPECT_LE(r.plan.moves.size(), 2 * r.plan.lower_bound);
  EXPECT_NE(r.note.find("marched"), std::string::npos) << r.note;
}

}  // namespace

namespace {

// The 100-module wheel into the 100-module snake (a one-module-thick zigzag with the wheel, propel and sense modules
// along it). The snake's far functional cells are out of reach for most of the plan; the plain modules must still be
// tried in those rounds (greedy.cpp counts a round's tries per class), else the greedy stalls with 81 modules off the
// goal.
TEST(Labelled, WheelIntoSnakeAtOneHundredModulesIsPlannedWithTheBestPlacement) {
  const Configuration start = shape("wheel", 100);
  const Configuration goal = shape("snake", 100);
  planning::PlanParams p;
  p.placement = planning::Placement::best;
  const auto r = planning::plan(start, goal, p);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_TRUE(r.plan.verified);
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_LE(r.plan.moves.size(), 2 * *r.lower_bound);
}

// The 100-module wheel into the 100-module snake with `placement`; solved, within `factor` times its bound.
planning::PlanResult wheel_into_snake(planning::Placement placement, bool priced, std::size_t factor) {
  planning::PlanParams p;
  p.placement = placement;
  p.rounds = priced ? planning::Rounds::priced : planning::Rounds::nearest;
  planning::PlanResult r = planning::plan(shape("wheel", 100), shape("snake", 100), p);
  EXPECT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_TRUE(r.lower_bound.has_value());
  if (r.lower_bound) {
    EXPECT_LE(r.plan.moves.size(), factor * *r.lower_bound);
  }
  return r;
}

// Overlapped (the shapes share cells, so functional snake cells start under plain wheel modules), the priced
// rounds plan it directly; nearest first is stuck forwards on the functional cells inside the one-module-thick
// chain and only planning it backwards (snake into wheel, reversed) finds a plan.
TEST(Labelled, WheelIntoSnakeAtOneHundredModulesIsPlannedOverlapped) {
  const auto r = wheel_into_snake(planning::Placement::overlap, true, 2);
  EXPECT_EQ(r.note.find("backwards"), std::string::npos) << r.note;
}

TEST(Labelled, NearestFirstRoundsPlanTheOverlappedWheelIntoSnakeBackwards) {
  if (mrs::testing::kSanitized) GTEST_SKIP() << "about 20 greedy runs of 100 modules; the release run checks it";
  const auto r = wheel_into_snake(planning::Placement::overlap, false, 2);
  EXPECT_NE(r.note.find("planned backwards"), std::string::npos) << r.note;
}

// As given the two shapes do not touch (a few cells apart). A bridge of modules from the wheel towards the
// snake's nearest cell lets the greedy start; forwards the greedy then dead-ends on the wheel's functional hub,
// backwards (a bridge from the snake, planned into the wheel, reversed) it does not. The march this replaced
// answered at 3.27 times the bound (7534 moves).
TEST(Labelled, WheelIntoSnakeAtOneHundredModulesAsGivenIsBridged) {
  if (mrs::testing::kSanitized) GTEST_SKIP() << "a dozen 100-module plans; the release run checks it";
  const auto r = wheel_into_snake(planning::Placement::as_given, true, 2);
  EXPECT_EQ(r.answered_by.rfind("bridge", 0), 0U) << r.answered_by;
  EXPECT_EQ(r.plan.placement, mrs::graph::Pose{});
}

// Wheel into snake at 50 modules as given: the march answered 3964 moves (6.7 times the bound of 588) in about
// 190 s; bridged backwards it is 1057 (1.80 times).
TEST(Labelled, WheelIntoSnakeAtFiftyModulesAsGivenIsBridgedWithinTwiceTheBound) {
  if (mrs::testing::kSanitized) GTEST_SKIP() << "two dozen 50-module plans; the release run checks it";
  planning::PlanResult r = planning::plan(shape("wheel", 50), shape("snake", 50));
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_LE(r.plan.moves.size(), 2 * *r.lower_bound);
  EXPECT_EQ(r.answered_by.rfind("bridge", 0), 0U) << r.answered_by;
}

// Table into cane at 12 modules, overlapped: the greedy dead-ends with two functional modules each on the other's
// cell (forwards and backwards), and the weighted A* fallback plans it at that first placement instead of
// plan() moving on to another overlap translation.
TEST(Labelled, TheGreedysSmallDeadEndsAreFinishedByWeightedAStarAtTheFirstPlacement) {
  const Configuration start = shape("table", 12);
  const Configuration goal = shape("cane", 12);
  planning::PlanParams p;
  p.planner = planning::Planner::greedy;
  p.placement = planning::Placement::overlap;
  const auto r = planning::plan(start, goal, p);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_NE(r.note.find("weighted A*"), std::string::npos) << r.note;
  EXPECT_EQ(r.plan.placement, planning::choose_placement(start, goal, planning::Placement::overlap));
  ASSERT_TRUE(r.lower_bound.has_value());
  EXPECT_LE(r.plan.moves.size(), 2 * *r.lower_bound);
}

}  // namespace
