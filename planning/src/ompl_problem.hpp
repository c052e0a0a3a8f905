// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Private to the OMPL adapter (ompl_planner.cpp, ompl_surface.cpp): the labelled problem, its goal distance, the
// ranked legal moves that OMPL's controls name, and the helpers both planners' files share.

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <ompl/base/Goal.h>
#include <ompl/base/Planner.h>
#include <ompl/base/ProjectionEvaluator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/StateSpace.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/control/ControlSampler.h>
#include <ompl/control/PathControl.h>
#include <ompl/control/SimpleDirectedControlSampler.h>
#include <ompl/control/SimpleSetup.h>
#include <ompl/control/SpaceInformation.h>
#include <ompl/control/StatePropagator.h>
#include <ompl/control/planners/est/EST.h>
#include <ompl/control/planners/kpiece/KPIECE1.h>
#include <ompl/control/planners/pdst/PDST.h>
#include <ompl/control/planners/rrt/RRT.h>
#include <ompl/control/planners/sst/SST.h>
#include <ompl/control/spaces/DiscreteControlSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "hungarian.hpp"
#include "lattice.hpp"
#include "ompl_lattice.hpp"
#include "search.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace mrs::planning::detail {

// ---------------------------------------------------------------------------------------------------------------
// The goal and its distance.

struct Problem {
  std::vector<Cell> start;                        // by start module
  std::vector<Cell> goal;                         // by goal module
  std::vector<std::int32_t> colour;               // by start module
  std::vector<std::vector<Cell>> goal_by_colour;  // sorted
  std::vector<Cell> target;                       // by start module: its goal cell under the initial assignment
  Colours colours;
  Prices prices;  // the optimal assignment's, when known (LatticeGreedy's priced runs)

  Problem(std::vector<Cell> s, std::vector<Cell> g, Colours c)
      : start(std::move(s)), goal(std::move(g)), colours(std::move(c)) {
    const std::size_t n = start.size();
    colour = colours.start.empty() ? std::vector<std::int32_t>(n, 0) : colours.start;
    const std::vector<std::int32_t> gc = colours.goal.empty() ? std::vector<std::int32_t>(n, 0) : colours.goal;
    std::int32_t kinds = 0;
    for (const std::int32_t k : gc) kinds = std::max(kinds, k + 1);
    goal_by_colour.assign(static_cast<std::size_t>(kinds), {});
    for (std::size_t j = 0; j < n; ++j) goal_by_colour[static_cast<std::size_t>(gc[j])].push_back(goal[j]);
    for (auto& v : goal_by_colour) std::sort(v.begin(), v.end());
    target.assign(n, Cell{});
    members.assign(goal_by_colour.size(), {});
    for (std::size_t i = 0; i < n; ++i) members[static_cast<std::size_t>(colour[i])].push_back(i);
    for (std::size_t k = 0; k < goal_by_colour.size(); ++k) {
      std::vector<std::size_t> rows;
      for (std::size_t i = 0; i < n; ++i) {
        if (colour[i] == static_cast<std::int32_t>(k)) rows.push_back(i);
      }
      const auto& cols = goal_by_colour[k];
      MRS_ASSERT(rows.size() == cols.size(), "colour counts of start and goal differ");
      const auto cost = [&](std::size_t r, std::size_t col) -> std::int64_t {
        return move_distance(start[rows[r]], cols[col]);
      };
      const std::vector<std::size_t> match = hungarian(rows.size(), cost);
      for (std::size_t r = 0; r < rows.size(); ++r) target[rows[r]] = cols[match[r]];
    }
  }

