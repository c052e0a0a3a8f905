// SPDX-License-Identifier: BSD-3-Clause
// Packing a sequential plan into parallel steps (docs/design/planning.md, "Parallel steps").
//
// Method. Replaying the plan once gives every move's cells (start, target, both corners of a convex transition)
// and what it leans on in the sequential replay (a slide's two supports, a convex transition's pivot). A move
// depends on the earlier moves that write a cell it reads or writes, and on the earlier moves that read a cell it
// writes (read/write hazards, as in instruction scheduling). Executing moves in any order that respects these
// dependencies leaves every move, when it runs, with exactly the neighbourhood it had in the sequential replay:
// its cells and supports are changed only by moves it depends on (all done) or by moves that depend on it (none
// done). So each ready move is locally legal, and ready moves never share a cell or move each other's supports.
// What the dependencies cannot see is connectivity, which is global: a step takes the ready moves in list order
// while the modules that stay remain connected (every moving module then touches them at its start and at its
// target, through its supports or pivot, so the whole stays connected).
//
// Dead ends: moves run early may remove a module that an earlier pending move needed as a bridge, leaving that
// move's module an articulation point with nothing ready to free it. Then the packing starts over with that move
// ordered before every later move that had run before it; past max_restarts, one move a step (always valid).
#include "mrs/planning/schedule.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <limits>
#include <optional>
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mrs/core/assert.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/step_checker.hpp"
#include "front_portfolio.hpp"
#include "step_lattice.hpp"

