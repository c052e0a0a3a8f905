// SPDX-License-Identifier: BSD-3-Clause
// plan()'s portfolio (planning/README.md, "Portfolio"): one ordered list of attempts under one deadline, each
// recorded in PlanResult::attempts (name, outcome, moves, seconds), the answer naming the attempt that produced
// it. For the automatic planner:
//  1. on the chosen placement: A* (small instances), then the greedy's runs (orders and seeds), the gathering
//     into the goal (compaction.cpp, when it suits: gather_suits below), random ties, backwards, weighted A*
//     (greedy_with_restarts below);
//  2. other placements: the next best-overlap translations (overlap, best), or marching the shape in legs (as
//     given);
//  3. the complete fallback (complete.cpp) on the chosen placement, which does not dead-end on connected pairs.
// A forced planner (astar, greedy, ompl, complete) runs steps 1 and 2 with that planner only.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <unordered_set>
#include <utility>

#include "bridge.hpp"
#include "compaction.hpp"
#include "complete.hpp"
#include "repair.hpp"
#include "shorten.hpp"
#include "mrs/core/error.hpp"
#include "mrs/graph/algorithms.hpp"
#include "mrs/planning/plan.hpp"
#include "search.hpp"

namespace mrs::planning {
namespace detail {
using graph::Cell;
namespace {
// The greedy planner's result depends on its move order and tie breaking. Up to kGreedyRestartLimit modules it
// runs kGreedyRestarts times over seeds seed, seed + 1, cycling through four orders: farthest trip first and
// nearest first, each with and without the optimal assignment's prices (priced: movers ranked by reduced cost,
// trips to the target of least distance plus price); it keeps the plan with the fewest moves. Above, it runs
// once, nearest first and priced (or unpriced without prices), and for labelled goals up to
// kLabelledTwoOrdersLimit modules without pairs and once more at the next seed (goals of one colour: with pairs, once
// more unpriced; both dead ends finished, the shorter kept). Farthest first helps the catalogue's furniture shapes,
// where long trips cross flat faces; prices help where nearest-first fills the near holes with the wrong modules
// (random polycubes: 1.78x -> 1.60x the bound at 4000 modules). Up to kPairTravelLimit modules neighbouring modules may
// travel as pairs. If no run succeeds, the same seeds are tried nearest first with random ties (which can avoid a dead
// end; kFallbackRuns of them up to kGreedyRestartLimit modules, kLargeFallbackRuns above: on labelled 300-1000-module
// pairs they dead-ended as the first run did, at 13 s each for 1000), then the problem backwards, then (up to
// kSearchFallbackModules modules) weighted A* with a node limit. A first run that dead-ends is first finished by
// digging (greedy_then_endgame).
constexpr std::size_t kGreedyRestarts = 8;
constexpr std::size_t kGreedyRestartLimit = 200;
constexpr std::size_t kFallbackRuns = 8;
constexpr std::size_t kLargeFallbackRuns = 0;
constexpr std::size_t kSearchFallbackModules = 40;
constexpr std::uint64_t kSearchFallbackNodes = 200'000;
constexpr std::size_t kEndgames = 3;
// Labelled pairs (several colours) above kGreedyRestartLimit and up to this many modules run without pairs (single
// modules only: a pair's roll fills the near holes with whichever two modules travel, and its search is half a run's
// time; on labelled 1000-module random pairs, 5 % wheel and 5 % sense, seeds 1 / 3 / 5 / 7, priced nearest first:
// 2824 / 3625 / 3678 / 3018 moves finished by the endgame with pairs, 2680 / 3390 / 3296 / 2950 without, each run 2-3
// times faster), and get a second forward run, priced nearest first at the next seed (the ties), the shorter of the two
// finished dead ends kept: seed 7 -> 8, 2950 -> 2914 (the unpriced order, the second run before, answered 3156; the
// functional modules not first 2900; pairs 3102). The second runs only when the first, finished by the endgame, is
// above kSecondOrderAbove percent of the bound: the shortening after takes 1.5-4 % off such plans, so a plan finished
// within 1.82x ends within about 1.8x.
constexpr std::size_t kLabelledTwoOrdersLimit = 1000;
constexpr std::size_t kSecondOrderAbove = 182;
// A nudge (nudged_search below) up to this many modules: six one-cell translations, each then 2 x 2 runs.
constexpr std::size_t kNudgeLimit = 200;
constexpr std::uint64_t kNudgeSeeds = 2;

std::string order_name(const GreedyOptions& o, std::uint64_t seed) {
  std::string name = "greedy ";
  name += o.outskirts_first ? (o.farthest_first ? "farthest-first" : "nearest-first") : "random-ties";
  if (!o.outskirts_first) name += o.functional_first ? " functional-first" : " one-class";
  name += o.prices ? " priced" : "";
  return name + " seed " + std::to_string(seed);
}
// The endgame of a run that dead-ended with a few modules off the goal (their cells enclosed, or reached only by
// modules of other colours), the dead end's moves kept:
//  1. digging (complete.cpp, finish_by_digging): each empty goal cell gets a module from off the goal, of the
//     colour it wants, down a channel dug to it from the surface and refilled; then transpositions (dug the
//     same way where the cells are inside the shape) put the remaining colours right;
//  2. labelled only, when digging fails: the shape finished by a greedy run with every colour ignored, then
//     the transpositions.
SearchOutcome greedy_then_endgame(const std::vector<Cell>& s, const std::vector<Cell>& g, const Colours& colours,
                                  const std::vector<CellMove>& dead_end, std::uint64_t seed, const StopFn& stop) {
  SearchOutcome out;
  out.by = "greedy, then digging";
  std::vector<Cell> now = replay(s, dead_end);
  const auto after_dead_end = [&](const std::vector<CellMove>& more, const std::string& how) {
    std::vector<CellMove> moves = dead_end;
    moves.insert(moves.end(), more.begin(), more.end());
    out.note = "a run dead-ended after " + std::to_string(dead_end.size()) + " moves; " + how;
    out.moves = std::move(moves);
    return out;
  };
  SearchOutcome dug = finish_by_digging(now, g, colours, stop);
  if (dug.moves) return after_dead_end(*dug.moves, dug.note);
  if (colours.start.empty() || (stop && stop())) {
    out.note = dug.note;
    return out;
  }
  out.by = "greedy, then exchanges";
  GreedyOptions options;
  options.pairs = s.size() <= kPairTravelLimit;
  SearchOutcome shape = greedy_search(now, g, Colours{}, seed, stop, options);
  out.expanded = shape.expanded;
  if (!shape.moves) {
    out.note = dug.note + "; the shape alone dead-ended too (" + shape.note + ")";
    return out;
  }
  now = replay(now, *shape.moves);
  SearchOutcome fix = repair_colours(now, g, colours, stop);
  if (!fix.moves) {
    out.note = dug.note + "; " + fix.note;
    return out;
  }
  std::vector<CellMove> more = *shape.moves;
  more.insert(more.end(), fix.moves->begin(), fix.moves->end());
  return after_dead_end(more, dug.note + "; the shape was finished in " + std::to_string(shape.moves->size()) +
                                  " and the colours put right by " + fix.note + " (" +
                                  std::to_string(fix.moves->size()) + " moves)");
}

// Backwards: plan the goal into the start and play it in reverse. Every move of the sliding-cube model is
// reversible (a slide by d over supports a + n, a + d + n comes back over the same two; a convex transition
// a -> a + d + n pivoting on a + n comes back pivoting on it), the states are the same in reverse order, so
// connectivity and the mover's non-articulation hold too; the colours swap sides. Taking a shape apart is often
// easier than building it: the 100-module wheel -> snake, overlapped, nearest first, is stuck forwards with 24
// modules off the goal (functional cells inside the one-module-thick chain); backwards the chain is peeled from
// its ends (tests/planning/labelled_test.cpp). Random ties, functional first, unpriced (the prices are the
// forward problem's).
SearchOutcome backwards_search(const std::vector<Cell>& s, const std::vector<Cell>& g, const Colours& colours,
                               std::uint64_t seed, const StopFn& stop, bool pairs) {
  GreedyOptions options;
  options.pairs = pairs;
  options.outskirts_first = false;
  options.farthest_first = false;
  options.functional_first = true;
  SearchOutcome back = greedy_search(g, s, Colours{colours.goal, colours.start}, seed, stop, options);
  if (back.moves) {
    std::vector<CellMove> forward;
    forward.reserve(back.moves->size());
    for (auto it = back.moves->rbegin(); it != back.moves->rend(); ++it)
      forward.push_back({it->to, it->from, it->kind});
    back.moves = std::move(forward);
    back.by = "backwards";
  }
  return back;
}

// A nudge (goals as given: with `overlap` and `best` the next placements answer better, e.g. the overlapped
// 100-module wheel -> snake, nearest first: nudged 2412 moves, backwards at the next translation 2026): the start
// translated by one cell (a march of one leg, the start's own shape and colours), then the goal from there; each of the
// six directions, the shortest plan that both legs solve kept. A labelled dead end often hangs on where the start
// happens to lie: boat -> snake at 30 modules as given starts its only sense module on a plain cell of the
// one-module-thick snake, which every run then builds around (2 modules off the goal, no legal transposition); one cell
// down, a greedy run answers 241 moves after the leg's 36, against the bound's 228 (the march answered 606). The second
// leg has no prices (they are the unshifted problem's): the two orders unpriced, over kNudgeSeeds seeds. Work: at most
// 6 x (1 + 2 kNudgeSeeds) greedy runs.
SearchOutcome nudged_search(const std::vector<Cell>& s, const std::vector<Cell>& g, const Colours& colours,
                            std::uint64_t seed, const StopFn& stop, bool pairs) {
  SearchOutcome best;
  best.note = "no one-cell translation of the start led to the goal";
  const Colours own{colours.start, colours.start};
  for (const Cell d : {Cell{1, 0, 0}, Cell{-1, 0, 0}, Cell{0, 1, 0}, Cell{0, -1, 0}, Cell{0, 0, 1}, Cell{0, 0, -1}}) {
    if (stop && stop()) break;
    std::vector<Cell> shifted = s;
    for (Cell& c : shifted) c = c + d;
    GreedyOptions options;  // outskirts first, functional first, unpriced; the leg nearest first
    options.pairs = pairs;
    SearchOutcome leg = greedy_search(s, shifted, colours.start.empty() ? Colours{} : own, seed, stop, options);
    best.expanded += leg.expanded;
    if (!leg.moves) continue;
    const std::vector<Cell> there = replay(s, *leg.moves);
    for (std::uint64_t k = 0; k < 2 * kNudgeSeeds && !(stop && stop()); ++k) {
      options.farthest_first = k % 2 == 0;
      SearchOutcome rest = greedy_search(there, g, colours, seed + k / 2, stop, options);
      best.expanded += rest.expanded;
      if (!rest.moves) continue;
      const std::size_t total = leg.moves->size() + rest.moves->size();
      if (best.moves && best.moves->size() <= total) continue;
      std::vector<CellMove> moves = *leg.moves;
      moves.insert(moves.end(), rest.moves->begin(), rest.moves->end());
      best.moves = std::move(moves);
      best.note = "the start nudged one cell (" + std::to_string(d.x) + ", " + std::to_string(d.y) + ", " +
                  std::to_string(d.z) + ") in " + std::to_string(leg.moves->size()) + " moves, then " +
                  order_name(options, seed + k / 2) + " in " + std::to_string(rest.moves->size());
    }
  }
  best.by = "nudge";
  return best;
}

// The gathering into the goal (compaction.cpp, gather_into): tried, unlabelled, when fewer than 1/kGatherOverlap
// of the modules start on goal cells (a reshaping that moves nearly every module, such as compacting a random
// polycube into an xyz-monotone shape: 7-14 % there), at most kGatherModules modules (a step costs O(n): the
// articulation points and the order). Where most modules already stand on the goal (random pairs as given,
// 38-57 %), its falls shuffle the goal's own modules (a 100-module pair: 515 moves against the greedy's 147).
// Capped at `cap` moves (the best plan so far: beyond, it cannot win); a gathering that stops short is finished
// by one greedy run, nearest first, from where it stopped.
constexpr std::size_t kGatherOverlap = 3;
constexpr std::size_t kGatherModules = 2000;

bool gather_suits(const std::vector<Cell>& s, const std::vector<Cell>& g, const Colours& colours) {
  const bool one_colour =
      std::all_of(colours.goal.begin(), colours.goal.end(), [&](std::int32_t c) { return c == colours.goal.front(); });
  if (!one_colour || s.size() < 2 || s.size() > kGatherModules) return false;
  const std::unordered_set<Cell, graph::CellHash> goal(g.begin(), g.end());
  const auto on = static_cast<std::size_t>(std::count_if(s.begin(), s.end(), [&](Cell c) { return goal.count(c); }));
  return on * kGatherOverlap < s.size();
}

SearchOutcome gather_then_greedy(const std::vector<Cell>& s, const std::vector<Cell>& g, std::uint64_t seed,
                                 const StopFn& stop, std::size_t cap, bool pairs) {
  SearchOutcome gathered = gather_into(s, g, stop, cap);
  if (gathered.moves || gathered.partial.empty() || gathered.partial.size() >= cap || (stop && stop())) return gathered;
  GreedyOptions options;
  options.pairs = pairs;
  SearchOutcome rest = greedy_search(replay(s, gathered.partial), g, Colours{}, seed, stop, options);
  if (!rest.moves || gathered.partial.size() + rest.moves->size() >= cap) {
    gathered.note += "; the greedy did not finish it shorter";
    return gathered;
  }
  std::vector<CellMove> moves = std::move(gathered.partial);
  moves.insert(moves.end(), rest.moves->begin(), rest.moves->end());
  gathered.note += "; then greedy nearest-first in " + std::to_string(rest.moves->size()) + " moves";
  gathered.expanded += rest.expanded;
  gathered.moves = std::move(moves);
  gathered.by = "gather, then greedy";
  return gathered;
}

// After the greedy's runs found no plan: backwards, then (goals as given, up to kNudgeLimit modules) the nudge,
// then (up to kSearchFallbackModules) weighted A*, each recorded in `log`; `best` takes the first that plans.
void fall_back_after_dead_end(const std::vector<Cell>& s, const std::vector<Cell>& g, const Colours& colours,
                              std::uint64_t seed, const StopFn& stop, std::vector<PlanAttempt>* log, bool nudge,
                              bool pairs, SearchOutcome& best) {
  // A fallback's outcome, already recorded: its expansions counted, and taken when it has moves.
  const auto adopt = [&best](SearchOutcome next) {
    next.expanded += best.expanded;
    if (next.moves) {
      best = std::move(next);
    } else {
      best.expanded = next.expanded;
    }
  };
  if (!best.moves && !(stop && stop())) {
    const auto since = Clock::now();
    SearchOutcome back = backwards_search(s, g, colours, seed, stop, pairs);
    record_attempt(log, "backwards", back, since);
    if (back.moves) back.note = "planned backwards, goal into start, and reversed (" + best.note + " forwards)";
    adopt(std::move(back));
  }
  if (!best.moves && nudge && s.size() <= kNudgeLimit && !(stop && stop())) {
    const auto since = Clock::now();
    SearchOutcome nudged = nudged_search(s, g, colours, seed, stop, pairs);
    record_attempt(log, "nudge", nudged, since);
    adopt(std::move(nudged));
  }
  if (!best.moves && s.size() <= kSearchFallbackModules && !(stop && stop())) {
    // Small labelled dead ends (two functional modules each on the other's cell inside a 10-module shape, where
    // no blocker can step aside) are what a complete search is for: weighted A* (weight 2) with a node limit.
    const auto since = Clock::now();
    SearchOutcome searched = astar_search(s, g, colours, 2.0, kSearchFallbackNodes, stop);
    record_attempt(log, "weighted astar", searched, since);
    if (searched.moves) {
      searched.note = "weighted A* after the greedy's dead end (" + best.note + ")";
      searched.by = "weighted astar";
    }
    adopt(std::move(searched));
  }
}

}  // namespace

SearchOutcome greedy_with_restarts(const std::vector<Cell>& s, const std::vector<Cell>& g, const Colours& colours,
                                   std::uint64_t seed, const StopFn& stop, const Prices* prices,
                                   std::vector<PlanAttempt>* log, bool nudge, std::size_t bound) {
  const bool small = s.size() <= kGreedyRestartLimit;
  const bool two_orders = !small && !colours.start.empty() && s.size() <= kLabelledTwoOrdersLimit;
  const std::size_t runs = small ? kGreedyRestarts : (two_orders ? 2 : 1);
  // Goals of one colour (unlabelled) keep pairs and their second run unpriced, at the same seed (their plans as
  // before; colours.start is never empty from plan()).
  const bool several_colours =
      std::any_of(colours.goal.begin(), colours.goal.end(), [&](std::int32_t c) { return c != colours.goal.front(); });
  const bool single_runs = two_orders && several_colours;
  GreedyOptions options;
  options.pairs = s.size() <= kPairTravelLimit && !single_runs;
  SearchOutcome best;
  // The forward runs that dead-ended: (modules off the goal, the run's moves), for the endgame.
  std::vector<std::pair<std::size_t, std::vector<CellMove>>> dead_ends;
  const std::unordered_set<Cell, graph::CellHash> goal_cells(g.begin(), g.end());
  const auto run = [&](std::uint64_t run_seed) {
    const auto since = Clock::now();
    SearchOutcome next = greedy_search(s, g, colours, run_seed, stop, options);
    if (!next.moves && !next.partial.empty()) {
      const std::vector<Cell> at = replay(s, next.partial);
      const auto off = static_cast<std::size_t>(
          std::count_if(at.begin(), at.end(), [&](Cell c) { return goal_cells.count(c) == 0; }));
      dead_ends.emplace_back(off, std::move(next.partial));
    }
    next.by = order_name(options, run_seed);
    record_attempt(log, next.by, next, since);
    next.expanded += best.expanded;
    return next;
  };
  // The endgame on the first dead end: straight after the first runs on large instances (where every further
  // run costs seconds), after every other attempt on small ones (where weighted A* and the random-tie runs find
  // shorter plans: 60 moves against the endgame's 207 on a 10-module dead end in tests/planning/labelled_test.cpp).
  // The dead ends with the fewest modules off the goal first, kEndgames of them. A labelled pair's two orders (above
  // 200 modules) have each dead end finished and the shorter plan kept.
  const auto endgame = [&] {
    std::stable_sort(dead_ends.begin(), dead_ends.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0;
         i < std::min(kEndgames, dead_ends.size()) && (!best.moves || two_orders) && !(stop && stop()); ++i) {
      const auto since = Clock::now();
      SearchOutcome finished = greedy_then_endgame(s, g, colours, dead_ends[i].second, seed, stop);
      record_attempt(log, finished.by, finished, since);
      finished.expanded += best.expanded;
      if (finished.moves && (!best.moves || finished.moves->size() < best.moves->size())) {
        best = std::move(finished);
      } else {
        best.expanded = finished.expanded;
      }
    }
    dead_ends.clear();  // each finished once
  };
  // Whether a labelled pair's first finished plan is good enough that its second order is not needed: within
  // kSecondOrderAbove percent of the bound.
  const auto good_enough = [&] {
    return best.moves && bound > 0 && best.moves->size() * 100 <= bound * kSecondOrderAbove;
  };
  for (std::size_t k = 0; k < runs && !(stop && stop()); ++k) {
    if (two_orders && k == 1) {
      endgame();
      if (good_enough()) break;
    }
    // Orders: farthest first, nearest first, each with and without prices (the priced flood also changes which
    // trip is farthest).
    // Above 200 modules: nearest first, priced; a labelled second run at the next seed, an unlabelled one unpriced.
    const std::size_t order = small ? k % 4 : (k == 0 || single_runs ? 1 : 3);
    options.farthest_first = order % 2 == 0;
    options.prices = order == 1 || order == 2 ? prices : nullptr;
    SearchOutcome next = run(seed + (small || !single_runs ? k / 4 : k));
    if (next.moves && (!best.moves || next.moves->size() < best.moves->size())) {
      best = std::move(next);
    } else {
      best.expanded = next.expanded;
      if (!best.moves) best.note = next.note;
    }
  }
  if (gather_suits(s, g, colours) && !(stop && stop())) {
    const auto since = Clock::now();
    const std::size_t cap = best.moves ? best.moves->size() : std::numeric_limits<std::size_t>::max();
    SearchOutcome gathered = gather_then_greedy(s, g, seed, stop, cap, options.pairs);
    record_attempt(log, gathered.by, gathered, since);
    if (gathered.moves && gathered.moves->size() < cap) {
      gathered.expanded += best.expanded;
      best = std::move(gathered);
    }
  }
  const bool large = !small;
  if (large) {
    endgame();
    if (best.moves) return best;
  }
  options.outskirts_first = false;
  options.farthest_first = false;
  const std::size_t fallback_runs = small ? kFallbackRuns : kLargeFallbackRuns;
  for (std::size_t k = 0; k < fallback_runs && !best.moves && !(stop && stop()); ++k) {
    options.functional_first = k % 2 == 1;
    options.prices = k / 2 % 2 == 0 ? prices : nullptr;
    best = run(seed + k / 2);
  }
  fall_back_after_dead_end(s, g, colours, seed, stop, log, nudge, options.pairs, best);
  if (!large) endgame();
  return best;
}

}  // namespace detail

namespace {

using detail::Clock;
using graph::Cell;

// A goal as given that the greedy cannot reach from the start (typically shapes that do not touch) is reached
// in legs, each a plan from the previous leg's final configuration, and the concatenated plan is checked as one
// against the goal as given. With t the translation that lays the goal best over the start (overlap), and legs
// of at most half the marching shape's extent per axis (so that consecutive positions overlap):
//  - reshape first: the goal shape is built in place (the goal translated by t), then marched to the goal;
//  - march first, tried when that fails: the start shape is marched by -t (each leg the start's own shape one
//    step further), then reshaped into the goal as given. A thin goal (a one-module-thick snake) barely
//    overlaps itself after half its extent, a compact start does.
// `failed` is the as-given attempt's result (its bound is the true one).
std::optional<PlanResult> march(const graph::Configuration& start, const graph::Configuration& goal,
                                const PlanParams& params, const PlanResult& failed, Clock::time_point t0) {
  if (!failed.lower_bound) return std::nullopt;
  const detail::StopFn stop = detail::stop_of(params.deadline);
  const std::vector<graph::Pose> first = detail::overlap_placements(start, goal, 1, stop);
  if (first.empty()) return std::nullopt;
  const Cell t1 = first.front().translation;
  const auto legs_over = [&](const graph::Configuration& shape, Cell shift) {
    Cell low = shape.cells().front();
    Cell high = low;
    for (const Cell c : shape.cells()) {
      low = {std::min(low.x, c.x), std::min(low.y, c.y), std::min(low.z, c.z)};
      high = {std::max(high.x, c.x), std::max(high.y, c.y), std::max(high.z, c.z)};
    }
    const auto legs_for = [](int by, int extent) { return (2 * std::abs(by) + extent) / std::max(1, extent); };
    return std::max({1, legs_for(shift.x, high.x - low.x + 1), legs_for(shift.y, high.y - low.y + 1),
                     legs_for(shift.z, high.z - low.z + 1)});
  };
  const auto out_of_time = [&] { return params.deadline.expired(); };
  // A leg: plan from `current` to `target` placed by translation `shift`; the moves are appended.
  struct Legs {
    graph::Configuration current;
    std::vector<Move> moves;
    PlanResult last;
  };
  const auto leg = [&](Legs& run, const graph::Configuration& target, Cell shift) {
    if (out_of_time()) return false;
    run.last = detail::plan_placed(run.current, target, params, graph::Pose{graph::Rotation{}, shift}, t0, nullptr);
    if (run.last.status != Status::solved) return false;
    run.moves.insert(run.moves.end(), run.last.plan.moves.begin(), run.last.plan.moves.end());
    run.current = run.last.final_configuration;
    return true;
  };
  const auto part = [](Cell v, int i, int legs) {
    const auto f = [&](int x) { return static_cast<int>(std::lround(x * static_cast<double>(i) / legs)); };
    return Cell{f(v.x), f(v.y), f(v.z)};
  };
  std::optional<Legs> done;
  std::string how;
  {
    // Reshape first: legs to the goal translated by t1 (i = legs: in place) down to t1 * 0 (as given).
    const int legs = legs_over(goal, t1);
    Legs run{start, {}, {}};
    bool ok = true;
    for (int i = legs; i >= 0 && ok; --i) ok = leg(run, goal, part(t1, i, legs));
    if (ok) {
      done = std::move(run);
      how = "reshaped in place, then marched in " + std::to_string(legs) + " legs";
    }
  }
  if (!done) {
    // March first: the start's own shape to the start translated by -t (legs from where it is), then into the
    // goal; when that reshape dead-ends, on to the next best-overlap translation (at most 10; a labelled reshape
    // can dead-end at one translation and not at its neighbour).
    Legs run{start, {}, {}};
    Cell at{0, 0, 0};
    int legs_total = 0;
    for (const graph::Pose& candidate : detail::overlap_placements(start, goal, 10, stop)) {
      const Cell to{-candidate.translation.x, -candidate.translation.y, -candidate.translation.z};
      const Cell shift = to - at;
      const int legs = shift == Cell{0, 0, 0} ? 0 : legs_over(start, shift);
      bool ok = true;
      for (int i = 1; i <= legs && ok; ++i) ok = leg(run, start, at + part(shift, i, legs));
      if (!ok) break;
      at = to;
      legs_total += legs;
      if (leg(run, goal, Cell{0, 0, 0})) {
        done = std::move(run);
        how = "marched in " + std::to_string(legs_total) + " legs, then reshaped";
        break;
      }
    }
  }
  if (!done) return std::nullopt;
  PlanResult result = done->last;
  Plan& p = result.plan;
  p.moves = std::move(done->moves);
  p.actions.assign(start.module_count(), 0);
  for (const Move& m : p.moves) ++p.actions[m.module.index()];
  p.lower_bound = *failed.lower_bound;
  p.placement = graph::Pose{};
  p.verified = false;
  result.lower_bound = failed.lower_bound;
  result.assigned_cell = failed.assigned_cell;
  if (const std::optional<std::string> problem = verify_labelled(start, goal, p)) {
    result = failed;
    result.note += "; marching the shape to the goal failed the check: " + *problem;
    return result;
  }
  p.verified = true;
  result.note = "the goal as given was out of reach (" + failed.note + "): " + how;
  result.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return result;
}

// A goal as given that does not touch the start: a bridge of modules from the start towards the nearest goal
// cell (bridge.hpp), then the heuristics of step 1 from the bridged robot; or, when that dead-ends, the same
// backwards (a bridge from the goal towards the start, planned into the start, every move reversed: the
// greedy's labelled dead ends differ by direction, e.g. the wheel's functional hub that must leave first). The
// plan is checked as one. Cheaper than marching the whole shape when the two are a few cells apart (wheel ->
// snake at 50 modules: the march answered 3964 moves against a bound of 588).
std::optional<PlanResult> bridge_then_plan(const graph::Configuration& start, const graph::Configuration& goal,
                                           const PlanParams& params, const PlanResult& failed, Clock::time_point t0,
                                           std::vector<PlanAttempt>* log, std::string& why) {
  if (!failed.lower_bound) return std::nullopt;
  const auto bridged_plan = [&](const graph::Configuration& from, const graph::Configuration& to,
                                const std::string& label, std::vector<Move>& moves) -> std::optional<PlanResult> {
    const std::optional<std::vector<detail::CellMove>> bridge = detail::bridge_towards(from.cells(), to.cells());
    if (!bridge) {
      why += (why.empty() ? "" : "; ") + label + ": the start touches the goal, or no bridge was found";
      return std::nullopt;
    }
    Plan built;
    built.moves = detail::label_moves(from, *bridge);
    const graph::Configuration bridged = detail::final_of(from, built, from.design().name() + "-bridged");
    std::vector<PlanAttempt> sub;
    PlanResult rest = detail::plan_placed(bridged, to, params, graph::Pose{}, t0, &sub);
    for (PlanAttempt& a : sub) {
      a.name += " (" + label + ")";
      if (log) log->push_back(std::move(a));
    }
    if (rest.status != Status::solved) {
      why += (why.empty() ? "" : "; ") + label + " in " + std::to_string(bridge->size()) + " moves, then " + rest.note;
      return std::nullopt;
    }
    moves = std::move(built.moves);
    moves.insert(moves.end(), rest.plan.moves.begin(), rest.plan.moves.end());
    rest.note = label + " in " + std::to_string(bridge->size()) + " moves, then " +
                (rest.note.empty() ? rest.answered_by : rest.note);
    return rest;
  };
  std::vector<Move> moves;
  std::optional<PlanResult> found = bridged_plan(start, goal, "bridged", moves);
  const detail::StopFn stop = detail::stop_of(params.deadline);
  if (!found && !(stop && stop())) {
    std::vector<Move> back;
    found = bridged_plan(goal, start, "bridged backwards", back);
    if (found) {
      // Reversed: each cell move undone, last first; the modules renamed by replaying on the start.
      std::vector<detail::CellMove> reversed;
      reversed.reserve(back.size());
      for (auto it = back.rbegin(); it != back.rend(); ++it) reversed.push_back({it->to, it->from, it->kind});
      moves = detail::label_moves(start, reversed);
    }
  }
  if (!found) return std::nullopt;
  PlanResult result = std::move(*found);
  Plan& p = result.plan;
  p.moves = std::move(moves);
  p.actions.assign(start.module_count(), 0);
  for (const Move& m : p.moves) ++p.actions[m.module.index()];
  p.assignment = detail::realised_assignment(start, p.moves, goal.cells());
  p.placement = graph::Pose{};
  p.lower_bound = *failed.lower_bound;
  p.verified = false;
  result.lower_bound = failed.lower_bound;
  result.assigned_cell = failed.assigned_cell;
  if (const std::optional<std::string> problem = verify_labelled(start, goal, p)) {
    why += "; the bridged plan failed the check: " + *problem;
    return std::nullopt;
  }
  p.verified = true;
  result.final_configuration = detail::final_of(start, p, goal.design().name());
  result.answered_by = (result.note.rfind("bridged backwards", 0) == 0 ? "bridge backwards, then " : "bridge, then ") +
                       result.answered_by;
  result.note = "the goal as given does not touch the start (" + failed.note + "): " + result.note;
  return result;
}

void refuse_explicit_links(const graph::Configuration& c, const std::string& which) {
  if (c.design().links_are_face_adjacency()) return;
  throw InputError(
      "plan", which,
      "the " + which +
          " design states links that are not exactly its face adjacencies; the sliding-cube "
          "planner keeps every face contact as a link (docs/design/model.md), so it cannot honour a strict "
          "subset of them: drop the links (face adjacency) or plan another way");
}

void check_inputs(const graph::Configuration& start, const graph::Configuration& goal) {
  if (start.module_count() != goal.module_count()) {
    throw InputError("plan", "",
                     "start has " + std::to_string(start.module_count()) + " modules but goal has " +
                         std::to_string(goal.module_count()) + "; a plan needs equal module counts");
  }
  if (start.module_count() == 0) throw InputError("plan", "", "start and goal have no modules");
  if (!detail::face_connected(start))
    throw InputError("plan", "start", "the start configuration is not face-connected");
  if (!detail::face_connected(goal)) throw InputError("plan", "goal", "the goal configuration is not face-connected");
  refuse_explicit_links(start, "start");
  refuse_explicit_links(goal, "goal");
}

// Placement retries: a labelled greedy run can dead-end on one placement and not on another equally good one.
// Small instances try the next 9 best-overlap translations, large ones (whose runs cost seconds each) 2, before
// the complete fallback.
constexpr std::size_t kRetryPlacements = 9;
constexpr std::size_t kLargeRetryPlacements = 2;
constexpr std::size_t kLargeInstance = 300;
// Marching plans every leg with the whole portfolio of step 1: 10 s at 300 labelled modules, 78 s at 1000 (and
// failed). Above this size the complete fallback comes instead.
constexpr std::size_t kMarchLimit = 500;
// Under a time limit, the share of it that steps 1 and 2 may use (the complete fallback is fast: 1000 labelled
// modules in 2-4 s on a loaded machine, its check included).
constexpr double kHeuristicShare = 0.5;

}  // namespace

PlanResult plan(const graph::Configuration& start, const graph::Configuration& goal_as_given, const PlanParams& given) {
  const auto t0 = Clock::now();
  // OMPL's planners run until their limit: without one, the whole call (placement retries included) gets OMPL's
  // 10 s, not 10 s per retry.
  PlanParams params = given;
  if (params.planner == Planner::ompl && !params.deadline.timed()) params.deadline = params.deadline.capped(10.0);
  // With a time limit, steps 1 and 2 get kHeuristicShare of it and the complete fallback keeps the rest.
  PlanParams heuristics = params;
  if (params.planner == Planner::automatic) heuristics.deadline = params.deadline.share(kHeuristicShare);
  check_inputs(start, goal_as_given);
  std::vector<PlanAttempt> log;
  const auto answer = [&](PlanResult r) {
    detail::shorten_result(start, goal_as_given, r, params.deadline, &log);  // the post-pass, shorten.hpp
    r.attempts = std::move(log);
    r.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return r;
  };
  const detail::StopFn stop = detail::stop_of(params.deadline);
  const std::optional<graph::Pose> chosen =
      detail::choose_placement_until(start, goal_as_given, params.placement, stop);
  if (!chosen) {
    PlanResult stopped;
    stopped.note = "time limit reached while choosing the goal's placement";
    return answer(std::move(stopped));
  }
  const graph::Pose placement = *chosen;
  const detail::StopFn heuristics_stop = detail::stop_of(heuristics.deadline);
  PlanResult result = detail::plan_placed(start, goal_as_given, heuristics, placement, t0, &log);
  if (result.status != Status::failed || (stop && stop())) return answer(std::move(result));
  // 2. Other placements, each plan checked against the placement it states. Each greedy run is bounded by its
  // rounds and search expansions (greedy.cpp), so the retries are bounded without a time budget, which would make
  // answers depend on the machine's speed; out of time, no retries (their overlap votes alone take O(n² log n)).
  if (params.placement == Placement::as_given) {
    const auto since = Clock::now();
    std::string why;
    std::vector<PlanAttempt> sub;
    std::optional<PlanResult> bridged = bridge_then_plan(start, goal_as_given, heuristics, result, t0, &sub, why);
    log.insert(log.end(), sub.begin(), sub.end());
    log.push_back({"bridge", bridged ? Status::solved : Status::failed, bridged ? bridged->plan.moves.size() : 0,
                   std::chrono::duration<double>(Clock::now() - since).count(), bridged ? bridged->note : why});
    if (bridged) return answer(std::move(*bridged));
  }
  if (params.placement == Placement::as_given && start.module_count() <= kMarchLimit) {
    const auto since = Clock::now();
    std::optional<PlanResult> marched = march(start, goal_as_given, heuristics, result, t0);
    log.push_back({"march", marched && marched->status == Status::solved ? Status::solved : Status::failed,
                   marched ? marched->plan.moves.size() : 0,
                   std::chrono::duration<double>(Clock::now() - since).count(),
                   marched ? marched->note : "no leg plan reached the goal"});
    if (marched && marched->status == Status::solved) {
      marched->answered_by = "march";
      return answer(std::move(*marched));
    }
  } else if (params.placement != Placement::as_given) {
    // As given means that placement and no other (docs/design/planning.md, "Placement and assignment"): above the
    // march's size an as-given goal goes straight to the complete fallback instead of being moved.
    const std::size_t retries = start.module_count() > kLargeInstance ? kLargeRetryPlacements : kRetryPlacements;
    std::size_t tried = 0;
    for (const graph::Pose& other : detail::overlap_placements(start, goal_as_given, retries + 1, heuristics_stop)) {
      if (other == placement) continue;
      if (tried++ == retries || (heuristics_stop && heuristics_stop())) break;
      std::vector<PlanAttempt> sub;
      PlanResult again = detail::plan_placed(start, goal_as_given, heuristics, other, t0, &sub);
      for (PlanAttempt& a : sub) {
        a.name += " (placement " + std::to_string(tried + 1) + ")";
        log.push_back(std::move(a));
      }
      if (again.status == Status::solved) {
        again.answered_by += " (placement " + std::to_string(tried + 1) + ")";
        again.note += std::string(again.note.empty() ? "" : "; ") + "placed at another overlap translation (" +
                      result.note + " at the first)";
        return answer(std::move(again));
      }
    }
  }
  // 3. The complete fallback, on the chosen placement.
  if (params.planner != Planner::automatic || (stop && stop()) || !result.lower_bound) return answer(std::move(result));
  PlanParams last = params;
  last.planner = Planner::complete;
  PlanResult completed = detail::plan_placed(start, goal_as_given, last, placement, t0, &log);
  if (completed.status != Status::solved) return answer(std::move(result));
  completed.note = "the heuristics dead-ended (" + result.note + "): " + completed.note;
  return answer(std::move(completed));
}

}  // namespace mrs::planning