  // The labelled lower bound on the moves from `cells` to the goal: zero exactly when every goal cell holds a
  // module of its colour.
  [[nodiscard]] std::size_t bound(const std::vector<Cell>& cells) const {
    std::size_t total = 0;
    for (std::size_t k = 0; k < members.size(); ++k) total += colour_bound(cells, k);
    return total;
  }
  // Colour k's share of bound().
  [[nodiscard]] std::size_t colour_bound(const std::vector<Cell>& cells, std::size_t k) const {
    std::vector<Cell> mine;
    mine.reserve(members[k].size());
    for (const std::size_t i : members[k]) mine.push_back(cells[i]);
    return assignment_bound(mine, goal_by_colour[k]);
  }
  // Per colour, the minimum-cost matching of a's modules of that colour onto b's under move_distance (an earth
  // mover's distance; a metric on configurations up to swaps within a colour, which the goal does not tell
  // apart). distance(x, any goal state) = bound(x), so OMPL's nearest neighbours and goal biasing see the goal as
  // the goal test does.
  [[nodiscard]] std::size_t colour_distance(const std::vector<Cell>& a, const std::vector<Cell>& b) const {
    std::size_t total = 0;
    std::vector<Cell> x;
    std::vector<Cell> y;
    for (const auto& group : members) {
      x.clear();
      y.clear();
      for (const std::size_t i : group) {
        x.push_back(a[i]);
        y.push_back(b[i]);
      }
      total += assignment_bound(x, y);
    }
    return total;
  }
  std::vector<std::vector<std::size_t>> members;  // by colour: its start modules
  [[nodiscard]] bool settled(const std::vector<Cell>& cells, std::size_t i) const {
    return contains(goal_by_colour[static_cast<std::size_t>(colour[i])], cells[i]);
  }
  [[nodiscard]] std::size_t off_goal(const std::vector<Cell>& cells) const {
    std::size_t off = 0;
    for (std::size_t i = 0; i < cells.size(); ++i) off += settled(cells, i) ? 0 : 1;
    return off;
  }
};

// ---------------------------------------------------------------------------------------------------------------
// The moves of a state in the order of the guidance: the control value r names the r-th of them.

// The legal moves of one configuration, ranked. A move of a module off the goal that follows a shortest surface
// route to an empty goal cell of its colour (the flood below) comes first, then the other moves of modules off
// the goal, then moves of modules already on a goal cell of their colour; within each, by the surface distance
// the move reaches, then by its change of the labelled bound, then by (module, offset). `improving` counts the
// leading moves that follow a shortest route. Deterministic: the same configuration gives the same list.
struct RankedMoves {
  std::vector<int> controls;  // module * kMoveOffsets + offset, in rank order
  std::size_t improving = 0;
};

// With a deadline, polled per module (one module's moves each cost a labelled bound, a Hungarian matching per
// move: a 100-module state takes a few tenths of a second): nothing once it has passed.
RankedMoves rank_moves(const Problem& pb, const std::vector<Cell>& cells, const mrs::Deadline& deadline = {});

// rank_moves for the last few configurations asked about: a planner's sampler and the propagator ask about the
// same state in turn (RRT's steering samples several controls from one state).
class RankCache {
 public:
  explicit RankCache(std::shared_ptr<const Problem> problem) : problem_(std::move(problem)) {}
  const RankedMoves& of(const std::vector<Cell>& cells) const {
    if (deadline_.expired()) {
      static const RankedMoves none;
      return none;  // past the deadline no state is ranked, so no control applies: OMPL's iteration ends
    }
    for (const auto& [key, value] : entries_) {
      if (key == cells) return value;
    }
    std::optional<RankedMoves> ranked = rank_moves_by(cells);
    if (!ranked) {
      static const RankedMoves none;
      return none;  // the deadline passed while ranking: not cached, so no half-ranked state is ever reused
    }
    next_ = (next_ + 1) % kSize;
    if (entries_.size() < kSize) {
      entries_.emplace_back(cells, std::move(*ranked));
      return entries_.back().second;
    }
    entries_[next_] = {cells, std::move(*ranked)};
    return entries_[next_].second;
  }
  // The move of control value r in `cells`, when r names one: a rank, or (from raw_base() on) module and offset.
  std::optional<CellMove> move(const std::vector<Cell>& cells, int r) const {
    if (r >= raw_base()) {
      const int c = r - raw_base();
      return legal_control(cells, static_cast<std::size_t>(c / kMoveOffsets), c % kMoveOffsets);
    }
    const RankedMoves& ranked = of(cells);
    if (r < 0 || static_cast<std::size_t>(r) >= ranked.controls.size()) return std::nullopt;
    const int c = ranked.controls[static_cast<std::size_t>(r)];
    return legal_control(cells, static_cast<std::size_t>(c / kMoveOffsets), c % kMoveOffsets);
  }

