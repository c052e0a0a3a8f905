// SPDX-License-Identifier: BSD-3-Clause
// The endgame repairs of planning/src/repair.hpp, tested from inside the layer (plan()'s gate does not see them
// alone): on random polycube goals whose colours are shuffled, or whose cells are partly emptied with the
// modules moved outside, the repair's moves are replayed by a checker written here (sliding-cube legality,
// connectivity after every move, the mover's own cell) and must end on the goal with every colour right.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "mrs/graph/generators.hpp"
#include "repair.hpp"

namespace {

using mrs::graph::Cell;
namespace detail = mrs::planning::detail;

constexpr Cell kFaces[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};

bool connected(const std::set<Cell>& cells) {
  if (cells.empty()) return true;
  std::set<Cell> seen{*cells.begin()};
  std::vector<Cell> stack{*cells.begin()};
  while (!stack.empty()) {
    const Cell c = stack.back();
    stack.pop_back();
    for (const Cell d : kFaces) {
      if (cells.count(c + d) && seen.insert(c + d).second) stack.push_back(c + d);
    }
  }
  return seen.size() == cells.size();
}

// The sliding-cube model, written from its statement (not from lattice.hpp): a slide to a face neighbour b along
// d over two occupied cells a + n, b + n (n perpendicular to d); a convex transition to a + d + n about the
// occupied pivot a + n with a + d empty. The others stay connected without the mover, and the mover touches them
// at its target.
std::string replay_error(std::map<Cell, std::size_t>& at, const std::vector<detail::CellMove>& moves) {
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const auto& m = moves[i];
    const std::string where = "move " + std::to_string(i) + ": ";
    const auto it = at.find(m.from);
    if (it == at.end()) return where + "no module on its source";
    if (at.count(m.to)) return where + "target occupied";
    const Cell step = m.to - m.from;
    const int length = std::abs(step.x) + std::abs(step.y) + std::abs(step.z);
    bool legal = false;
    for (const Cell d : kFaces) {
      for (const Cell n : kFaces) {
        if (d.x * n.x + d.y * n.y + d.z * n.z != 0) continue;
        if (m.kind == mrs::planning::MoveKind::slide && length == 1 && step == d && at.count(m.from + n) &&
            at.count(m.to + n)) {
          legal = true;
        }
        if (m.kind == mrs::planning::MoveKind::convex && length == 2 && step == d + n && at.count(m.from + n) &&
            !at.count(m.from + d)) {
          legal = true;
        }
      }
    }
    if (!legal) return where + "not a legal slide or convex transition";
    const std::size_t module = it->second;
    at.erase(it);
    std::set<Cell> rest;
    for (const auto& [c, id] : at) rest.insert(c);
    if (!connected(rest)) return where + "the others are disconnected without the mover";
    at.emplace(m.to, module);
  }
  return {};
}

struct Case {
  std::vector<Cell> goal;
  std::vector<Cell> cells;  // per module
  detail::Colours colours;
};

// A random polycube goal with `functional` percent of its cells wanting one of two functions.
Case random_goal(std::size_t n, int functional, std::uint64_t seed) {
  Case c;
  const auto design = mrs::graph::random_polycube(n, seed);
  for (const auto& m : design.modules()) c.goal.push_back(*m.cell);
  std::mt19937_64 rng(seed);
  c.colours.goal.assign(n, 0);
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), rng);
  const std::size_t each = std::max<std::size_t>(1, n * static_cast<std::size_t>(functional) / 200);
  for (std::size_t i = 0; i < 2 * each && i < n; ++i) c.colours.goal[order[i]] = i < each ? 1 : 2;
  return c;
}

