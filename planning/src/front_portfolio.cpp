// SPDX-License-Identifier: BSD-3-Clause
// The front planner's portfolio (planning/README.md, "Parallel steps"). Its makespan varies by tens of per cent from
// one variant to the next, chaotically, so up to kPortfolioModules modules several run and the best is kept.
//
// Backwards: every sliding-cube move is reversible with the same supports or pivot (a convex transition's corner and
// pivot swap roles with the same cells), so a parallel step played backwards is a parallel step: the same modules
// stay, the same cells are used, the configurations are the same in reverse order. The fronts planned from the
// placed goal into the start, each step and each move reversed and the modules renamed by where they end, are a plan
// of the start into the goal. Taking a shape apart front by front is sometimes faster than building it.
//
// Re-timing: each complete variant's moves are re-packed by schedule() and kept so when that has fewer steps.
#include "front_portfolio.hpp"

#include <algorithm>
#include <array>
#include <cstdint>
#include <deque>
#include <limits>
#include <tuple>
#include <unordered_map>
#include <unordered_set>
#include <utility>
#include <vector>

#include "search.hpp"

namespace mrs::planning::detail {
namespace {

constexpr std::size_t kPortfolioModules = 300;
// Up to this many modules, eight more backward runs at power 3 with other tie seeds (a front run costs a tenth of a
// second or two there, and the makespan varies by tens of per cent with the seed).
constexpr std::size_t kMoreSeedsModules = 150;
// Above this many modules the one run claims its holes (large_fronts()).
constexpr std::size_t kClaimedModules = 1000;
// A complete variant may plan up to steps / kRetimedSlack more steps than the best re-timed plan so far.
constexpr std::size_t kRetimedSlack = 4;

// The one run above kClaimedModules: claimed targets in two rounds, every connectivity search made, stopped when 10
// steps settle fewer than 30 modules. Measured on the 4000-module polycube pair (seed 1 -> 2, as given), the fronts
// then finished by plan() and re-packed: the nearest holes with 16 searches a step 243 steps (no gain over the
// packing); unbounded searches 206; claimed in 2 rounds 221, stopped at 10/20 177, at 10/30 164, at 20/40 197
// (chaotic: the settings are the best of six, on that pair).
FrontParams large_fronts() {
  FrontParams p;
  p.targets = FrontParams::Targets::claimed;
  p.claim_rounds = 2;
  p.connectivity_searches = SIZE_MAX;
  p.stall_window = 10;
  p.stall_settled = 30;
  return p;
}

// The complete backward plan `b` (goal modules, from the placed goal into the start) as a forward plan of the
// start's modules: start module s plays the goal module that ends the backward plan on s's cell.
FrontPlan reversed(const FrontPlan& b, const graph::Pose& placement, std::size_t n) {
  // b.plan.assignment[s] = the goal module on start cell s at the end of the backward plan.
  std::vector<graph::ModuleId> start_of(n, graph::ModuleId{0});
  for (std::size_t s = 0; s < n; ++s)
    start_of[b.plan.assignment[s].index()] = graph::ModuleId{static_cast<std::uint32_t>(s)};
  FrontPlan out;
  out.complete = true;
  Plan& p = out.plan;
  p.placement = placement;
  p.actions.assign(n, 0);
  p.steps.emplace();
  const std::size_t total = b.plan.moves.size();
  for (std::size_t i = total; i-- > 0;) {
    const Move& m = b.plan.moves[i];
    const graph::ModuleId s = start_of[m.module.index()];
    p.moves.push_back({s, m.to, m.from, m.kind});
    ++p.actions[s.index()];
  }
  for (std::size_t k = b.plan.steps->size(); k-- > 0;) {
    std::vector<std::size_t> step;
    for (const std::size_t i : (*b.plan.steps)[k]) step.push_back(total - 1 - i);
    std::sort(step.begin(), step.end());
    p.steps->push_back(std::move(step));
  }
  p.assignment = std::move(start_of);
  return out;
}

// A complete front plan re-packed by schedule(): the same moves, each as early as the cells it uses and leans on
// allow. A front step moves a module only down its field and only if no other move of the step took its cells, so a
// module held up one step delays every move of its route; re-timed, those moves run as soon as their cells are
// free (table -> cane: 92 steps as planned, 75 re-timed). Kept when it has fewer steps.
void retime(const graph::Configuration& start, const mrs::Deadline& deadline, FrontPlan& f) {
  ScheduleParams sp;
  sp.deadline = deadline;
  ScheduleResult s = schedule(start, f.plan, sp);
  if (!s.sequential && s.plan.steps->size() < f.plan.steps->size()) f.plan = std::move(s.plan);
}

using CellSet = std::unordered_set<graph::Cell, graph::CellHash>;

// The breadth-first depth of `cells` (face neighbours) from those of them that `other` holds; SIZE_MAX when none.
std::size_t depth_from_shared(const std::vector<graph::Cell>& cells, const CellSet& other) {
  std::unordered_map<graph::Cell, std::size_t, graph::CellHash> depth;
  std::deque<graph::Cell> queue;
  for (const graph::Cell c : cells) {
    const bool shared = other.contains(c);
    depth.emplace(c, shared ? 0 : SIZE_MAX);
    if (shared) queue.push_back(c);
  }
  if (queue.empty()) return SIZE_MAX;
  constexpr std::array<graph::Cell, 6> kFaces{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};
  std::size_t deepest = 0;
  while (!queue.empty()) {
    const graph::Cell c = queue.front();
    queue.pop_front();
    const std::size_t next = depth[c] + 1;
    for (const graph::Cell d : kFaces) {
      const auto it = depth.find(c + d);
      if (it == depth.end() || it->second != SIZE_MAX) continue;
      it->second = next;
      deepest = std::max(deepest, next);
      queue.push_back(c + d);
    }
  }
  return deepest;
}

}  // namespace

std::size_t layers(const graph::Configuration& start, const graph::Configuration& placed_goal) {
  const std::vector<graph::Cell> s = start.cells();
  const std::vector<graph::Cell> g = placed_goal.cells();
  const CellSet start_set(s.begin(), s.end());
  const CellSet goal_set(g.begin(), g.end());
  const std::size_t build = depth_from_shared(g, start_set);
  if (build == SIZE_MAX) return SIZE_MAX;
  return std::max(build, depth_from_shared(s, goal_set));
}

std::vector<graph::Pose> shallower_placements(const graph::Configuration& start, const graph::Configuration& goal,
                                              const graph::Pose& chosen, std::size_t pool, std::size_t count) {
  const std::size_t chosen_layers = layers(start, apply_placement(goal, chosen));
  // (layers, bound, overlap rank) per candidate; the overlap order is the tie-break of last resort.
  std::vector<std::tuple<std::size_t, std::size_t, std::size_t>> ranked;
  const std::vector<graph::Pose> candidates = overlap_placements(start, goal, pool);
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    if (candidates[k] == chosen) continue;
    const std::size_t l = layers(start, apply_placement(goal, candidates[k]));
    if (l >= chosen_layers) continue;
    const std::optional<std::size_t> bound = bottleneck_bound(start, goal, candidates[k]);
    ranked.emplace_back(l, bound.value_or(SIZE_MAX), k);
  }
  std::sort(ranked.begin(), ranked.end());
  std::vector<graph::Pose> out;
  for (std::size_t i = 0; i < ranked.size() && i < count; ++i) out.push_back(candidates[std::get<2>(ranked[i])]);
  return out;
}

