// SPDX-License-Identifier: BSD-3-Clause
// OMPL's own planners on lattice module moves (SPEC §5, issue 12 item 5). OMPL types stay in this file.
//
// The problem is an oc::SimpleSetup:
// - state space: labelled configurations (where each start module is), distance per colour the minimum-cost
//   matching of the two states' modules under move_distance (so the distance to a goal state is the goal distance);
// - control space: an oc::DiscreteControlSpace of 18·n values; value r names the r-th legal (module, offset) move
//   of the state it is applied in, the moves ranked by rank_moves (shortest surface routes of modules off the goal
//   first); applied for 1 to kMaxControlDuration steps, each step ranked anew;
// - propagator: applies a control only when it names a legal move (SPEC §5: target empty, sliding-cube support or
//   pivot, not an articulation point, hence connected after); otherwise the result is marked invalid, so that
//   propagateWhileValid stops and no planner ever stores it;
// - control sampler: state-aware, draws among the legal moves only (70 % of the time among those that follow a
//   shortest surface route); state-free (SST's), mostly the top ranks;
// - goal: an ob::GoalSampleableRegion whose distance is the labelled lower bound (per colour, the minimum-cost
//   assignment under move_distance), zero exactly on the goal; its sample is the goal under the initial
//   assignment;
// - projection (KPIECE1, EST, PDST): (labelled lower bound to the goal, modules off a goal cell of their colour).
// OMPL's control-based planners (oc::RRT, oc::KPIECE1, oc::EST, oc::SST, oc::PDST) plan on it as they are. OMPL's
// geometric planners (og::RRTConnect, og::PRM) route one module at a time over the surface of the others (a state
// space of surface cells, motion validator = one legal move) inside a sequence planner. Our A* and greedy run
// behind the same ob::Planner API, so that ompl::tools::Benchmark compares them all on one setup.
#include <algorithm>
#include <cmath>
#include <deque>
#include <memory>
#include <unordered_map>
#include <mutex>
#include <sstream>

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
#include "mrs/core/assert.hpp"
#include "mrs/core/error.hpp"
#include "mrs/planning/ompl_benchmark.hpp"
#include "ompl_lattice.hpp"
#include "search.hpp"

namespace ob = ompl::base;
namespace oc = ompl::control;
namespace og = ompl::geometric;

namespace mrs::planning::detail {

// ---------------------------------------------------------------------------------------------------------------
// The control model (no OMPL types).

namespace {

const std::vector<Cell>& offsets() {
  static const std::vector<Cell> all = [] {
    std::vector<Cell> out(kUnit.begin(), kUnit.end());
    for (std::size_t a = 0; a < kUnit.size(); ++a) {
      for (std::size_t b = a + 1; b < kUnit.size(); ++b) {
        if (perpendicular(kUnit[a], kUnit[b])) out.push_back(kUnit[a] + kUnit[b]);
      }
    }
    return out;
  }();
  return all;
}

int offset_index(Cell d) {
  const auto& all = offsets();
  const auto it = std::find(all.begin(), all.end(), d);
  return it == all.end() ? -1 : static_cast<int>(it - all.begin());
}

bool contains(const std::vector<Cell>& sorted, Cell c) { return std::binary_search(sorted.begin(), sorted.end(), c); }

// Is the sorted cell set connected once `skip` (if any) is removed?
bool connected_without(const std::vector<Cell>& sorted, std::optional<Cell> skip) {
  std::vector<Cell> rest;
  rest.reserve(sorted.size());
  for (const Cell c : sorted) {
    if (!skip || c != *skip) rest.push_back(c);
  }
  if (rest.size() <= 1) return true;
  std::vector<char> seen(rest.size(), 0);
  std::vector<std::size_t> stack{0};
  seen[0] = 1;
  std::size_t count = 1;
  while (!stack.empty()) {
    const std::size_t i = stack.back();
    stack.pop_back();
    for (const Cell d : kUnit) {
      const auto it = std::lower_bound(rest.begin(), rest.end(), rest[i] + d);
      if (it == rest.end() || *it != rest[i] + d) continue;
      const auto j = static_cast<std::size_t>(it - rest.begin());
      if (seen[j] == 0) {
        seen[j] = 1;
        ++count;
        stack.push_back(j);
      }
    }
  }
  return count == rest.size();
}

std::vector<Cell> sorted_copy(const std::vector<Cell>& cells) {
  std::vector<Cell> s = cells;
  std::sort(s.begin(), s.end());
  return s;
}

// The move kind of from -> to when legal for the module at `from` among `sorted` (which holds it).
std::optional<MoveKind> move_kind(const std::vector<Cell>& sorted, Cell from, Cell to) {
  std::optional<MoveKind> found;
  const auto occ = [&](Cell c) { return c != from && contains(sorted, c); };
  for_each_move(from, occ, [&](Cell target, MoveKind kind) {
    if (target == to) found = kind;
  });
  return found;
}

// Which modules of `cells` are articulation points of the face-adjacency graph (iterative Hopcroft–Tarjan over
// `sorted`, a sorted copy), by module index. O(n log n).
std::vector<char> articulation_by_module(const std::vector<Cell>& cells, const std::vector<Cell>& sorted) {
  const std::vector<char> ap_sorted =
      articulation_points(sorted.size(), [&sorted](std::size_t v, std::size_t k) -> std::int64_t {
        const Cell next = sorted[v] + kUnit[k];
        const auto it = std::lower_bound(sorted.begin(), sorted.end(), next);
        return it == sorted.end() || *it != next ? -1 : static_cast<std::int64_t>(it - sorted.begin());
      });
  std::vector<char> ap(cells.size(), 0);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ap[i] = ap_sorted[static_cast<std::size_t>(std::lower_bound(sorted.begin(), sorted.end(), cells[i]) - sorted.begin())];
  }
  return ap;
}

}  // namespace