  // Control values from here on name (module, offset) directly: the paths of our own planners (LatticeGreedy,
  // LatticeAStar) are stated so, which needs no ranking of every state they pass (ranking each state of a
  // 100-module plan was 90 % of LatticeGreedy's time). OMPL's planners only draw ranks (MoveSampler).
  [[nodiscard]] int raw_base() const { return static_cast<int>(problem_->start.size()) * kMoveOffsets; }
  [[nodiscard]] int raw_control(const std::vector<Cell>& cells, std::size_t i, Cell to) const {
    return raw_base() + static_cast<int>(i) * kMoveOffsets + offset_index(to - cells[i]);
  }

  // Past `deadline` every state has no ranked move (so every rank control is invalid and the sampler draws
  // blindly): one OMPL iteration ranks the legal moves of many states, each by a Hungarian bound, and OMPL's
  // planners poll their termination condition only between iterations (EST overshot a 0.1 s limit by 25 s).
  // Nothing (the default) ranks always: the solution path is replayed so.
  void rank_until(const mrs::Deadline& deadline) const { deadline_ = deadline; }
  // The ranking of `cells`, or nothing when the deadline passed before it was complete.
  std::optional<RankedMoves> rank_moves_by(const std::vector<Cell>& cells) const {
    RankedMoves ranked = rank_moves(*problem_, cells, deadline_);
    if (deadline_.expired()) return std::nullopt;
    return ranked;
  }

 private:
  mutable mrs::Deadline deadline_;
  static constexpr std::size_t kSize = 8;
  std::shared_ptr<const Problem> problem_;
  mutable std::vector<std::pair<std::vector<Cell>, RankedMoves>> entries_;
  mutable std::size_t next_ = 0;
};

// A control path of labelled moves (module, to) from `start` (ompl_planner.cpp).
std::shared_ptr<oc::PathControl> path_of(const oc::SpaceInformationPtr& si, const std::vector<Cell>& start,
                                         const std::vector<std::pair<std::size_t, Cell>>& moves,
                                         const RankCache& ranks);

// What our own planners behind OMPL's Planner API share (LatticePlanner in ompl_planner.cpp, SurfacePlanner in
// ompl_surface.cpp): the control space and the labelled problem they plan on, and solve()'s frame: the start
// state, then the planner's labelled moves (module, to) as OMPL's solution path when it found one.
class LabelledPlanner : public ob::Planner {
 public:
  LabelledPlanner(const oc::SpaceInformationPtr& si, const std::string& name, std::shared_ptr<const Problem> problem)
      : ob::Planner(si, name), siC_(si), problem_(std::move(problem)) {
    specs_.approximateSolutions = false;
    specs_.directed = true;
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) final {
    checkValidity();
    const ob::State* start = pis_.nextStart();
    if (start == nullptr) return ob::PlannerStatus::INVALID_START;
    std::vector<std::pair<std::size_t, Cell>> moves;
    const ob::PlannerStatus status = plan_moves(start, ptc, moves);
    if (status == ob::PlannerStatus::EXACT_SOLUTION) {
      pdef_->addSolutionPath(path_of(siC_, problem_->start, moves, RankCache(problem_)), false, 0.0, getName());
    }
    return status;
  }

 protected:
  // The planner's own search from `start` (the problem's start): EXACT_SOLUTION with `moves` reaching the goal, or
  // why not.
  virtual ob::PlannerStatus plan_moves(const ob::State* start, const ob::PlannerTerminationCondition& ptc,
                                       std::vector<std::pair<std::size_t, Cell>>& moves) = 0;
  [[nodiscard]] const Problem& problem() const { return *problem_; }

 private:
  oc::SpaceInformationPtr siC_;
  std::shared_ptr<const Problem> problem_;
};

// OMPL's geometric planners (og::RRTConnect when rrt_connect, else og::PRM) routing one module at a time over the
// surface of the others, behind ob::Planner on the control setup (ompl_surface.cpp).
ob::PlannerPtr make_surface_planner(const oc::SpaceInformationPtr& si, bool rrt_connect,
                                    std::shared_ptr<const Problem> problem);

}  // namespace mrs::planning::detail
