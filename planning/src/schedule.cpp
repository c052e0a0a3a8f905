// SPDX-License-Identifier: BSD-3-Clause
// Packing a sequential plan into parallel steps (SPEC §5, "Parallel steps").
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
#include <set>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mrs/core/assert.hpp"
#include "mrs/proofs/plan_checker.hpp"
#include "mrs/proofs/step_checker.hpp"

namespace mrs::planning {
namespace {

using graph::Cell;
using Clock = std::chrono::steady_clock;

constexpr std::array<Cell, 6> kUnit{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

bool perpendicular(Cell a, Cell b) { return a.x * b.x + a.y * b.y + a.z * b.z == 0; }

// What one move touches: the cells it writes (start, target, corners) and the cells it reads (supports, pivot).
struct Footprint {
  std::array<Cell, 4> writes{};
  std::size_t write_count = 0;
  std::array<Cell, 2> reads{};
  std::size_t read_count = 0;
};

std::vector<Footprint> footprints(const graph::Configuration& start, const std::vector<Move>& moves) {
  std::unordered_set<Cell, graph::CellHash> occupied;
  for (const Cell c : start.cells()) occupied.insert(c);
  std::vector<Footprint> out(moves.size());
  for (std::size_t i = 0; i < moves.size(); ++i) {
    const Move& m = moves[i];
    Footprint& f = out[i];
    f.writes[f.write_count++] = m.from;
    f.writes[f.write_count++] = m.to;
    const Cell v = m.to - m.from;
    if (m.kind == MoveKind::slide) {
      for (const Cell n : kUnit) {
        if (perpendicular(v, n) && occupied.contains(m.from + n) && occupied.contains(m.to + n)) {
          f.reads[f.read_count++] = m.from + n;
          f.reads[f.read_count++] = m.to + n;
          break;
        }
      }
    } else {
      // Both corners count as written (the checker counts every legal decomposition's corner); the pivot is the
      // one of a decomposition legal in the replay.
      for (const Cell d : kUnit) {
        const Cell n = v - d;
        if (std::abs(n.x) + std::abs(n.y) + std::abs(n.z) != 1 || !perpendicular(d, n)) continue;
        f.writes[f.write_count++] = m.from + d;
        if (f.read_count == 0 && occupied.contains(m.from + n) && !occupied.contains(m.from + d)) {
          f.reads[f.read_count++] = m.from + n;
        }
      }
    }
    occupied.erase(m.from);
    occupied.insert(m.to);
  }
  return out;
}

// The dependency graph: succ[i] lists the moves that wait for i (duplicates harmless), indeg[i] counts i's waits.
struct Dependencies {
  std::vector<std::vector<std::uint32_t>> succ;
  std::vector<std::uint32_t> indeg;
  void add(std::size_t before, std::size_t after) {
    succ[before].push_back(static_cast<std::uint32_t>(after));
    ++indeg[after];
  }
};

Dependencies dependencies(const std::vector<Footprint>& prints) {
  Dependencies g;
  g.succ.resize(prints.size());
  g.indeg.assign(prints.size(), 0);
  struct Hazard {
    std::int64_t writer = -1;
    std::vector<std::uint32_t> readers;  // since the last writer
  };
  std::unordered_map<Cell, Hazard, graph::CellHash> cells;
  for (std::size_t i = 0; i < prints.size(); ++i) {
    const Footprint& f = prints[i];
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
      if (b != i) g.add(b, i);
    }
    for (std::size_t k = 0; k < f.write_count; ++k) {
      Hazard& h = cells[f.writes[k]];
      h.writer = static_cast<std::int64_t>(i);
      h.readers.clear();
    }
    for (std::size_t k = 0; k < f.read_count; ++k) {
      Hazard& h = cells[f.reads[k]];
      if (h.readers.empty() || h.readers.back() != i) h.readers.push_back(static_cast<std::uint32_t>(i));
    }
  }
  return g;
}

// The configuration during packing: which module holds a cell, and which modules move in the step being built.
struct Lattice {
  std::unordered_map<Cell, std::uint32_t, graph::CellHash> at;
  std::vector<char> moving;
  std::vector<std::uint32_t> seen;  // breadth-first search marks, by generation
  std::uint32_t generation = 0;

  [[nodiscard]] bool is_static(Cell c) const {
    const auto it = at.find(c);
    return it != at.end() && !moving[it->second];
  }

  // Whether the static face neighbours of v are joined by static paths inside the 3×3×3 block around v, not
  // through v: if so (and the static set is connected), the static set without v is connected.
  [[nodiscard]] bool joined_locally(Cell v) const {
    std::array<char, 27> held{};
    std::array<char, 27> mark{};
    const auto index_of = [](Cell o) { return (o.z + 1) * 9 + (o.y + 1) * 3 + o.x + 1; };
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Cell o{dx, dy, dz};
          const int i = index_of(o);
          held[static_cast<std::size_t>(i)] = i != 13 && is_static(v + o) ? 1 : 0;
        }
    int first = -1;
    for (const Cell d : kUnit) {
      if (held[static_cast<std::size_t>(index_of(d))] && first < 0) first = index_of(d);
    }
    if (first < 0) return false;
    std::array<int, 27> stack{};
    std::size_t top = 0;
    stack[top++] = first;
    mark[static_cast<std::size_t>(first)] = 1;
    while (top > 0) {
      const int i = stack[--top];
      const Cell c{i % 3 - 1, i / 3 % 3 - 1, i / 9 - 1};
      for (const Cell d : kUnit) {
        const Cell o = c + d;
        if (std::abs(o.x) > 1 || std::abs(o.y) > 1 || std::abs(o.z) > 1) continue;
        const auto j = static_cast<std::size_t>(index_of(o));
        if (!held[j] || mark[j]) continue;
        mark[j] = 1;
        stack[top++] = static_cast<int>(j);
      }
    }
    for (const Cell d : kUnit) {
      const auto j = static_cast<std::size_t>(index_of(d));
      if (held[j] && !mark[j]) return false;
    }
    return true;
  }