Cell move_offset(int k) {
  MRS_ASSERT(k >= 0 && k < kMoveOffsets, "move offset out of range");
  return offsets()[static_cast<std::size_t>(k)];
}

std::optional<CellMove> legal_control(const std::vector<Cell>& cells, std::size_t module, int k) {
  if (module >= cells.size() || k < 0 || k >= kMoveOffsets) return std::nullopt;
  const std::vector<Cell> sorted = sorted_copy(cells);
  const Cell from = cells[module];
  const Cell to = from + move_offset(k);
  const std::optional<MoveKind> kind = move_kind(sorted, from, to);
  // Connected after the move: the others are connected without the mover, and its target touches one of them
  // (a slide's target touches its support b + n, a convex target its pivot a + n), so the whole is.
  if (!kind || !connected_without(sorted, from)) return std::nullopt;
  return CellMove{from, to, *kind};
}

std::vector<int> legal_controls(const std::vector<Cell>& cells) {
  const std::vector<Cell> sorted = sorted_copy(cells);
  const std::vector<char> ap = articulation_by_module(cells, sorted);
  std::vector<int> out;
  std::vector<int> mine;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    // Connected after a move exactly when the mover is not an articulation point (see legal_control).
    if (ap[i] != 0) continue;
    const Cell from = cells[i];
    const auto occ = [&](Cell c) { return c != from && contains(sorted, c); };
    mine.clear();
    for_each_move(from, occ, [&](Cell to, MoveKind) { mine.push_back(offset_index(to - from)); });
    std::sort(mine.begin(), mine.end());
    for (const int k : mine) out.push_back(static_cast<int>(i) * kMoveOffsets + k);
  }
  return out;
}

const std::vector<std::string>& ompl_search_planner_names() {
  static const std::vector<std::string> names{"LatticeAStar", "LatticeGreedy", "RRT",        "KPIECE1", "EST",
                                              "SST",          "PDST",          "RRTConnect", "PRM"};
  return names;
}

namespace {

// ---------------------------------------------------------------------------------------------------------------
// The goal and its distance.

struct Problem {
  std::vector<Cell> start;                       // by start module
  std::vector<Cell> goal;                        // by goal module
  std::vector<std::int32_t> colour;              // by start module
  std::vector<std::vector<Cell>> goal_by_colour; // sorted
  std::vector<Cell> target;                      // by start module: its goal cell under the initial assignment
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

// Move distance over the surface of `sorted` (all modules in place, the movers' own absence ignored: this only
// ranks moves) from every reachable empty cell to the nearest of `sources`.
std::unordered_map<Cell, int, graph::CellHash> surface_flood(const std::vector<Cell>& sorted,
                                                             const std::vector<Cell>& sources) {
  std::unordered_map<Cell, int, graph::CellHash> dist;
  std::deque<Cell> queue;
  for (const Cell c : sources) {
    if (contains(sorted, c) || dist.contains(c)) continue;
    dist.emplace(c, 0);
    queue.push_back(c);
  }
  const auto occ = [&](Cell c) { return contains(sorted, c); };
  while (!queue.empty()) {
    const Cell c = queue.front();
    queue.pop_front();
    const int d = dist.at(c);
    for_each_move(c, occ, [&](Cell to, MoveKind) {
      if (dist.emplace(to, d + 1).second) queue.push_back(to);
    });
  }
  return dist;
}

RankedMoves rank_moves(const Problem& pb, const std::vector<Cell>& cells) {
  constexpr int kFar = 1 << 20;
  const std::vector<Cell> sorted = sorted_copy(cells);
  const std::vector<char> ap = articulation_by_module(cells, sorted);
  std::vector<std::unordered_map<Cell, int, graph::CellHash>> flood(pb.goal_by_colour.size());
  std::vector<char> flooded(pb.goal_by_colour.size(), 0);
  std::vector<std::size_t> share(pb.members.size());
  for (std::size_t k = 0; k < share.size(); ++k) share[k] = pb.colour_bound(cells, k);
  struct Entry {
    int klass;
    int reach;
    long change;
    int control;
  };
  std::vector<Entry> entries;
  std::vector<Cell> next = cells;
  std::vector<std::pair<Cell, int>> mine;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (ap[i] != 0) continue;
    const Cell from = cells[i];
    const auto occ = [&](Cell c) { return c != from && contains(sorted, c); };
    mine.clear();
    for_each_move(from, occ, [&](Cell to, MoveKind) { mine.emplace_back(to, offset_index(to - from)); });
    if (mine.empty()) continue;
    const auto k = static_cast<std::size_t>(pb.colour[i]);
    const bool settled = pb.settled(cells, i);
    if (!settled && flooded[k] == 0) {
      flood[k] = surface_flood(sorted, pb.goal_by_colour[k]);
      flooded[k] = 1;
    }
    int best = kFar;
    std::vector<int> reach(mine.size(), kFar);
    for (std::size_t j = 0; j < mine.size() && !settled; ++j) {
      const auto it = flood[k].find(mine[j].first);
      if (it != flood[k].end()) reach[j] = it->second;
      best = std::min(best, reach[j]);
    }
    for (std::size_t j = 0; j < mine.size(); ++j) {
      next[i] = mine[j].first;
      const long change = static_cast<long>(pb.colour_bound(next, k)) - static_cast<long>(share[k]);
      next[i] = from;
      const int klass = settled ? 2 : (reach[j] == best && best < kFar ? 0 : 1);
      entries.push_back({klass, reach[j], change, static_cast<int>(i) * kMoveOffsets + mine[j].second});
    }
  }
  std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) {
    if (a.klass != b.klass) return a.klass < b.klass;
    if (a.reach != b.reach) return a.reach < b.reach;
    if (a.change != b.change) return a.change < b.change;
    return a.control < b.control;
  });
  RankedMoves out;
  for (const Entry& e : entries) {
    out.controls.push_back(e.control);
    if (e.klass == 0) ++out.improving;
  }
  return out;
}

