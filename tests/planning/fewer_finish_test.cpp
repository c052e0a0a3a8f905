// SPDX-License-Identifier: BSD-3-Clause
// Finishing a placed target without a full goal (planning/src/fewer_finish.hpp), tested from inside the layer:
// plan_fewer() keeps only what its checker accepts, so here the moves themselves are replayed by proofs::check_plan
// and the target's cells are read off the end.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "mrs/graph/configuration.hpp"
#include "mrs/graph/generators.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/proofs/plan_checker.hpp"

#include "fewer_finish.hpp"

namespace {

using mrs::graph::Cell;
using mrs::graph::FunctionSet;
namespace detail = mrs::planning::detail;
namespace graph = mrs::graph;

graph::Configuration robot_of(const std::vector<Cell>& cells, const std::vector<FunctionSet>& functions) {
  std::vector<graph::Module> modules;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    graph::Module m;
    m.label = graph::ModuleLabel(static_cast<std::uint64_t>(i));
    m.functions = functions[i];
    m.cell = cells[i];
    modules.push_back(std::move(m));
  }
  return graph::Configuration::from_design(graph::Design::with_face_links("robot", std::move(modules)));
}

// "" when the moves are a valid plan from the robot (proofs::check_plan against where they leave every module) and
// every target cell ends held by a module with its functions; else what is wrong.
std::string finish_error(const std::vector<Cell>& cells, const std::vector<FunctionSet>& functions,
                         const std::vector<detail::TargetCell>& target, const std::vector<detail::CellMove>& moves) {
  const graph::Configuration start = robot_of(cells, functions);
  mrs::planning::Plan plan;
  plan.moves = detail::label_moves(start, moves);
  if (plan.moves.size() != moves.size()) return "a move from an empty cell";
  std::vector<Cell> end = cells;
  plan.actions.assign(cells.size(), 0);
  for (const auto& m : plan.moves) {
    end[m.module.index()] = m.to;
    ++plan.actions[m.module.index()];
  }
  for (std::uint32_t i = 0; i < cells.size(); ++i) plan.assignment.push_back(graph::ModuleId{i});
  const graph::Configuration goal = robot_of(end, functions);
  const auto ok = mrs::proofs::check_plan(start, goal, plan.placement, plan.assignment, mrs::planning::to_steps(plan),
                                          plan.actions);
  if (!ok) return "the checker rejects the moves: " + ok.reason;
  std::map<Cell, std::size_t> at;
  for (std::size_t i = 0; i < end.size(); ++i) at[end[i]] = i;
  for (const auto& t : target) {
    const auto it = at.find(t.cell);
    if (it == at.end()) return "a target cell ends empty";
    if (!t.functions.subset_of(functions[it->second]))
      return "a target cell ends held by a module without its functions";
  }
  return "";
}

TEST(FewerFinish, AModuleOnACellNeedingLessMovesUpAndItsCellIsRefilled) {
  // An L of four modules; the sense module stands on a plain target cell, a plain module on the sense cell.
  const std::vector<Cell> cells{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {1, 1, 0}};
  const FunctionSet plain, sense(std::vector<std::string>{"sense"});
  const std::vector<FunctionSet> functions{plain, plain, sense, plain};
  const std::vector<detail::TargetCell> target{{{0, 0, 0}, sense}, {{1, 0, 0}, plain}, {{2, 0, 0}, plain}};
  const auto moves = detail::finish_target(cells, functions, target, 10'000);
  ASSERT_TRUE(moves.has_value());
  EXPECT_FALSE(moves->empty());
  EXPECT_EQ(finish_error(cells, functions, target, *moves), "");
}

// A 5 x 5 x 3 slab of plain modules with grip modules on its top face off the target (columns x = 0 and 4), and
// `top_grip` a grip module already on the top of the target's centre line; the target is the middle three columns,
// and its centre line must be grip, bottom and top first in the list.
struct Slab {
  std::vector<Cell> cells;
  std::vector<FunctionSet> functions;
  std::vector<detail::TargetCell> target;
};
Slab slab_with_a_grip_line(bool top_grip) {
  const FunctionSet plain, grip(std::vector<std::string>{"grip"});
  Slab s;
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 0; x < 5; ++x) {
        s.cells.push_back({x, y, z});
        const bool off_target_grip = z == 2 && ((x == 0 && (y == 1 || y == 2)) || (x == 4 && y == 2));
        const bool on_line = top_grip && z == 2 && x == 2 && y == 2;
        s.functions.push_back(off_target_grip || on_line ? grip : plain);
      }
  for (int z = 0; z < 3; ++z)
    for (int y = 0; y < 5; ++y)
      for (int x = 1; x < 4; ++x)
        if (!(x == 2 && y == 2)) s.target.push_back({{x, y, z}, plain});
  for (const int z : {0, 2, 1}) s.target.push_back({{2, 2, z}, grip});
  return s;
}

