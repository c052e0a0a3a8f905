// SPDX-License-Identifier: BSD-3-Clause
// In-place compaction into an xyz-monotone shape (planning/README.md, "Compaction"): planning::compact, our
// implementation of the SWAT 2024 method (CompactionMethod::gather), against the old descent. Every plan is
// replayed by proofs/, ends xyz-monotone inside the start's bounding box, and is the same on every run.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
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

struct Box {
  Cell low, high;
};
Box box_of(const std::vector<Cell>& cells) {
  Box b{cells.front(), cells.front()};
  for (const Cell c : cells) {
    b.low = {std::min(b.low.x, c.x), std::min(b.low.y, c.y), std::min(b.low.z, c.z)};
    b.high = {std::max(b.high.x, c.x), std::max(b.high.y, c.y), std::max(b.high.z, c.z)};
  }
  return b;
}

// Sum over the modules of their coordinates relative to the box's low corner.
long coordinate_sum(const std::vector<Cell>& cells) {
  const Box b = box_of(cells);
  long sum = 0;
  for (const Cell c : cells) sum += (c.x - b.low.x) + (c.y - b.low.y) + (c.z - b.low.z);
  return sum;
}

// What every compaction must satisfy; returns the error, empty when all holds.
std::string compaction_problem(const Configuration& start, const planning::Compaction& c) {
  if (!c.plan.verified) return "not verified";
  if (!c.monotone) return "not xyz-monotone: " + c.note;
  const auto check = mrs::proofs::check_plan(start, c.final_configuration, planning::to_steps(c.plan), c.plan.actions);
  if (!check.ok) return "checker: " + check.reason;
  if (c.final_configuration.module_count() != start.module_count()) return "module count changed";
  const Box b = box_of(start.cells());
  for (const Cell e : c.final_configuration.cells()) {
    if (e.x < b.low.x || e.y < b.low.y || e.z < b.low.z || e.x > b.high.x || e.y > b.high.y || e.z > b.high.z)
      return "the end leaves the start's bounding box";
  }
  return {};
}

RC_GTEST_PROP(Compaction, GatherEndsXyzMonotoneCheckedAndDeterministicUpTo120Modules, ()) {
  const auto n = *rc::gen::inRange<std::size_t>(1, 121);
  const auto seed = *rc::gen::inRange<std::uint64_t>(1, 1'000'000);
  const bool tree = *rc::gen::arbitrary<bool>();
  const Configuration start = Configuration::from_design(tree ? mrs::graph::random_polycube_tree(n, seed)
                                                              : mrs::graph::random_polycube(n, seed));
  const planning::Compaction c = planning::compact(start);
  const std::string problem = compaction_problem(start, c);
  RC_ASSERT(problem == std::string());
  // Which kinds of step the gathering needed (planning/README.md, "Compaction", gives the shares).
  RC_CLASSIFY(c.note.find(" 0 chain moves") == std::string::npos, "chain moves");
  RC_CLASSIFY(c.note.find(" 0 routes") == std::string::npos, "routes");
  RC_CLASSIFY(c.note.find(" 0 moves of the descent") == std::string::npos, "the descent");
  // Work proportional to the sum of coordinates: every move lowers the potential (at most 20 per unit of
  // coordinate) by at least one, routes aside.
  RC_ASSERT(c.plan.moves.size() <= static_cast<std::size_t>(20 * coordinate_sum(start.cells())) + 1);
  const planning::Compaction again = planning::compact(start);
  RC_ASSERT(again.plan.moves.size() == c.plan.moves.size());
  RC_ASSERT(again.final_configuration.cells() == c.final_configuration.cells());
}

TEST(Compaction, HardShapesAndLinesEndXyzMonotone) {
  std::vector<std::pair<std::string, Configuration>> shapes;
  for (const auto& pair : mrs::graph::hard_pairs()) {
    shapes.emplace_back(pair.name + " start", pair.start);
    shapes.emplace_back(pair.name + " goal", pair.goal);
  }
  for (const auto& [name, config] : shapes) {
    const planning::Compaction c = planning::compact(config);
    EXPECT_EQ(compaction_problem(config, c), "") << name;
    const planning::Compaction old = planning::compact(config, planning::CompactionMethod::descent);
    EXPECT_TRUE(old.plan.verified) << name;
  }
}

TEST(Compaction, AlreadyMonotoneNeedsNoMove) {
  const Configuration block = Configuration::from_design(mrs::graph::random_polycube(1, 1));
  EXPECT_TRUE(planning::compact(block).plan.moves.empty());
  const planning::Compaction c = planning::compact(Configuration::from_design(mrs::graph::random_polycube(60, 3)));
  const planning::Compaction twice = planning::compact(c.final_configuration);
  EXPECT_TRUE(twice.plan.moves.empty()) << twice.note;
}

TEST(Compaction, GatherUsesFewerMovesThanTheDescentOnRandomPolycubes) {
  for (const std::uint64_t seed : {1, 2, 3}) {
    const Configuration start = Configuration::from_design(mrs::graph::random_polycube(100, seed));
    const planning::Compaction c = planning::compact(start);
    const planning::Compaction old = planning::compact(start, planning::CompactionMethod::descent);
    ASSERT_EQ(compaction_problem(start, c), "") << seed;
    EXPECT_LT(c.plan.moves.size(), old.plan.moves.size()) << seed;
  }
}

}  // namespace