// rank_moves for the last few configurations asked about: a planner's sampler and the propagator ask about the
// same state in turn (RRT's steering samples several controls from one state).
class RankCache {
public:
  explicit RankCache(std::shared_ptr<const Problem> problem) : problem_(std::move(problem)) {}
  const RankedMoves& of(const std::vector<Cell>& cells) const {
    for (const auto& [key, value] : entries_) {
      if (key == cells) return value;
    }
    next_ = (next_ + 1) % kSize;
    if (entries_.size() < kSize) {
      entries_.emplace_back(cells, rank_moves(*problem_, cells));
      return entries_.back().second;
    }
    entries_[next_] = {cells, rank_moves(*problem_, cells)};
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

private:
  static constexpr std::size_t kSize = 8;
  std::shared_ptr<const Problem> problem_;
  mutable std::vector<std::pair<std::vector<Cell>, RankedMoves>> entries_;
  mutable std::size_t next_ = 0;
};

// ---------------------------------------------------------------------------------------------------------------
// The configuration state space.

class ConfigState : public ob::State {
public:
  std::vector<Cell> cells;  // by start module
  bool valid = true;        // false: the result of an illegal control (never stored by a planner)
};

const std::vector<Cell>& cells_of(const ob::State* s) { return s->as<ConfigState>()->cells; }
std::vector<Cell>& cells_of(ob::State* s) { return s->as<ConfigState>()->cells; }

// A random walk of legal moves.
std::vector<Cell> walk(std::vector<Cell> cells, std::size_t steps, ompl::RNG& rng) {
  for (std::size_t s = 0; s < steps; ++s) {
    const std::vector<int> legal = legal_controls(cells);
    if (legal.empty()) break;
    const int c = legal[static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(legal.size()) - 1))];
    {
      const auto i = static_cast<std::size_t>(c / kMoveOffsets);
      cells[i] = cells[i] + move_offset(c % kMoveOffsets);
    }
  }
  return cells;
}

class ConfigSampler : public ob::StateSampler {
public:
  ConfigSampler(const ob::StateSpace* space, std::shared_ptr<const Problem> problem)
      : ob::StateSampler(space), problem_(std::move(problem)) {}
  // Uniform over the walks of up to kWalk moves from the start or from the goal (under the initial assignment).
  void sampleUniform(ob::State* state) override {
    const std::vector<Cell>& from = rng_.uniformBool() ? problem_->start : problem_->target;
    set(state, walk(from, static_cast<std::size_t>(rng_.uniformInt(0, kWalk)), rng_));
  }
  // One move changes the distance by one, so `distance` moves stay within it.
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto steps = static_cast<std::size_t>(std::clamp(std::floor(distance), 0.0, static_cast<double>(kWalk)));
    set(state, walk(cells_of(near), static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(steps))), rng_));
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    sampleUniformNear(state, mean, std_dev);
  }

private:
  static constexpr int kWalk = 12;
  static void set(ob::State* state, std::vector<Cell> cells) {
    cells_of(state) = std::move(cells);
    state->as<ConfigState>()->valid = true;
  }
  std::shared_ptr<const Problem> problem_;
};

// (labelled lower bound to the goal, modules off a goal cell of their colour): KPIECE1's and PDST's grid.
class ConfigProjection : public ob::ProjectionEvaluator {
public:
  ConfigProjection(const ob::StateSpace* space, std::shared_ptr<const Problem> problem)
      : ob::ProjectionEvaluator(space), problem_(std::move(problem)) {}
  unsigned int getDimension() const override { return 2; }
  void defaultCellSizes() override { cellSizes_ = {1.0, 1.0}; }
  void project(const ob::State* state, Eigen::Ref<Eigen::VectorXd> projection) const override {
    projection[0] = static_cast<double>(problem_->bound(cells_of(state)));
    projection[1] = static_cast<double>(problem_->off_goal(cells_of(state)));
  }

private:
  std::shared_ptr<const Problem> problem_;
};

class ConfigSpace : public ob::StateSpace {
public:
  explicit ConfigSpace(std::shared_ptr<const Problem> problem)
      : modules_(problem->start.size()), problem_(std::move(problem)) {
    setName("LabelledLatticeConfigurations");
  }
  bool isDiscrete() const override { return true; }
  unsigned int getDimension() const override { return static_cast<unsigned int>(3 * modules_); }
  double getMaximumExtent() const override { return static_cast<double>(modules_ * (4 * modules_ + 64)); }
  double getMeasure() const override { return getMaximumExtent(); }
  void enforceBounds(ob::State*) const override {}
  bool satisfiesBounds(const ob::State* s) const override { return cells_of(s).size() == modules_; }
  void copyState(ob::State* destination, const ob::State* source) const override {
    destination->as<ConfigState>()->cells = cells_of(source);
    destination->as<ConfigState>()->valid = source->as<ConfigState>()->valid;
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    return static_cast<double>(problem_->colour_distance(cells_of(a), cells_of(b)));
  }
  bool equalStates(const ob::State* a, const ob::State* b) const override { return cells_of(a) == cells_of(b); }
  // Discrete states: the first half of a motion is its origin, the second its end.
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    copyState(state, t < 0.5 ? from : to);
  }
  ob::StateSamplerPtr allocDefaultStateSampler() const override {
    return std::make_shared<ConfigSampler>(this, problem_);
  }
  void registerProjections() override {
    registerDefaultProjection(std::make_shared<ConfigProjection>(this, problem_));
  }
  unsigned int getSerializationLength() const override {
    return static_cast<unsigned int>(3 * modules_ * sizeof(int));
  }
  void serialize(void* serialization, const ob::State* state) const override {
    auto* out = static_cast<int*>(serialization);
    for (const Cell c : cells_of(state)) {
      *out++ = c.x;
      *out++ = c.y;
      *out++ = c.z;
    }
  }
  void deserialize(ob::State* state, const void* serialization) const override {
    const auto* in = static_cast<const int*>(serialization);
    std::vector<Cell>& cells = cells_of(state);
    cells.assign(modules_, Cell{});
    for (Cell& c : cells) {
      c.x = *in++;
      c.y = *in++;
      c.z = *in++;
    }
    state->as<ConfigState>()->valid = true;
  }
  ob::State* allocState() const override { return new ConfigState; }
  void freeState(ob::State* state) const override { delete state->as<ConfigState>(); }