void expect_repaired(const Case& c, const detail::SearchOutcome& out) {
  ASSERT_TRUE(out.moves) << out.note;
  std::map<Cell, std::size_t> at;
  for (std::size_t m = 0; m < c.cells.size(); ++m) at.emplace(c.cells[m], m);
  ASSERT_EQ(replay_error(at, *out.moves), "");
  for (std::size_t k = 0; k < c.goal.size(); ++k) {
    const auto it = at.find(c.goal[k]);
    ASSERT_NE(it, at.end()) << "goal cell " << k << " empty";
    EXPECT_EQ(c.colours.start[it->second], c.colours.goal[k]) << "goal cell " << k;
  }
}

}  // namespace

// Colours shuffled over the goal shape itself: a few transpositions, most inside the shape (dug).
RC_GTEST_PROP(Repair, ShuffledColoursArePutRightByLegalMoves, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(20, 160);
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  Case c = random_goal(n, 20, seed);
  c.cells = c.goal;
  c.colours.start = c.colours.goal;
  std::mt19937_64 rng(seed + 1);
  const auto swaps = *rc::gen::inRange<std::size_t>(1, 6);
  for (std::size_t s = 0; s < swaps; ++s) std::swap(c.colours.start[rng() % n], c.colours.start[rng() % n]);
  const auto out = detail::repair_colours(c.cells, c.goal, c.colours, {});
  RC_TAG(out.moves ? "repaired" : "no route");
  if (out.moves) expect_repaired(c, out);
}

// Holes: goal cells emptied, their modules laid on the outside (each on a free cell touching the structure);
// digging fills the holes, each with a module of the colour it wants.
RC_GTEST_PROP(Repair, HolesAreFilledAndColoursPutRightByLegalMoves, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(20, 160);
  const auto seed = *rc::gen::arbitrary<std::uint32_t>();
  Case c = random_goal(n, 10, seed);
  c.cells = c.goal;
  c.colours.start = c.colours.goal;
  std::mt19937_64 rng(seed + 2);
  std::set<Cell> occupied(c.goal.begin(), c.goal.end());
  const std::set<Cell> goal_set = occupied;
  const auto holes = *rc::gen::inRange<std::size_t>(1, 5);
  for (std::size_t h = 0; h < holes; ++h) {
    const std::size_t m = rng() % n;
    std::set<Cell> without = occupied;
    without.erase(c.cells[m]);
    if (!connected(without)) continue;
    // A free cell off the goal touching `without`.
    std::vector<Cell> free;
    for (const Cell x : without) {
      for (const Cell d : kFaces) {
        if (!without.count(x + d) && !goal_set.count(x + d)) free.push_back(x + d);
      }
    }
    if (free.empty()) continue;
    const Cell outside = free[rng() % free.size()];
    without.insert(outside);
    occupied = without;
    c.cells[m] = outside;
  }
  const auto out = detail::finish_by_digging(c.cells, c.goal, c.colours, {});
  RC_TAG(out.moves ? "finished" : "no route");
  if (out.moves) expect_repaired(c, out);
}

// The 1000-module case of planning/README.md's endgame row, in small: a compact goal (a 6x6x6 block, 216
// modules) with two interior cells swapped in colour, where no module of the transposition can move at all.
TEST(Repair, InteriorColoursOfABlockAreExchangedThroughDugChannels) {
  Case c;
  for (int x = 0; x < 6; ++x) {
    for (int y = 0; y < 6; ++y) {
      for (int z = 0; z < 6; ++z) c.goal.push_back({x, y, z});
    }
  }
  c.cells = c.goal;
  c.colours.goal.assign(c.goal.size(), 0);
  const auto index = [&](Cell v) {
    return static_cast<std::size_t>(std::find(c.goal.begin(), c.goal.end(), v) - c.goal.begin());
  };
  c.colours.goal[index({2, 2, 2})] = 1;
  c.colours.start = c.colours.goal;
  std::swap(c.colours.start[index({2, 2, 2})], c.colours.start[index({3, 3, 3})]);
  const auto out = detail::repair_colours(c.cells, c.goal, c.colours, {});
  expect_repaired(c, out);
  EXPECT_LE(out.moves->size(), 200U) << out.note;
}