  // Static modules reached from a static neighbour of v without entering v.
  std::size_t static_reached_without(Cell v) {
    std::optional<Cell> seed;
    for (const Cell d : kUnit) {
      if (is_static(v + d)) {
        seed = v + d;
        break;
      }
    }
    if (!seed) return 0;
    ++generation;
    std::deque<Cell> queue{*seed};
    seen[at.at(*seed)] = generation;
    std::size_t count = 1;
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      for (const Cell d : kUnit) {
        const Cell o = c + d;
        if (o == v) continue;
        const auto it = at.find(o);
        if (it == at.end() || moving[it->second] || seen[it->second] == generation) continue;
        seen[it->second] = generation;
        ++count;
        queue.push_back(o);
      }
    }
    return count;
  }
};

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
  Lattice lat;
  lat.moving.assign(n, 0);
  lat.seen.assign(n, 0);
  for (std::size_t m = 0; m < n; ++m) lat.at.emplace(start.cell(graph::ModuleId{static_cast<std::uint32_t>(m)}),
                                                      static_cast<std::uint32_t>(m));
  std::set<std::size_t> ready;
  for (std::size_t i = 0; i < moves.size(); ++i) {
    if (g.indeg[i] == 0) ready.insert(i);
  }
  std::vector<char> done(moves.size(), 0);
  std::size_t earliest_pending = 0;
  std::size_t statics = n;
  while (!ready.empty()) {
    if (params.deadline && Clock::now() > *params.deadline) {
      out.out_of_time = true;
      return out;
    }
    std::vector<std::size_t> step;
    std::size_t searches = 0;
    for (const std::size_t i : ready) {
      const Cell v = moves[i].from;
      const std::uint32_t module = lat.at.at(v);
      bool keeps = lat.joined_locally(v);
      if (!keeps && searches < params.searches_per_step) {
        ++searches;
        keeps = lat.static_reached_without(v) == statics - 1;
      }
      if (!keeps) continue;
      lat.moving[module] = 1;
      --statics;
      step.push_back(i);
    }
    if (step.empty()) {
      out.dead_end = true;
      out.stuck_at = earliest_pending;
      for (std::size_t k = earliest_pending + 1; k < moves.size(); ++k) {
        if (done[k]) out.ran_after_stuck.push_back(k);
      }
      return out;
    }
    for (const std::size_t i : step) lat.at.erase(moves[i].from);
    for (const std::size_t i : step) {
      const std::uint32_t module = static_cast<std::uint32_t>(moves[i].module.index());
      lat.at.emplace(moves[i].to, module);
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
  const std::vector<Footprint> prints = footprints(start, plan.moves);
  Dependencies g = dependencies(prints);
  {
    // Edges go from earlier to later moves: the list order is topological.
    std::vector<std::size_t> depth(plan.moves.size(), 1);
    for (std::size_t i = 0; i < plan.moves.size(); ++i) {
      for (const std::uint32_t j : g.succ[i]) depth[j] = std::max(depth[j], depth[i] + 1);
      result.critical_path = std::max(result.critical_path, depth[i]);
    }
  }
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
  if (!verdict.ok) return finish(one_move_a_step(plan), true, "the step checker rejected the packing: " + verdict.reason);
  return finish(std::move(out), false, "");
}

PlanResult plan_parallel(const graph::Configuration& start, const graph::Configuration& goal,
                         const PlanParams& params) {
  const auto t0 = Clock::now();
  PlanResult r = plan(start, goal, params);
  if (r.status != Status::solved) return r;
  ScheduleParams sp;
  if (params.time_limit_seconds) {
    sp.deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*params.time_limit_seconds));
  }
  ScheduleResult s = schedule(start, r.plan, sp);
  Plan scheduled = std::move(s.plan);
  const auto t1 = Clock::now();
  scheduled.makespan_lower_bound = bottleneck_bound(start, goal, scheduled.placement);
  const auto t2 = Clock::now();
  const std::optional<std::string> problem = verify_labelled(start, goal, scheduled);
  const auto t3 = Clock::now();
  const auto secs = [](Clock::time_point a, Clock::time_point b) {
    return std::to_string(std::chrono::duration<double>(b - a).count()).substr(0, 5);
  };
  std::string note = "parallel: " + std::to_string(scheduled.steps->size()) + " steps, dependency chain " +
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
  scheduled.verified = true;
  r.plan = std::move(scheduled);
  r.note = r.note.empty() ? note : r.note + "; " + note;
  r.stats.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  return r;
}

}  // namespace mrs::planning