private:
  std::size_t modules_;
  std::shared_ptr<const Problem> problem_;
};

class ConfigGoal : public ob::GoalSampleableRegion {
public:
  ConfigGoal(const ob::SpaceInformationPtr& si, std::shared_ptr<const Problem> problem)
      : ob::GoalSampleableRegion(si), problem_(std::move(problem)) {
    setThreshold(0.5);  // GoalRegion accepts distances strictly below the threshold; bounds are integers
  }
  double distanceGoal(const ob::State* st) const override {
    return static_cast<double>(problem_->bound(cells_of(st)));
  }
  bool isSatisfied(const ob::State* st) const override { return problem_->bound(cells_of(st)) == 0; }
  bool isSatisfied(const ob::State* st, double* distance) const override {
    const std::size_t b = problem_->bound(cells_of(st));
    if (distance != nullptr) *distance = static_cast<double>(b);
    return b == 0;
  }
  void sampleGoal(ob::State* st) const override {
    cells_of(st) = problem_->target;
    st->as<ConfigState>()->valid = true;
  }
  unsigned int maxSampleCount() const override { return 1; }

private:
  std::shared_ptr<const Problem> problem_;
};

int control_value(const oc::Control* c) { return c->as<oc::DiscreteControlSpace::ControlType>()->value; }
void set_control(oc::Control* c, int value) { c->as<oc::DiscreteControlSpace::ControlType>()->value = value; }

// Draws control values (ranks, see rank_moves). With the state: mostly (1 - kUniformShare) among the moves that
// follow a shortest surface route of a module off the goal, else uniformly among the legal moves. Without it (OMPL
// 1.5's SST asks so): half of the time one of the top kTopRanks ranks, else uniformly over every value, of which
// those past the state's legal moves are illegal and rejected by the propagator.
class MoveSampler : public oc::ControlSampler {
public:
  MoveSampler(const oc::ControlSpace* space, std::shared_ptr<const Problem> problem, std::shared_ptr<const RankCache> ranks)
      : oc::ControlSampler(space), problem_(std::move(problem)), ranks_(std::move(ranks)) {}
  void sample(oc::Control* control) override {
    if (rng_.uniformBool()) {
      set_control(control, rng_.uniformInt(0, kTopRanks - 1));
    } else {
      set_control(control, rng_.uniformInt(0, static_cast<int>(problem_->start.size()) * kMoveOffsets - 1));
    }
  }
  void sample(oc::Control* control, const ob::State* state) override {
    const RankedMoves& ranked = ranks_->of(cells_of(state));
    if (ranked.controls.empty()) {
      sample(control);
      return;
    }
    if (ranked.improving > 0 && rng_.uniform01() >= kUniformShare) {
      set_control(control, rng_.uniformInt(0, static_cast<int>(ranked.improving) - 1));
    } else {
      set_control(control, rng_.uniformInt(0, static_cast<int>(ranked.controls.size()) - 1));
    }
  }
  void sampleNext(oc::Control* control, const oc::Control*) override { sample(control); }
  void sampleNext(oc::Control* control, const oc::Control*, const ob::State* state) override { sample(control, state); }
  // The share of uniform draws among the legal moves; the rest follow a shortest surface route.
  static constexpr double kUniformShare = 0.3;
  static constexpr int kTopRanks = 3;

private:
  std::shared_ptr<const Problem> problem_;
  std::shared_ptr<const RankCache> ranks_;
};

// Applies a control (a rank) when it names a legal move of the state; otherwise leaves an invalid state.
class MovePropagator : public oc::StatePropagator {
public:
  MovePropagator(oc::SpaceInformation* si, std::shared_ptr<const RankCache> ranks)
      : oc::StatePropagator(si), ranks_(std::move(ranks)) {}
  void propagate(const ob::State* state, const oc::Control* control, double, ob::State* result) const override {
    std::vector<Cell> cells = cells_of(state);
    bool ok = state->as<ConfigState>()->valid;
    if (ok) {
      const std::optional<CellMove> m = ranks_->move(cells, control_value(control));
      if (m) {
        *std::find(cells.begin(), cells.end(), m->from) = m->to;
      } else {
        ok = false;
      }
    }
    cells_of(result) = std::move(cells);
    result->as<ConfigState>()->valid = ok;
    ++propagations_;
  }
  bool canPropagateBackward() const override { return false; }
  [[nodiscard]] std::uint64_t propagations() const { return propagations_; }

private:
  std::shared_ptr<const RankCache> ranks_;
  mutable std::uint64_t propagations_ = 0;
};

struct ControlSetup {
  std::shared_ptr<const Problem> problem;
  std::shared_ptr<const RankCache> ranks;
  std::shared_ptr<oc::SimpleSetup> ss;
  std::shared_ptr<MovePropagator> propagator;
};

void quiet_ompl() {
  static std::once_flag once;
  std::call_once(once, [] { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); });
}

// ompl::RNG's seed generator: reseeded before each planning problem so that the RNGs created after it (planners,
// samplers) draw the same numbers for the same seed. OMPL logs an error when seeds were drawn before (it still
// reseeds), which is expected here: silenced.
void seed_ompl(std::uint64_t seed) {
  quiet_ompl();
  auto s = static_cast<std::uint32_t>(seed ^ (seed >> 32));
  if (s == 0) s = 0x9e3779b9U;
  const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(s);
  ompl::msg::setLogLevel(level);
}

