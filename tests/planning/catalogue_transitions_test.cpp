// SPDX-License-Identifier: BSD-3-Clause
// The thesis' scenarios (docs/design/clustering.md, docs/design/model.md): Roombots chair -> table -> chair -> cane ->
// chair -> table -> cane -> table at 30, 50 and 100 modules, and the M-TRAN chair and wall into a stroller. Goals are
// shapes: each goal is translated to overlap the current configuration best (planning::Placement::overlap), and each
// transition starts from the checked final configuration of the previous one.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include "mrs/graph/catalogue.hpp"
#include "mrs/planning/plan.hpp"
#include "mrs/test_support/sanitized.hpp"

namespace {

using mrs::graph::Configuration;
namespace planning = mrs::planning;

Configuration shape(const std::string& name, std::size_t n) {
  return Configuration::from_design(mrs::graph::make_design(name, n));
}

// Plans start -> goal shape (placed for the best overlap by plan() itself), labelled. plan() has run the labelled
// checker on the plan (verified); this checks the final configuration it reports against the goal's functions
// and placed cells, and the move count against twice the bound.
void expect_transition(const Configuration& start, const Configuration& goal_shape, Configuration* final_out,
                       planning::Placement placement = planning::Placement::overlap) {
  planning::PlanParams params;
  params.placement = placement;
  const planning::PlanResult r = planning::plan(start, goal_shape, params);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_TRUE(r.plan.verified);
  // The goal's functions are where the goal says: each goal module's placed cell holds a module with them.
  for (std::size_t j = 0; j < goal_shape.module_count(); ++j) {
    const auto& wanted = goal_shape.design().modules()[j];
    const auto& given = start.design().module(r.plan.assignment[j]);
    EXPECT_TRUE(wanted.functions.subset_of(given.functions));
    EXPECT_EQ(r.final_configuration.cell(r.plan.assignment[j]), r.plan.placement.apply(*wanted.cell));
  }
  EXPECT_LE(r.plan.lower_bound, r.plan.moves.size());
  // The target: at most twice the labelled lower bound on every catalogue transition.
  EXPECT_LE(r.plan.moves.size(), 2 * r.plan.lower_bound)
      << "moves " << r.plan.moves.size() << ", bound " << r.plan.lower_bound;
  std::printf("  %-28s %5zu moves, bound %5zu, ratio %.2f, %.2f s\n",
              (start.design().name() + " -> " + goal_shape.design().name() + " " + std::to_string(start.module_count()))
                  .c_str(),
              r.plan.moves.size(), r.plan.lower_bound,
              r.plan.lower_bound == 0
                  ? 1.0
                  : static_cast<double>(r.plan.moves.size()) / static_cast<double>(r.plan.lower_bound),
              r.stats.seconds);
  if (final_out != nullptr) *final_out = r.final_configuration;
}

TEST(CatalogueTransitions, RoombotsSequenceIsPlannedLabelledAndCheckedAt30And50And100Modules) {
  const std::vector<std::string> order{"chair", "table", "chair", "cane", "chair", "table", "cane", "table"};
  for (const std::size_t n : {30U, 50U, 100U}) {
    Configuration current = shape(order.front(), n);
    for (std::size_t i = 1; i < order.size(); ++i) {
      SCOPED_TRACE(order[i - 1] + " -> " + order[i] + " at " + std::to_string(n));
      Configuration next;
      expect_transition(current, shape(order[i], n), &next);
      // After a failure the sequence goes on from a fresh shape, so that every transition is tried.
      current = next.module_count() == 0 ? shape(order[i], n) : next;
    }
  }
}

TEST(CatalogueTransitions, MtranTransitionsArePlannedLabelled) {
  for (const std::size_t n : {30U, 50U, 100U}) {
    for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"mtran-chair", "stroller"},
                                                                                   {"wall", "stroller"},
                                                                                   {"stroller", "mtran-chair"},
                                                                                   {"stroller", "wall"},
                                                                                   {"mtran-chair", "wall"},
                                                                                   {"wall", "mtran-chair"}}) {
      SCOPED_TRACE(from + " -> " + to + " at " + std::to_string(n));
      expect_transition(shape(from, n), shape(to, n), nullptr);
    }
  }
}

// The sensing kinds at 30 modules with the goal as given (the generators' own coordinates, which barely overlap):
// boat -> snake dead-ends every greedy run there (its only sense module starts on a plain cell of the
// one-module-thick snake) and the march answered 2.48x; the nudge (the start one cell over first) answers 1.24x.
TEST(CatalogueTransitions, SensingKindsAsGivenAreWithinTwiceTheBoundAt30Modules) {
  if (mrs::testing::kSanitized) GTEST_SKIP() << "six 30-module plans of 2-15 s; the release run checks them";
  for (const auto& [from, to] : std::vector<std::pair<std::string, std::string>>{{"boat", "wheel"},
                                                                                 {"wheel", "boat"},
                                                                                 {"boat", "snake"},
                                                                                 {"snake", "boat"},
                                                                                 {"wheel", "snake"},
                                                                                 {"snake", "wheel"}}) {
    SCOPED_TRACE(from + " -> " + to + " at 30, as given");
    expect_transition(shape(from, 30), shape(to, 30), nullptr, planning::Placement::as_given);
  }
}

}  // namespace