TEST(FewerFinish, AnEnclosedFunctionCellIsDugOut) {
  // Filled in the listed order, the middle cell of the line, enclosed on all six faces, would be sealed: its plain
  // module can only leave through the bottom cell, dug out first, and whatever parks must not plug that way in.
  const Slab s = slab_with_a_grip_line(false);
  const auto moves = detail::finish_target(s.cells, s.functions, s.target, 16 * (s.cells.size() + 64));
  ASSERT_TRUE(moves.has_value());
  EXPECT_EQ(finish_error(s.cells, s.functions, s.target, *moves), "");
  EXPECT_LE(moves->size(), 30U);  // three grip modules round the slab's side, and three plain ones out
}

TEST(FewerFinish, AGripNeighbourStepsIntoAnEnclosedCellAndIsRefilledFromTheSurface) {
  // The line's top already holds a grip module: it steps down into the dug-out middle (a relay), and a grip module
  // from the top face takes its place, instead of one routed round the slab's side to come in from below.
  const Slab s = slab_with_a_grip_line(true);
  const auto moves = detail::finish_target(s.cells, s.functions, s.target, 16 * (s.cells.size() + 64));
  ASSERT_TRUE(moves.has_value());
  EXPECT_EQ(finish_error(s.cells, s.functions, s.target, *moves), "");
  const Cell top{2, 2, 2}, middle{2, 2, 1};
  EXPECT_TRUE(std::any_of(moves->begin(), moves->end(),
                          [&](const detail::CellMove& m) { return m.from == top && m.to == middle; }));
  EXPECT_LE(moves->size(), 16U);
}

TEST(FewerFinish, NothingToDoIsNoMoves) {
  const std::vector<Cell> cells{{0, 0, 0}, {1, 0, 0}};
  const std::vector<FunctionSet> functions(2);
  const auto moves = detail::finish_target(cells, functions, {{{0, 0, 0}, {}}}, 100);
  ASSERT_TRUE(moves.has_value());
  EXPECT_TRUE(moves->empty());
}

TEST(FewerFinish, AMissingFunctionIsNoAnswer) {
  const std::vector<Cell> cells{{0, 0, 0}, {1, 0, 0}};
  const std::vector<FunctionSet> functions(2);
  EXPECT_FALSE(detail::finish_target(cells, functions, {{{0, 0, 0}, FunctionSet({"grip"})}}, 100).has_value());
}

// Random polycubes whose sense modules stand elsewhere than the target (the same cells) wants them: whenever an
// answer comes, it is a valid plan that leaves the target held.
RC_GTEST_PROP(FewerFinish, EveryAnswerIsAValidPlanThatHoldsTheTarget, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(6, 40);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const auto k = *rc::gen::inRange<std::size_t>(1, 4);
  const graph::Configuration polycube = graph::Configuration::from_design(graph::random_polycube(n, seed));
  const std::vector<Cell> cells = polycube.cells();
  std::mt19937_64 rng(seed);
  std::vector<std::size_t> order(cells.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  const FunctionSet sense(std::vector<std::string>{"sense"});
  std::vector<FunctionSet> functions(cells.size());
  for (std::size_t i = 0; i < k; ++i) functions[order[i]] = sense;
  std::shuffle(order.begin(), order.end(), rng);
  std::vector<detail::TargetCell> target;
  for (std::size_t i = 0; i < cells.size(); ++i) target.push_back({cells[i], FunctionSet{}});
  for (std::size_t i = 0; i < k; ++i) target[order[i]].functions = sense;
  const auto moves = detail::finish_target(cells, functions, target, 64 * (n + 64));
  RC_TAG(moves ? "answered" : "no answer");
  if (moves) RC_ASSERT(finish_error(cells, functions, target, *moves) == "");
}

}  // namespace