// A control is applied for 1 to kMaxControlDuration steps, each step re-ranking the moves of the state it reached:
// rank 0 repeated follows the guidance for several moves in one tree edge.
constexpr unsigned int kMaxControlDuration = 5;

ControlSetup make_control_setup(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                                const Prices* prices) {
  ControlSetup out;
  auto problem_with_prices = std::make_shared<Problem>(start, goal, colours);
  if (prices) problem_with_prices->prices = *prices;
  out.problem = std::move(problem_with_prices);
  auto space = std::make_shared<ConfigSpace>(out.problem);
  const int controls = static_cast<int>(start.size()) * kMoveOffsets;
  // Ranks 0 .. controls - 1, then the same count of raw (module, offset) values (RankCache::raw_base).
  auto cspace = std::make_shared<oc::DiscreteControlSpace>(space, 0, 2 * controls - 1);
  auto problem = out.problem;
  out.ranks = std::make_shared<RankCache>(out.problem);
  auto ranks = out.ranks;
  cspace->setControlSamplerAllocator([problem, ranks](const oc::ControlSpace* cs) -> oc::ControlSamplerPtr {
    return std::make_shared<MoveSampler>(cs, problem, ranks);
  });
  out.ss = std::make_shared<oc::SimpleSetup>(cspace);
  const oc::SpaceInformationPtr& si = out.ss->getSpaceInformation();
  out.propagator = std::make_shared<MovePropagator>(si.get(), out.ranks);
  out.ss->setStatePropagator(out.propagator);
  out.ss->setStateValidityChecker([](const ob::State* st) { return st->as<ConfigState>()->valid; });
  si->setPropagationStepSize(1.0);
  si->setMinMaxControlDuration(1, kMaxControlDuration);
  // RRT steers with the best of a few sampled legal moves towards its random target.
  si->setDirectedControlSamplerAllocator([](const oc::SpaceInformation* s) -> oc::DirectedControlSamplerPtr {
    return std::make_shared<oc::SimpleDirectedControlSampler>(s, 8);
  });
  ob::ScopedState<> a(space);
  cells_of(a.get()) = start;
  out.ss->setStartState(a);
  out.ss->setGoal(std::make_shared<ConfigGoal>(si, out.problem));
  // Any solution will do (SST, an optimizing planner, stops at its first one instead of running to the limit).
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
  objective->setCostThreshold(objective->infiniteCost());
  out.ss->getProblemDefinition()->setOptimizationObjective(objective);
  return out;
}

// The labelled cell moves of a control path, replayed from its first state; nothing when a control is illegal
// (a planner bug: plan() would reject the plan anyway).
std::optional<std::vector<CellMove>> moves_of(const oc::PathControl& path, double step, const RankCache& ranks) {
  std::vector<CellMove> moves;
  if (path.getStateCount() == 0) return moves;
  std::vector<Cell> cells = cells_of(path.getState(0));
  for (std::size_t j = 0; j < path.getControlCount(); ++j) {
    const int c = control_value(path.getControl(static_cast<unsigned int>(j)));
    const auto steps = std::max<long>(1, std::lround(path.getControlDuration(static_cast<unsigned int>(j)) / step));
    for (long s = 0; s < steps; ++s) {
      const std::optional<CellMove> m = ranks.move(cells, c);
      if (!m) return std::nullopt;
      *std::find(cells.begin(), cells.end(), m->from) = m->to;
      moves.push_back(*m);
    }
  }
  return moves;
}

// A control path of labelled moves (module, to) from `start`.
std::shared_ptr<oc::PathControl> path_of(const oc::SpaceInformationPtr& si, const std::vector<Cell>& start,
                                         const std::vector<std::pair<std::size_t, Cell>>& moves, const RankCache& ranks) {
  auto path = std::make_shared<oc::PathControl>(si);
  ob::State* cur = si->allocState();
  oc::Control* control = si->allocControl();
  cells_of(cur) = start;
  path->append(cur);
  for (const auto& [i, to] : moves) {
    set_control(control, ranks.raw_control(cells_of(cur), i, to));
    cells_of(cur)[i] = to;
    path->append(cur, control, si->getPropagationStepSize());
  }
  si->freeControl(control);
  si->freeState(cur);
  return path;
}

// ---------------------------------------------------------------------------------------------------------------
// Our searches behind OMPL's Planner API (the problem's labels come with the planner).

class LatticePlanner : public ob::Planner {
public:
  enum class Kind { astar, greedy };
  LatticePlanner(const oc::SpaceInformationPtr& si, Kind kind, std::uint64_t seed, std::shared_ptr<const Problem> problem)
      : ob::Planner(si, kind == Kind::astar ? "LatticeAStar" : "LatticeGreedy"),
        siC_(si),
        kind_(kind),
        seed_(seed),
        problem_(std::move(problem)) {
    specs_.approximateSolutions = false;
    specs_.directed = true;
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    const ob::State* start = pis_.nextStart();
    if (start == nullptr) return ob::PlannerStatus::INVALID_START;
    MRS_ASSERT(cells_of(start) == problem_->start, "planner labels for another start");
    const StopFn stop = [&ptc] { return static_cast<bool>(ptc); };
    const SearchOutcome out =
        kind_ == Kind::astar ? astar_search(problem_->start, problem_->goal, problem_->colours, kWeight, 5'000'000, stop)
                             : greedy_with_restarts(problem_->start, problem_->goal, problem_->colours, seed_, stop,
                                                    problem_->prices.empty() ? nullptr : &problem_->prices);
    expanded_ = out.expanded;
    if (!out.moves) return ptc ? ob::PlannerStatus::TIMEOUT : ob::PlannerStatus::ABORT;
    std::vector<Cell> cells = problem_->start;
    std::vector<std::pair<std::size_t, Cell>> labelled;
    for (const CellMove& m : *out.moves) {
      const auto i = static_cast<std::size_t>(std::find(cells.begin(), cells.end(), m.from) - cells.begin());
      MRS_ASSERT(i < cells.size(), "a planner moved a module from an empty cell");
      cells[i] = m.to;
      labelled.emplace_back(i, m.to);
    }
    pdef_->addSolutionPath(path_of(siC_, problem_->start, labelled, RankCache(problem_)), false, 0.0, getName());
    return ob::PlannerStatus::EXACT_SOLUTION;
  }
  [[nodiscard]] std::uint64_t expanded() const { return expanded_; }
  static constexpr double kWeight = 2.0;

private:
  oc::SpaceInformationPtr siC_;
  Kind kind_;
  std::uint64_t seed_;
  std::shared_ptr<const Problem> problem_;
  std::uint64_t expanded_ = 0;
};

