// The thesis' scenarios (SPEC §4, §7): Roombots chair -> table -> chair -> cane -> chair -> table -> cane -> table
// at 30, 50 and 100 modules, and the M-TRAN chair and wall into a stroller. Goals are shapes: each goal is
// translated to overlap the current configuration best (planning::Placement::overlap), and each transition
// starts from the checked final configuration of the previous one.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "mrs/graph/catalogue.hpp"
#include "mrs/planning/plan.hpp"

namespace {

using mrs::graph::Configuration;
namespace planning = mrs::planning;

Configuration shape(const std::string& name, std::size_t n) {
  return Configuration::from_design(mrs::graph::make_design(name, n));
}

void expect_transition(const Configuration& start, const Configuration& goal_shape, Configuration* final_out) {
  const Configuration goal = planning::place_goal(start, goal_shape, planning::Placement::overlap);
  const planning::PlanResult r = planning::plan(start, goal);
  ASSERT_EQ(r.status, planning::Status::solved) << r.note;
  EXPECT_TRUE(r.plan.verified);
  EXPECT_FALSE(planning::verify(start, goal, r.plan).has_value());
  EXPECT_LE(r.plan.lower_bound, r.plan.moves.size());
  // The target: at most twice the lower bound on every catalogue transition (worst measured 1.76,
  // chair -> cane at 100 modules; planning/README.md).
  EXPECT_LE(r.plan.moves.size(), 2 * r.plan.lower_bound) << "moves " << r.plan.moves.size() << ", bound "
                                                         << r.plan.lower_bound;
  if (final_out != nullptr) *final_out = r.final_configuration;
}

TEST(CatalogueTransitions, RoombotsSequenceIsPlannedAndCheckedAt30And50And100Modules) {
  const std::vector<std::string> order{"chair", "table", "chair", "cane", "chair", "table", "cane", "table"};
  for (const std::size_t n : {30U, 50U, 100U}) {
    Configuration current = shape(order.front(), n);
    for (std::size_t i = 1; i < order.size(); ++i) {
      SCOPED_TRACE(order[i - 1] + " -> " + order[i] + " at " + std::to_string(n));
      Configuration next;
      expect_transition(current, shape(order[i], n), &next);
      if (next.module_count() == 0) return;
      current = next;
    }
  }
}

TEST(CatalogueTransitions, MtranChairAndWallBecomeAStroller) {
  for (const std::size_t n : {30U, 50U, 100U}) {
    for (const std::string from : {"mtran-chair", "wall"}) {
      SCOPED_TRACE(from + " -> stroller at " + std::to_string(n));
      expect_transition(shape(from, n), shape("stroller", n), nullptr);
    }
  }
}

}  // namespace