std::optional<FrontPlan> best_fronts(const graph::Configuration& start, const graph::Configuration& goal,
                                     const graph::Pose& placement, const mrs::Deadline& deadline, std::size_t cap,
                                     bool through_holes_only) {
  struct Variant {
    FrontParams params;
    bool backwards = false;
  };
  std::vector<Variant> variants;
  // Power and tie seed; then every module down the nearest hole's field.
  constexpr std::array<std::pair<int, std::uint64_t>, 7> kAssigned{
      {{3, 0}, {1, 0}, {6, 0}, {2, 0}, {3, 1}, {3, 3}, {6, 2}}};
  for (const bool backwards : {false, true}) {
    for (const auto& [power, seed] : kAssigned) {
      FrontParams p;
      p.power = power;
      p.seed = seed;
      variants.push_back({p, backwards});
    }
    FrontParams nearest;
    nearest.targets = FrontParams::Targets::nearest;
    variants.push_back({nearest, backwards});
  }
  if (start.module_count() <= kMoreSeedsModules) {
    for (std::uint64_t seed = 4; seed < 12; ++seed) {
      FrontParams p;
      p.seed = seed;
      variants.push_back({p, true});
    }
    // Fields through the holes (a mid-air hole approached through the holes that lead to it): table -> cane 75 ->
    // 68 steps, cane -> chair 50 -> 39; twice the time of a plain run, and chaotic too (powers 1 and 2 won nowhere).
    for (const bool backwards : {false, true}) {
      for (const int power : {3, 6}) {
        FrontParams p;
        p.power = power;
        p.through_holes = true;
        variants.push_back({p, backwards});
      }
    }
  }
  // The last four are those through the holes.
  if (through_holes_only && start.module_count() <= kMoreSeedsModules)
    variants.erase(variants.begin(), variants.end() - 4);
  // Above kPortfolioModules one run, nearest holes: one field per hole and step costs too much there.
  if (start.module_count() > kPortfolioModules) {
    Variant only = variants[kAssigned.size()];
    if (start.module_count() > kClaimedModules) only.params = large_fronts();
    variants.assign(1, only);
  }
  std::optional<graph::Configuration> placed_goal;
  std::optional<FrontPlan> best;
  for (const Variant& v : variants) {
    if (deadline.expired()) break;
    std::optional<FrontPlan> f;
    if (v.backwards) {
      if (!placed_goal) placed_goal = apply_placement(goal, placement);
      f = plan_fronts(*placed_goal, start, {}, deadline, cap, v.params);
      if (!f || !f->complete) continue;  // a walled-in backward plan has no forward use
      f = reversed(*f, placement, start.module_count());
    } else {
      f = plan_fronts(start, goal, placement, deadline, cap, v.params);
    }
    if (!f) continue;
    if (f->complete) retime(start, deadline, *f);
    const bool better =
        !best || (f->complete && !best->complete) ||
        (f->complete == best->complete &&
         (f->complete ? f->plan.steps->size() < best->plan.steps->size() : f->unsettled < best->unsettled));
    if (!better) continue;
    const bool done = f->complete && f->plan.steps->empty();  // nothing to move: no variant does better
    // A variant's own steps may be up to a quarter more than its re-timed ones (measured: 92 -> 75), so the cap on
    // the planned steps leaves that much room.
    if (f->complete && !done) cap = std::min(cap, f->plan.steps->size() + f->plan.steps->size() / kRetimedSlack);
    best = std::move(f);
    if (done) break;
  }
  return best;
}

}  // namespace mrs::planning::detail