// ---------------------------------------------------------------------------------------------------------------
// One module routed over the surface of the others by an OMPL geometric planner.

class CellState : public ob::State {
public:
  Cell cell;
};
Cell cell_of(const ob::State* s) { return s->as<CellState>()->cell; }

// The empty cells face-adjacent to the fixed modules `rest` (sorted): where the moving module can be.
class SurfaceSampler : public ob::StateSampler {
public:
  SurfaceSampler(const ob::StateSpace* space, const std::vector<Cell>* cells) : ob::StateSampler(space), cells_(cells) {}
  void sampleUniform(ob::State* state) override {
    state->as<CellState>()->cell = (*cells_)[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(cells_->size()) - 1))];
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    std::vector<Cell> close;
    for (const Cell c : *cells_) {
      if (move_distance(c, cell_of(near)) <= distance) close.push_back(c);
    }
    state->as<CellState>()->cell =
        close.empty() ? cell_of(near) : close[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(close.size()) - 1))];
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double std_dev) override {
    sampleUniformNear(state, mean, std_dev);
  }

private:
  const std::vector<Cell>* cells_;
};

class SurfaceSpace : public ob::StateSpace {
public:
  explicit SurfaceSpace(std::vector<Cell> cells) : cells_(std::move(cells)) { setName("SurfaceCells"); }
  bool isDiscrete() const override { return true; }
  unsigned int getDimension() const override { return 3; }
  double getMaximumExtent() const override { return 4.0 * static_cast<double>(cells_.size()) + 1.0; }
  double getMeasure() const override { return static_cast<double>(cells_.size()); }
  void enforceBounds(ob::State*) const override {}
  bool satisfiesBounds(const ob::State*) const override { return true; }
  void copyState(ob::State* destination, const ob::State* source) const override {
    destination->as<CellState>()->cell = cell_of(source);
  }
  double distance(const ob::State* a, const ob::State* b) const override {
    return static_cast<double>(move_distance(cell_of(a), cell_of(b)));
  }
  bool equalStates(const ob::State* a, const ob::State* b) const override { return cell_of(a) == cell_of(b); }
  void interpolate(const ob::State* from, const ob::State* to, double t, ob::State* state) const override {
    copyState(state, t < 0.5 ? from : to);
  }
  ob::StateSamplerPtr allocDefaultStateSampler() const override { return std::make_shared<SurfaceSampler>(this, &cells_); }
  unsigned int getSerializationLength() const override { return 3 * sizeof(int); }
  void serialize(void* serialization, const ob::State* state) const override {
    auto* out = static_cast<int*>(serialization);
    const Cell c = cell_of(state);
    out[0] = c.x;
    out[1] = c.y;
    out[2] = c.z;
  }
  void deserialize(ob::State* state, const void* serialization) const override {
    const auto* in = static_cast<const int*>(serialization);
    state->as<CellState>()->cell = Cell{in[0], in[1], in[2]};
  }
  ob::State* allocState() const override { return new CellState; }
  void freeState(ob::State* state) const override { delete state->as<CellState>(); }

private:
  std::vector<Cell> cells_;
};

// A motion of the moving module is valid when it is one legal sliding-cube move over the fixed modules.
class SurfaceMotionValidator : public ob::MotionValidator {
public:
  SurfaceMotionValidator(const ob::SpaceInformationPtr& si, const std::vector<Cell>* rest)
      : ob::MotionValidator(si), rest_(rest) {}
  bool checkMotion(const ob::State* a, const ob::State* b) const override {
    const Cell from = cell_of(a);
    const Cell to = cell_of(b);
    bool ok = from == to;
    if (!ok) {
      const auto occ = [&](Cell c) { return contains(*rest_, c); };
      for_each_move(from, occ, [&](Cell target, MoveKind) { ok = ok || target == to; });
    }
    ok ? ++valid_ : ++invalid_;
    return ok;
  }
  bool checkMotion(const ob::State* a, const ob::State* b, std::pair<ob::State*, double>& last_valid) const override {
    const bool ok = checkMotion(a, b);
    if (!ok) {
      if (last_valid.first != nullptr) si_->copyState(last_valid.first, a);
      last_valid.second = 0.0;
    }
    return ok;
  }

private:
  const std::vector<Cell>* rest_;
};

enum class Router { rrt_connect, prm };