namespace mrs::planning {
namespace {

using graph::Cell;
using Clock = std::chrono::steady_clock;
using detail::Holders;
using detail::Lattice;

constexpr std::array<Cell, 6> kUnit{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

bool perpendicular(Cell a, Cell b) { return a.x * b.x + a.y * b.y + a.z * b.z == 0; }

// What one move touches: the cells it writes (start, target, corners) and the cells it reads (supports, pivot).
struct Footprint {
  std::array<Cell, 4> writes{};
  std::size_t write_count = 0;
  std::array<Cell, 2> reads{};
  std::size_t read_count = 0;
};

// The dependency graph: succ[i] lists the moves that wait for i (duplicates harmless), indeg[i] counts i's waits.
struct Dependencies {
  std::vector<std::vector<std::uint32_t>> succ;
  std::vector<std::uint32_t> indeg;
  std::size_t longest_chain = 0;
  void add(std::size_t before, std::size_t after) {
    succ[before].push_back(static_cast<std::uint32_t>(after));
    ++indeg[after];
  }
};

// Replays the moves, giving each its footprint and its dependencies in one pass. Where a move has a choice of what
// to lean on (several support pairs of a slide, two decompositions of a convex transition) it leans on the cells
// whose last writer is shallowest in the graph so far, so that chains stay short. A convex transition writes the
// corner of every decomposition that is empty (the checker counts each legal one as used) and reads the corner
// of one that is occupied (so that it stays occupied when the move runs, and that decomposition stays illegal).
Dependencies dependencies(const graph::Configuration& start, const std::vector<Move>& moves) {
  std::unordered_set<Cell, graph::CellHash> occupied;
  for (const Cell c : start.cells()) occupied.insert(c);
  Dependencies g;
  g.succ.resize(moves.size());
  g.indeg.assign(moves.size(), 0);
  std::vector<std::size_t> depth(moves.size(), 1);
  struct Hazard {
    std::int64_t writer = -1;
    std::vector<std::uint32_t> readers;  // since the last writer
  };
  std::unordered_map<Cell, Hazard, graph::CellHash> cells;
  const auto writer_depth = [&](Cell c) -> std::size_t {
    const auto it = cells.find(c);
    return it == cells.end() || it->second.writer < 0 ? 0 : depth[static_cast<std::size_t>(it->second.writer)];
  };
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const Move& m = moves[i];
    Footprint f;
    f.writes[f.write_count++] = m.from;
    f.writes[f.write_count++] = m.to;
    const Cell v = m.to - m.from;
    if (m.kind == MoveKind::slide) {
      std::size_t best = SIZE_MAX;
      for (const Cell n : kUnit) {
        if (!perpendicular(v, n) || !occupied.contains(m.from + n) || !occupied.contains(m.to + n)) continue;
        const std::size_t cost = std::max(writer_depth(m.from + n), writer_depth(m.to + n));
        if (cost < best) {
          best = cost;
          f.reads[0] = m.from + n;
          f.reads[1] = m.to + n;
          f.read_count = 2;
        }
      }
    } else {
      std::size_t best = SIZE_MAX;
      std::optional<Cell> pivot;
      for (const Cell d : kUnit) {
        const Cell n = v - d;
        if (std::abs(n.x) + std::abs(n.y) + std::abs(n.z) != 1 || !perpendicular(d, n)) continue;
        if (occupied.contains(m.from + d)) {
          f.reads[f.read_count++] = m.from + d;
          continue;
        }
        f.writes[f.write_count++] = m.from + d;
        if (occupied.contains(m.from + n) && writer_depth(m.from + n) < best) {
          best = writer_depth(m.from + n);
          pivot = m.from + n;
        }
      }
      if (pivot) f.reads[f.read_count++] = *pivot;
    }
    std::vector<std::size_t> before;
    for (std::size_t k = 0; k < f.write_count; ++k) {
      Hazard& h = cells[f.writes[k]];
      if (h.writer >= 0) before.push_back(static_cast<std::size_t>(h.writer));
      for (const std::uint32_t r : h.readers) before.push_back(r);
    }
    for (std::size_t k = 0; k < f.read_count; ++k) {
      const Hazard& h = cells[f.reads[k]];
      if (h.writer >= 0) before.push_back(static_cast<std::size_t>(h.writer));
    }
    std::sort(before.begin(), before.end());
    before.erase(std::unique(before.begin(), before.end()), before.end());
    for (const std::size_t b : before) {
      if (b == i) continue;
      g.add(b, i);
      depth[i] = std::max(depth[i], depth[b] + 1);
    }
    g.longest_chain = std::max(g.longest_chain, depth[i]);
    for (std::size_t k = 0; k < f.write_count; ++k) {
      Hazard& h = cells[f.writes[k]];
      h.writer = static_cast<std::int64_t>(i);
      h.readers.clear();
    }
    for (std::size_t k = 0; k < f.read_count; ++k) {
      Hazard& h = cells[f.reads[k]];
      if (h.readers.empty() || h.readers.back() != i) h.readers.push_back(static_cast<std::uint32_t>(i));
    }
    occupied.erase(m.from);
    occupied.insert(m.to);
  }
  return g;
}

// The configuration during packing: which module holds a cell, and which modules move in the step being built.
struct Packing {
  std::vector<std::vector<std::size_t>> steps;  // indices into the original moves
  bool dead_end = false;
  std::size_t stuck_at = 0;                  // the earliest pending move at a dead end
  std::vector<std::size_t> ran_after_stuck;  // later moves that had run by then
  bool out_of_time = false;
};

Packing pack(const graph::Configuration& start, const std::vector<Move>& moves, Dependencies g,
             const ScheduleParams& params) {
  Packing out;
  const std::size_t n = start.module_count();
  Cell low = n > 0 ? start.cell(graph::ModuleId{0}) : Cell{};
  Cell high = low;
  const auto extend = [&](Cell c) {
    low = {std::min(low.x, c.x - 1), std::min(low.y, c.y - 1), std::min(low.z, c.z - 1)};
    high = {std::max(high.x, c.x + 1), std::max(high.y, c.y + 1), std::max(high.z, c.z + 1)};
  };
  for (const Cell c : start.cells()) extend(c);
  for (const Move& m : moves) extend(m.to);
  Lattice lat{Holders(low, high)};
  lat.moving.assign(n, 0);
  lat.seen.assign(n, 0);
  for (std::size_t m = 0; m < n; ++m)
    lat.at.set(start.cell(graph::ModuleId{static_cast<std::uint32_t>(m)}), static_cast<std::uint32_t>(m));
  std::set<std::size_t> ready;
  for (std::size_t i = 0; i < moves.size(); ++i) {
    if (g.indeg[i] == 0) ready.insert(i);
  }
  std::vector<char> done(moves.size(), 0);
  std::size_t earliest_pending = 0;
  std::size_t statics = n;
  std::vector<Cell> where = start.cells();
  std::vector<std::int32_t> block_of;
  std::vector<char> touched;
  while (!ready.empty()) {
    if (params.deadline.expired()) {
      out.out_of_time = true;
      return out;
    }
    // First the moves whose module the local test clears, in list order; then, on the blocks of what stays, at
    // most one more module per block; then a few breadth-first searches for the rest.
    std::vector<std::size_t> step;
    std::vector<std::size_t> rest;
    for (const std::size_t i : ready) {
      const Cell v = moves[i].from;
      if (!lat.joined_locally(v)) {
        rest.push_back(i);
        continue;
      }
      lat.moving[lat.at.get(v)] = 1;
      --statics;
      step.push_back(i);
    }
    if (!rest.empty()) {
      lat.blocks(where, block_of);
      touched.assign(n, 0);
      std::vector<std::size_t> unresolved;
      for (const std::size_t i : rest) {
        const std::uint32_t module = lat.at.get(moves[i].from);
        const std::int32_t b = block_of[module];
        if (b < 0 || touched[static_cast<std::size_t>(b)]) {
          unresolved.push_back(i);
          continue;
        }
        touched[static_cast<std::size_t>(b)] = 1;
        lat.moving[module] = 1;
        --statics;
        step.push_back(i);
      }
      std::size_t searches = 0;
      for (const std::size_t i : unresolved) {
        if (searches == params.searches_per_step) break;
        const Cell v = moves[i].from;
        // An articulation point of what stayed at the block pass: only the removal of what it cut off (a leaf
        // moving at once) could free it, and that is rare; the search goes to the others.
        if (block_of[lat.at.get(v)] < 0) continue;
        ++searches;
        if (!lat.static_connected_without(v)) continue;
        lat.moving[lat.at.get(v)] = 1;
        --statics;
        step.push_back(i);
      }
    }
    if (step.empty()) {
      out.dead_end = true;
      out.stuck_at = earliest_pending;
      for (std::size_t k = earliest_pending + 1; k < moves.size(); ++k) {
        if (done[k]) out.ran_after_stuck.push_back(k);
      }
      return out;
    }
    for (const std::size_t i : step) lat.at.set(moves[i].from, Holders::kEmpty);
    for (const std::size_t i : step) {
      const std::uint32_t module = static_cast<std::uint32_t>(moves[i].module.index());
      lat.at.set(moves[i].to, module);
      where[module] = moves[i].to;
      lat.moving[module] = 0;
      ++statics;
      done[i] = 1;
      ready.erase(i);
    }
    for (const std::size_t i : step) {
      for (const std::uint32_t j : g.succ[i]) {
        if (--g.indeg[j] == 0) ready.insert(j);
      }
    }
    while (earliest_pending < moves.size() && done[earliest_pending]) ++earliest_pending;
    out.steps.push_back(std::move(step));
  }
  MRS_ASSERT(earliest_pending == moves.size(), "the dependency graph of a plan is acyclic");
  return out;
}

constexpr std::size_t kFrontsMaxModules = 4000;
Plan one_move_a_step(const Plan& plan) {
  Plan out = plan;
  out.steps.emplace();
  for (std::size_t i = 0; i < plan.moves.size(); ++i) out.steps->push_back({i});
  return out;
}

}  // namespace

ScheduleResult schedule(const graph::Configuration& start, const Plan& plan, const ScheduleParams& params) {
  const auto t0 = Clock::now();
  ScheduleResult result;
  const auto finish = [&](Plan p, bool sequential, std::string note) {
    result.plan = std::move(p);
    result.sequential = sequential;
    result.note = std::move(note);
    result.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
    return result;
  };
  if (plan.moves.empty()) {
    Plan p = plan;
    p.steps.emplace();
    return finish(std::move(p), false, "");
  }
  Dependencies g = dependencies(start, plan.moves);
  result.critical_path = g.longest_chain;
  Packing packing;
  for (;;) {
    packing = pack(start, plan.moves, g, params);
    if (packing.out_of_time) return finish(one_move_a_step(plan), true, "the time limit stopped the packing");
    if (!packing.dead_end) break;
    if (result.restarts == params.max_restarts) {
      return finish(one_move_a_step(plan), true,
                    "the packing met " + std::to_string(result.restarts + 1) + " dead ends");
    }
    ++result.restarts;
    for (const std::size_t k : packing.ran_after_stuck) g.add(packing.stuck_at, k);
  }

  // The moves in step order; steps as runs of consecutive indices.
  Plan out = plan;
  out.moves.clear();
  out.steps.emplace();
  for (const std::vector<std::size_t>& step : packing.steps) {
    std::vector<std::size_t> indices;
    for (const std::size_t i : step) {
      indices.push_back(out.moves.size());
      out.moves.push_back(plan.moves[i]);
    }
    out.steps->push_back(std::move(indices));
  }
  const std::vector<proofs::PlanStep> listed = to_steps(out);
  const proofs::StepCheckResult verdict = proofs::check_steps(start, listed, *out.steps);
  if (!verdict.ok)
    return finish(one_move_a_step(plan), true, "the step checker rejected the packing: " + verdict.reason);
  return finish(std::move(out), false, "");
}

namespace {

// The fronts' steps and the rest's packed steps re-packed as one plan: the rest's first moves need not wait for the
// fronts' last step where their cells are free earlier. Kept when it has fewer steps; says so for the note.
std::string retime_whole(const graph::Configuration& start, const ScheduleParams& sp, Plan& joined) {
  ScheduleResult s = schedule(start, joined, sp);
  if (s.sequential || s.plan.steps->size() >= joined.steps->size()) return "";
  const std::string said =
      ", re-packed whole " + std::to_string(joined.steps->size()) + " -> " + std::to_string(s.plan.steps->size());
  joined = std::move(s.plan);
  return said;
}

// Up to this many modules a walled-in plan finished by plan() is re-packed whole; above, the re-packing of some 20 000
// moves cost 1.7 s of the 4000-module pair's 9.3 and gained no step there (nor at 2000).
constexpr std::size_t kRetimeWholeModules = 1000;

// The start's modules where the plan leaves them.
graph::Configuration played(const graph::Configuration& start, const Plan& plan, const std::string& name) {
  std::vector<graph::Module> modules(start.design().modules().begin(), start.design().modules().end());
  for (const Move& m : plan.moves) modules[m.module.index()].cell = m.to;
  return graph::Configuration::from_design(graph::Design::with_face_links(name, std::move(modules)));
}

// Up to this many modules, with Placement::overlap, the fronts also run at the other best-overlap translations (of
// the first kOverlapPool) that have fewer layers than the chosen one, kOtherPlacements of them at most: the overlap
// placement can put the goal's far parts deep in layers from the shared cells, and the fronts' makespan follows the
// layers (chair -> table at 100: 47 steps at 13 layers, 34 steps 3 cells over, at 10 layers, the same bound 7).
constexpr std::size_t kOtherPlacementsModules = 150;
constexpr std::size_t kOverlapPool = 16;
constexpr std::size_t kOtherPlacements = 2;

// The answer is the fronts' now, not the sequential plan's: say so, as the portfolio does for its attempts.
void say_fronts_answered(PlanResult& r, std::string name, const Plan& kept, double seconds) {
  r.answered_by = std::move(name);
  r.attempts.push_back(
      {r.answered_by, Status::solved, kept.moves.size(), seconds, std::to_string(kept.steps->size()) + " steps"});
}

// The fronts at shallower placements (above), each capped one step below `best`; a complete, checked plan with
// fewer steps replaces `best`, with both bounds of its own placement (the plan ends there; the result's
// lower_bound, final configuration and assigned cells follow). Says what it did, for the note.
std::string fronts_elsewhere(const graph::Configuration& start, const graph::Configuration& goal,
                             const mrs::Deadline& deadline, Plan& best, PlanResult& r) {
  std::string said;
  const graph::Configuration chosen_goal = apply_placement(goal, best.placement);
  const std::size_t chosen_layers = detail::layers(start, chosen_goal);
  for (const graph::Pose& p :
       detail::shallower_placements(start, goal, best.placement, kOverlapPool, kOtherPlacements)) {
    if (deadline.expired()) break;
    std::optional<FrontPlan> f = detail::best_fronts(start, goal, p, deadline, best.steps->size() - 1, true);
    const graph::Configuration placed = apply_placement(goal, p);
    const std::string where = "; fronts at translation (" + std::to_string(p.translation.x) + ", " +
                              std::to_string(p.translation.y) + ", " + std::to_string(p.translation.z) + ") (" +
                              std::to_string(detail::layers(start, placed)) + " layers against " +
                              std::to_string(chosen_layers) + "): ";
    if (!f || !f->complete || f->plan.steps->size() >= best.steps->size()) {
      said += where + "no fewer steps";
      continue;
    }
    const proofs::PlanCheckResult c =
        proofs::check_plan(start, goal, p, f->plan.assignment, to_steps(f->plan), f->plan.actions);
    const proofs::StepCheckResult st = c.ok ? proofs::check_steps(start, to_steps(f->plan), *f->plan.steps)
                                            : proofs::StepCheckResult{false, std::nullopt, c.reason};
    if (!st.ok) {
      said += where + "rejected by the checker (" + st.reason + ")";
      continue;
    }
    const AssignmentResult a = min_cost_assignment(start, placed);
    f->plan.lower_bound = a.lower_bound;
    f->plan.makespan_lower_bound = bottleneck_bound(start, goal, p);
    said += where + std::to_string(f->plan.steps->size()) + " steps, " + std::to_string(f->plan.moves.size()) +
            " moves, bound " + std::to_string(f->plan.makespan_lower_bound.value_or(0)) + " (" +
            std::to_string(best.makespan_lower_bound.value_or(0)) + " before), kept";
    best = std::move(f->plan);
    r.lower_bound = a.lower_bound;
    r.assigned_cell = a.assigned_cell;
    r.final_configuration = played(start, best, r.final_configuration.design().name());
    say_fronts_answered(r, "fronts through the holes at another translation", best, 0.0);
  }
  return said;
}

// Walled in: plans the rest from where the fronts stopped, schedules it and appends its steps to `fronts`; false
// when the rest is not planned. Says what it did in `note`, and names the rest's planner in `rest_by`.
bool append_rest(const graph::Configuration& start, const graph::Configuration& goal, const PlanParams& params,
                 const ScheduleParams& sp, std::size_t unsettled, Plan& fronts, std::string& note,
                 std::string& rest_by) {
  const graph::Configuration mid = played(start, fronts, start.design().name());
  PlanParams rest = params;
  rest.placement = Placement::as_given;
  // The heuristics only: the complete fallback's plan of a few modules left is a whole-robot reshaping (3 modules
  // on polycube 3 -> 4000: 11927 steps, 72 s), far worse than the packed sequential plan the caller falls back on.
  if (rest.planner == Planner::automatic) rest.planner = Planner::greedy;
  const PlanResult rr = plan(mid, apply_placement(goal, fronts.placement), rest);
  if (rr.status != Status::solved) {
    note += "; fronts walled in, the rest unplanned";
    return false;
  }
  rest_by = rr.answered_by;
  const ScheduleResult rs = schedule(mid, rr.plan, sp);
  const std::size_t offset = fronts.moves.size();
  fronts.moves.insert(fronts.moves.end(), rs.plan.moves.begin(), rs.plan.moves.end());
  for (const std::vector<std::size_t>& step : *rs.plan.steps) {
    std::vector<std::size_t> shifted;
    for (const std::size_t i : step) shifted.push_back(i + offset);
    fronts.steps->push_back(std::move(shifted));
  }
  for (std::size_t m = 0; m < fronts.actions.size(); ++m) fronts.actions[m] += rs.plan.actions[m];
  fronts.assignment = rr.plan.assignment;
  note += "; fronts walled in after " + std::to_string(offset == 0 ? 0 : fronts.steps->size() - rs.plan.steps->size()) +
          " steps with " + std::to_string(unsettled) + " modules to go, finished by " + rr.answered_by + " in " +
          std::to_string(rs.plan.steps->size()) + " steps";
  if (start.module_count() <= kRetimeWholeModules) note += retime_whole(start, sp, fronts);
  return true;
}

// Above this many modules the fronts run before the sequential plan is packed, and a complete, checked front plan
// answers without the packing: there the fronts finish far below any packing measured (polycube pairs, 44 steps
// against 97 at 2000 modules, 69 against 238-249 at 4000), whose 1.9-4.5 s at 4000 were spent for nothing.
constexpr std::size_t kFrontsFirstModules = 1000;

// The fronts' complete plan `f` as the answer, when both checkers accept it (else false, and nothing changed).
bool answer_by_fronts(const graph::Configuration& start, const graph::Configuration& goal, FrontPlan& f, double seconds,
                      PlanResult& r) {
  Plan& p = f.plan;
  const proofs::PlanCheckResult c = proofs::check_plan(start, goal, p.placement, p.assignment, to_steps(p), p.actions);
  const proofs::StepCheckResult st =
      c.ok ? proofs::check_steps(start, to_steps(p), *p.steps) : proofs::StepCheckResult{false, std::nullopt, c.reason};
  if (!st.ok) return false;
  p.lower_bound = r.plan.lower_bound;
  p.makespan_lower_bound = bottleneck_bound(start, goal, p.placement);
  p.verified = true;
  const std::string note = "parallel: fronts, " + std::to_string(p.steps->size()) + " steps, " +
                           std::to_string(p.moves.size()) + " moves (" + std::to_string(seconds).substr(0, 5) +
                           " s), kept; the sequential plan (" + std::to_string(r.plan.moves.size()) +
                           " moves) not packed: above " + std::to_string(kFrontsFirstModules) +
                           " modules complete fronts answer first";
  r.final_configuration = played(start, p, r.final_configuration.design().name());
  say_fronts_answered(r, "fronts", p, seconds);
  r.plan = std::move(p);
  r.note = r.note.empty() ? note : r.note + "; " + note;
  return true;
}

}  // namespace

PlanResult plan_parallel(const graph::Configuration& start, const graph::Configuration& goal,
                         const PlanParams& params) {
  const auto t0 = Clock::now();
  PlanResult r = plan(start, goal, params);
  if (r.status != Status::solved) return r;
  ScheduleParams sp;
  sp.deadline = params.deadline;
  std::optional<FrontPlan> f;
  if (start.module_count() > kFrontsFirstModules && start.module_count() <= kFrontsMaxModules) {
    const auto t = Clock::now();
    f = detail::best_fronts(start, goal, r.plan.placement, sp.deadline, r.plan.moves.size());
    if (f && f->complete &&
        answer_by_fronts(start, goal, *f, std::chrono::duration<double>(Clock::now() - t).count(), r)) {
      r.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
      return r;
    }
  }
  ScheduleResult s = schedule(start, r.plan, sp);
  Plan scheduled = std::move(s.plan);
  const auto t1 = Clock::now();
  scheduled.makespan_lower_bound = bottleneck_bound(start, goal, scheduled.placement);
  const auto t2 = Clock::now();
  // schedule() has run the step checker; the reordered moves go through the labelled sequential check.
  std::optional<std::string> problem;
  if (const proofs::PlanCheckResult c = proofs::check_plan(start, goal, scheduled.placement, scheduled.assignment,
                                                           to_steps(scheduled), scheduled.actions);
      !c.ok) {
    problem = c.reason;
  }
  const auto t3 = Clock::now();
  const auto secs = [](Clock::time_point a, Clock::time_point b) {
    return std::to_string(std::chrono::duration<double>(b - a).count()).substr(0, 5);
  };
  std::string note =
      "parallel: " + std::to_string(scheduled.steps->size()) + " steps, dependency chain " +
      std::to_string(s.critical_path) + " (packing " +
      secs(t1 - std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.seconds)), t1) +
      " s, bound " + secs(t1, t2) + " s, checks " + secs(t2, t3) + " s)";
  if (s.restarts > 0) note += " after " + std::to_string(s.restarts) + " restarts";
  if (s.sequential) note += " (one move a step: " + s.note + ")";
  if (problem) {
    // Never reached when the scheduler and the checkers agree; the sequential plan stands, one move a step.
    scheduled = one_move_a_step(r.plan);
    scheduled.makespan_lower_bound = bottleneck_bound(start, goal, scheduled.placement);
    note = "parallel: the scheduled plan failed the check (" + *problem + "), one move a step";
  }
  // The front planner on the same placement: kept when it checks and takes fewer steps.
  const auto t4 = Clock::now();
  // It can only win below the scheduled makespan. Above 1000 modules one run with claimed holes, stopped when it
  // stalls and finished below (4000: 243 -> 164 steps); above 4000 none (the time grows with n times the box).
  std::optional<Plan> fronts;
  std::string rest_by;  // what planned the rest when the fronts walled themselves in
  if (!f && start.module_count() <= kFrontsMaxModules && scheduled.steps->size() > 1) {
    f = detail::best_fronts(start, goal, scheduled.placement, sp.deadline, scheduled.steps->size() - 1);
  }
  if (f && !f->complete && f->plan.steps->size() + 1 >= scheduled.steps->size()) {
    note += "; fronts: walled in after " + std::to_string(f->plan.steps->size()) + " steps, no gain";
  } else if (start.module_count() <= kFrontsMaxModules && !f) {
    note += "; fronts: no fewer steps";
  }
  if (f && (f->complete || f->plan.steps->size() + 1 < scheduled.steps->size())) {
    fronts = std::move(f->plan);
    if (!f->complete && !append_rest(start, goal, params, sp, f->unsettled, *fronts, note, rest_by)) fronts.reset();
  }
  if (fronts) {
    const proofs::PlanCheckResult c =
        proofs::check_plan(start, goal, fronts->placement, fronts->assignment, to_steps(*fronts), fronts->actions);
    const proofs::StepCheckResult st = c.ok ? proofs::check_steps(start, to_steps(*fronts), *fronts->steps)
                                            : proofs::StepCheckResult{false, std::nullopt, c.reason};
    note += "; fronts: ";
    if (!st.ok) {
      note += "rejected by the checker (" + st.reason + ")";
    } else {
      note += std::to_string(fronts->steps->size()) + " steps, " + std::to_string(fronts->moves.size()) + " moves (" +
              secs(t4, Clock::now()) + " s)";
      const std::size_t a = fronts->steps->size(), b = scheduled.steps->size();
      if (a < b || (a == b && fronts->moves.size() < scheduled.moves.size())) {
        fronts->lower_bound = scheduled.lower_bound;
        fronts->makespan_lower_bound = scheduled.makespan_lower_bound;
        scheduled = std::move(*fronts);
        note += ", kept";
        say_fronts_answered(r, f->complete ? "fronts" : "fronts, walled in, the rest by " + rest_by, scheduled,
                            std::chrono::duration<double>(Clock::now() - t4).count());
        r.final_configuration = played(start, scheduled, r.final_configuration.design().name());
      }
    }
  }
  if (params.placement == Placement::overlap && start.module_count() <= kOtherPlacementsModules &&
      scheduled.steps->size() > 1) {
    note += fronts_elsewhere(start, goal, sp.deadline, scheduled, r);
  }
  scheduled.verified = true;
  r.plan = std::move(scheduled);
  r.note = r.note.empty() ? note : r.note + "; " + note;
  r.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace mrs::planning