// The cells module `mover` visits from its cell to `target` with the others fixed, found by OMPL's planner.
std::optional<std::vector<Cell>> route(const std::vector<Cell>& cells, std::size_t mover, Cell target, Router router,
                                       const ob::PlannerTerminationCondition& ptc) {
  std::vector<Cell> rest;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    if (i != mover) rest.push_back(cells[i]);
  }
  std::sort(rest.begin(), rest.end());
  std::vector<Cell> surface;
  for (const Cell c : rest) {
    for (const Cell d : kUnit) {
      if (!contains(rest, c + d)) surface.push_back(c + d);
    }
  }
  std::sort(surface.begin(), surface.end());
  surface.erase(std::unique(surface.begin(), surface.end()), surface.end());
  if (!contains(surface, target) || !contains(surface, cells[mover])) return std::nullopt;
  auto space = std::make_shared<SurfaceSpace>(surface);
  og::SimpleSetup ss(space);
  const ob::SpaceInformationPtr& si = ss.getSpaceInformation();
  ss.setStateValidityChecker([](const ob::State*) { return true; });
  si->setMotionValidator(std::make_shared<SurfaceMotionValidator>(si, &rest));
  ob::ScopedState<> a(space);
  ob::ScopedState<> b(space);
  a->as<CellState>()->cell = cells[mover];
  b->as<CellState>()->cell = target;
  ss.setStartAndGoalStates(a, b, 0.5);
  if (router == Router::rrt_connect) {
    auto p = std::make_shared<og::RRTConnect>(si);
    p->setRange(std::numeric_limits<double>::max());  // no interpolation between discrete cells
    ss.setPlanner(p);
  } else {
    ss.setPlanner(std::make_shared<og::PRM>(si));
  }
  const ob::PlannerStatus status = ss.solve(ob::plannerOrTerminationCondition(ptc, ob::timedPlannerTerminationCondition(1.0)));
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !ss.haveExactSolutionPath()) return std::nullopt;
  std::vector<Cell> out;
  const og::PathGeometric& path = ss.getSolutionPath();
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const Cell c = cell_of(path.getState(static_cast<unsigned int>(k)));
    if (out.empty() || out.back() != c) out.push_back(c);
  }
  return out;
}

// Sequence planner: while the goal is not reached, the nearest (module off goal, empty goal cell of its colour on
// the surface) pairs are tried, each routed by OMPL's geometric planner; when none routes, a few random legal
// moves shake the configuration; a plan grown past its cap restarts from the start.
class SurfacePlanner : public ob::Planner {
public:
  SurfacePlanner(const oc::SpaceInformationPtr& si, Router router, std::shared_ptr<const Problem> problem)
      : ob::Planner(si, router == Router::rrt_connect ? "SurfaceRRTConnect" : "SurfacePRM"),
        siC_(si),
        router_(router),
        problem_(std::move(problem)) {
    specs_.approximateSolutions = false;
    specs_.directed = true;
  }
  ob::PlannerStatus solve(const ob::PlannerTerminationCondition& ptc) override {
    checkValidity();
    const ob::State* start = pis_.nextStart();
    if (start == nullptr) return ob::PlannerStatus::INVALID_START;
    const Problem& pb = *problem_;
    const std::size_t n = pb.start.size();
    const std::size_t cap = 4 * pb.bound(pb.start) + 10 * n + 50;
    std::vector<Cell> cells = pb.start;
    std::vector<std::pair<std::size_t, Cell>> moves;
    while (!ptc) {
      if (pb.bound(cells) == 0) {
        pdef_->addSolutionPath(path_of(siC_, pb.start, moves, RankCache(problem_)), false, 0.0, getName());
        return ob::PlannerStatus::EXACT_SOLUTION;
      }
      if (moves.size() > cap) {
        cells = pb.start;
        moves.clear();
      }
      const std::vector<Cell> sorted = sorted_copy(cells);
      struct Candidate {
        int distance;
        double tie;
        std::size_t module;
        Cell target;
      };
      std::vector<Candidate> candidates;
      for (std::size_t i = 0; i < n; ++i) {
        if (pb.settled(cells, i) || !connected_without(sorted, cells[i])) continue;
        for (const Cell g : pb.goal_by_colour[static_cast<std::size_t>(pb.colour[i])]) {
          if (!contains(sorted, g)) candidates.push_back({move_distance(cells[i], g), rng_.uniform01(), i, g});
        }
      }
      std::sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
        return a.distance != b.distance ? a.distance < b.distance : a.tie < b.tie;
      });
      bool routed = false;
      for (std::size_t k = 0; k < candidates.size() && k < kTries && !ptc; ++k) {
        const Candidate& c = candidates[k];
        const auto path = route(cells, c.module, c.target, router_, ptc);
        if (!path) continue;
        for (std::size_t s = 1; s < path->size(); ++s) moves.emplace_back(c.module, (*path)[s]);
        cells[c.module] = c.target;
        routed = true;
        break;
      }
      if (routed) continue;
      // Stuck: a few random legal moves.
      const int shakes = rng_.uniformInt(1, 3);
      for (int s = 0; s < shakes; ++s) {
        const std::vector<int> legal = legal_controls(cells);
        if (legal.empty()) break;
        const int c = legal[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(legal.size()) - 1))];
        const auto i = static_cast<std::size_t>(c / kMoveOffsets);
        cells[i] = cells[i] + move_offset(c % kMoveOffsets);
        moves.emplace_back(i, cells[i]);
      }
    }
    return ob::PlannerStatus::TIMEOUT;
  }

private:
  static constexpr std::size_t kTries = 6;
  oc::SpaceInformationPtr siC_;
  Router router_;
  std::shared_ptr<const Problem> problem_;
  ompl::RNG rng_;
};

// One of OMPL's control planners with its goal bias (the share of samples drawn from the goal region).
template <class OmplPlanner>
ob::PlannerPtr with_goal_bias(const oc::SpaceInformationPtr& si, double bias) {
  auto p = std::make_shared<OmplPlanner>(si);
  p->setGoalBias(bias);
  return p;
}

ob::PlannerPtr make_planner(const std::string& name, const ControlSetup& setup, std::uint64_t seed) {
  const oc::SpaceInformationPtr& si = setup.ss->getSpaceInformation();
  if (name == "LatticeAStar") return std::make_shared<LatticePlanner>(si, LatticePlanner::Kind::astar, seed, setup.problem);
  if (name == "LatticeGreedy") return std::make_shared<LatticePlanner>(si, LatticePlanner::Kind::greedy, seed, setup.problem);
  if (name == "RRT") return with_goal_bias<oc::RRT>(si, 0.2);
  if (name == "KPIECE1") return with_goal_bias<oc::KPIECE1>(si, 0.3);
  if (name == "EST") return with_goal_bias<oc::EST>(si, 0.2);
  if (name == "SST") return with_goal_bias<oc::SST>(si, 0.5);
  if (name == "PDST") return with_goal_bias<oc::PDST>(si, 0.2);
  if (name == "RRTConnect") return std::make_shared<SurfacePlanner>(si, Router::rrt_connect, setup.problem);
  if (name == "PRM") return std::make_shared<SurfacePlanner>(si, Router::prm, setup.problem);
  std::string list;
  for (const std::string& n : ompl_planner_names()) list += (list.empty() ? "" : ", ") + n;
  throw InputError("plan", "ompl_planner", "unknown OMPL planner '" + name + "'; expected one of " + list);
}

}  // namespace

SearchOutcome ompl_search(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                          const std::string& planner_name, double seconds, std::uint64_t seed, const Prices* prices) {
  // Before any OMPL object exists, so that every RNG of this run descends from the seed.
  seed_ompl(seed);
  SearchOutcome out;
  const ControlSetup setup = make_control_setup(start, goal, colours, prices);
  const ob::PlannerPtr planner = make_planner(planner_name, setup, seed);
  setup.ss->setPlanner(planner);
  const ob::PlannerStatus status = setup.ss->solve(seconds);
  out.expanded = setup.propagator->propagations();
  if (const auto* ours = dynamic_cast<const LatticePlanner*>(planner.get())) out.expanded = ours->expanded();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !setup.ss->haveExactSolutionPath()) {
    out.note = "ompl " + planner_name + ": " + status.asString();
    return out;
  }
  out.moves = moves_of(setup.ss->getSolutionPath(), setup.ss->getSpaceInformation()->getPropagationStepSize(), *setup.ranks);
  out.note = out.moves ? "ompl " + planner_name : "ompl " + planner_name + ": the solution replays an illegal control";
  return out;
}

}  // namespace mrs::planning::detail

namespace mrs::planning {

const std::vector<std::string>& ompl_planner_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> all{"auto"};
    for (const std::string& n : detail::ompl_search_planner_names()) all.push_back(n);
    return all;
  }();
  return names;
}

namespace {

// The plan of labelled cell moves, its assignment read off the final cells, checked against the (placed) goal.
Plan checked_plan(const graph::Configuration& start, const graph::Configuration& goal,
                  const std::vector<detail::CellMove>& cell_moves) {
  Plan p;
  std::vector<graph::Cell> where = start.cells();
  for (const detail::CellMove& m : cell_moves) {
    const auto i = static_cast<std::size_t>(std::find(where.begin(), where.end(), m.from) - where.begin());
    if (i >= where.size()) return Plan{};
    where[i] = m.to;
    p.moves.push_back({graph::ModuleId{static_cast<std::uint32_t>(i)}, m.from, m.to, m.kind});
  }
  p.actions.assign(start.module_count(), 0);
  for (const Move& m : p.moves) ++p.actions[m.module.index()];
  for (const graph::Cell g : goal.cells()) {
    const auto i = static_cast<std::size_t>(std::find(where.begin(), where.end(), g) - where.begin());
    p.assignment.push_back(graph::ModuleId{static_cast<std::uint32_t>(i)});
  }
  p.verified = !verify_labelled(start, goal, p).has_value();
  return p;
}

}  // namespace

std::string run_ompl_benchmark(const graph::Configuration& start, const graph::Configuration& goal,
                               const OmplBenchmarkParams& params) {
  detail::seed_ompl(params.seed);
  detail::Prices prices;
  const AssignmentResult assignment =
      detail::min_cost_assignment_until(start, goal, kExactAssignmentLimit, {}, &prices);
  if (assignment.shortage) throw InputError("ompl benchmark", "goal", *assignment.shortage);
  const detail::Colours colours = detail::colours_of(goal, assignment.goal_of);
  const detail::ControlSetup setup = detail::make_control_setup(start.cells(), goal.cells(), colours, &prices);
  ompl::tools::Benchmark bench(*setup.ss, params.experiment);
  for (const std::string& name : params.planners) bench.addPlanner(detail::make_planner(name, setup, params.seed));
  // Our counters in the log, read back by read_ompl_benchmark_log: the solution's moves, whether the independent
  // plan checker (labelled, with the function check) accepted it, and the instance's lower bound.
  const std::size_t bound = assignment.lower_bound;
  bench.setPostRunEvent([&setup, &start, &goal, bound](const ob::PlannerPtr&, ompl::tools::Benchmark::RunProperties& run) {
    run["bound INTEGER"] = std::to_string(bound);
    run["moves INTEGER"] = "";
    run["checked BOOLEAN"] = "0";
    if (!setup.ss->haveExactSolutionPath()) return;
    const auto moves = detail::moves_of(setup.ss->getSolutionPath(), setup.ss->getSpaceInformation()->getPropagationStepSize(), *setup.ranks);
    if (!moves) return;
    const Plan p = checked_plan(start, goal, *moves);
    run["moves INTEGER"] = std::to_string(p.moves.size());
    run["checked BOOLEAN"] = p.verified ? "1" : "0";
  });
  ompl::tools::Benchmark::Request request(params.max_seconds, params.max_memory_mb, params.runs);
  request.displayProgress = false;
  request.saveConsoleOutput = false;
  request.simplify = false;  // lattice paths have no shortcuts: a simplifier would interpolate between states
  bench.benchmark(request);
  std::ostringstream log;
  bench.saveResultsToStream(log);
  return log.str();
}

}  // namespace mrs::planning
