// SPDX-License-Identifier: BSD-3-Clause
// The step checker replays parallel steps on its own occupancy map and re-derives every condition of
// docs/design/moves.md ("Parallel steps") from the definitions: legality against the step's starting configuration with
// supports among the modules that stay, disjoint cells, the static modules connected, the whole connected afterwards.
// Connectivity is decided by plain breadth-first searches (two per step): simple and exact.
#include "mrs/proofs/step_checker.hpp"

#include <array>
#include <cstdint>
#include <cstdlib>
#include <deque>
#include <string>
#include <unordered_map>
#include <vector>

namespace mrs::proofs {
namespace {

using graph::Cell;

std::string show(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
}

constexpr std::array<Cell, 6> kUnit{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

bool is_unit(Cell v) { return std::abs(v.x) + std::abs(v.y) + std::abs(v.z) == 1; }
bool perpendicular(Cell a, Cell b) { return a.x * b.x + a.y * b.y + a.z * b.z == 0; }

StepCheckResult failure(std::optional<std::size_t> step, std::string reason) {
  return StepCheckResult{false, step, std::move(reason)};
}

// Cell -> module index; `moving` flags the modules of the current step.
struct World {
  std::unordered_map<Cell, std::uint32_t, graph::CellHash> at;
  std::vector<Cell> where;
  std::vector<char> moving;

  [[nodiscard]] bool occupied(Cell c) const { return at.contains(c); }
  [[nodiscard]] bool held_by_static(Cell c) const {
    const auto it = at.find(c);
    return it != at.end() && !moving[it->second];
  }
  // Modules reached from `seed` over face-adjacent occupied cells, entering only static modules when `statics_only`.
  [[nodiscard]] std::size_t reached_from(Cell seed, bool statics_only) const {
    std::vector<char> seen(where.size(), 0);
    std::deque<Cell> queue{seed};
    seen[at.at(seed)] = 1;
    std::size_t count = 1;
    while (!queue.empty()) {
      const Cell c = queue.front();
      queue.pop_front();
      for (const Cell d : kUnit) {
        const auto it = at.find(c + d);
        if (it == at.end() || seen[it->second] || (statics_only && moving[it->second])) continue;
        seen[it->second] = 1;
        ++count;
        queue.push_back(c + d);
      }
    }
    return count;
  }
};

// The corners a + d of the legal decompositions of a convex transition from -> to (v = d + n, pivot a + n held by a
// static module, corner empty); empty when the transition is illegal.
std::vector<Cell> legal_convex_corners(const World& w, Cell from, Cell to) {
  std::vector<Cell> corners;
  const Cell v = to - from;
  for (const Cell d : kUnit) {
    const Cell n = v - d;
    if (!is_unit(n) || !perpendicular(d, n)) continue;
    if (w.held_by_static(from + n) && !w.occupied(from + d)) corners.push_back(from + d);
  }
  return corners;
}

bool legal_static_slide(const World& w, Cell from, Cell to) {
  const Cell d = to - from;
  if (!is_unit(d)) return false;
  for (const Cell n : kUnit) {
    if (perpendicular(d, n) && w.held_by_static(from + n) && w.held_by_static(to + n)) return true;
  }
  return false;
}

// Every move exactly once, in steps that each move something.
std::optional<StepCheckResult> check_partition(const std::vector<PlanStep>& moves,
                                               const std::vector<std::vector<std::size_t>>& steps) {
  std::vector<std::size_t> step_of(moves.size(), steps.size());
  for (std::size_t s = 0; s < steps.size(); ++s) {
    if (steps[s].empty()) return failure(s, "step " + std::to_string(s) + " moves no module");
    for (const std::size_t i : steps[s]) {
      if (i >= moves.size()) {
        return failure(s, "step " + std::to_string(s) + " names move " + std::to_string(i) + " of " +
                              std::to_string(moves.size()));
      }
      if (step_of[i] != steps.size()) {
        return failure(s, "move " + std::to_string(i) + " is in step " + std::to_string(step_of[i]) + " and in step " +
                              std::to_string(s));
      }
      step_of[i] = s;
    }
  }
  for (std::size_t i = 0; i < moves.size(); ++i) {
    if (step_of[i] == steps.size()) return failure(std::nullopt, "move " + std::to_string(i) + " is in no step");
  }

  return std::nullopt;
}

// Step s, checked against the world as the step starts and then executed on it. used_by: which move uses a cell
// (start, target, corner), cleared here.
std::optional<StepCheckResult> check_step(World& w, const std::vector<PlanStep>& moves,
                                          const std::vector<std::vector<std::size_t>>& steps, std::size_t s,
                                          std::unordered_map<Cell, std::size_t, graph::CellHash>& used_by) {
  const std::size_t n = w.where.size();
  const std::string at = "step " + std::to_string(s) + ": ";
  const std::vector<std::size_t>& step = steps[s];
  for (const std::size_t i : step) {
    const PlanStep& mv = moves[i];
    if (mv.module.index() >= n) {
      return failure(s, at + "move " + std::to_string(i) + " names module id " + std::to_string(mv.module.value) +
                            ", which does not exist");
    }
    if (w.moving[mv.module.index()]) {
      return failure(s, at + "module id " + std::to_string(mv.module.value) + " makes two moves in one step");
    }
    w.moving[mv.module.index()] = 1;
  }
  used_by.clear();
  const auto use = [&](std::size_t i, Cell c) -> std::optional<StepCheckResult> {
    const auto [it, fresh] = used_by.emplace(c, i);
    if (fresh || it->second == i) return std::nullopt;
    const PlanStep& a = moves[it->second];
    const PlanStep& b = moves[i];
    if (a.from == b.to && a.to == b.from) {
      return failure(s, at + "moves " + std::to_string(it->second) + " and " + std::to_string(i) + " swap cells " +
                            show(a.from) + " and " + show(b.from));
    }
    return failure(
        s, at + "moves " + std::to_string(it->second) + " and " + std::to_string(i) + " both use cell " + show(c));
  };
  // Starts and targets first, so that a swap or a chain is named as such rather than as an occupied target.
  for (const std::size_t i : step) {
    const PlanStep& mv = moves[i];
    const std::size_t m = mv.module.index();
    if (w.where[m] != mv.from) {
      return failure(s, at + "move " + std::to_string(i) + ": module is at " + show(w.where[m]) +
                            ", not at the stated origin " + show(mv.from));
    }
    if (auto bad = use(i, mv.from)) return *bad;
    if (auto bad = use(i, mv.to)) return *bad;
  }
  for (const std::size_t i : step) {
    const PlanStep& mv = moves[i];
    const std::string which = at + "move " + std::to_string(i) + ": ";
    if (w.occupied(mv.to)) return failure(s, which + "target " + show(mv.to) + " is occupied at the step's start");
    std::vector<Cell> cells;
    if (mv.kind == StepKind::slide) {
      if (!legal_static_slide(w, mv.from, mv.to)) {
        return failure(s, which + "no slide from " + show(mv.from) + " to " + show(mv.to) +
                              " along two modules that stay in this step");
      }
    } else {
      const std::vector<Cell> corners = legal_convex_corners(w, mv.from, mv.to);
      if (corners.empty()) {
        return failure(s, which + "no convex transition from " + show(mv.from) + " to " + show(mv.to) +
                              " around a pivot that stays in this step");
      }
      cells = corners;
    }
    for (const Cell c : cells) {
      if (auto bad = use(i, c)) return *bad;
    }
  }
  // The modules that stay are connected.
  const std::size_t staying = n - step.size();
  std::optional<Cell> seed;
  for (std::size_t m = 0; m < n && !seed; ++m) {
    if (!w.moving[m]) seed = w.where[m];
  }
  if (!seed || w.reached_from(*seed, true) != staying) {
    return failure(s, at + "the modules that do not move are disconnected");
  }
  // Execute: all leave, then all arrive (the cells are disjoint, so the order does not matter).
  for (const std::size_t i : step) w.at.erase(moves[i].from);
  for (const std::size_t i : step) {
    w.at.emplace(moves[i].to, static_cast<std::uint32_t>(moves[i].module.index()));
    w.where[moves[i].module.index()] = moves[i].to;
    w.moving[moves[i].module.index()] = 0;
  }
  if (w.reached_from(*seed, false) != n) return failure(s, at + "the configuration is disconnected after the step");
  return std::nullopt;
}

// The listed order's end, each module's last target, against where the steps leave it.
std::optional<StepCheckResult> check_final(const graph::Configuration& start, const std::vector<PlanStep>& moves,
                                           const World& w) {
  const std::size_t n = start.module_count();
  std::vector<Cell> final_cells = start.cells();
  for (const PlanStep& mv : moves) {
    if (mv.module.index() < n) final_cells[mv.module.index()] = mv.to;
  }
  for (std::size_t m = 0; m < n; ++m) {
    if (final_cells[m] != w.where[m]) {
      return failure(std::nullopt, "module id " + std::to_string(m) + " ends the steps on " + show(w.where[m]) +
                                       " but the listed moves leave it on " + show(final_cells[m]));
    }
  }
  return std::nullopt;
}

}  // namespace

StepCheckResult check_steps(const graph::Configuration& start, const std::vector<PlanStep>& moves,
                            const std::vector<std::vector<std::size_t>>& steps) {
  const std::size_t n = start.module_count();
  if (auto bad = check_partition(moves, steps)) return *bad;

  World w;
  w.where = start.cells();
  w.moving.assign(n, 0);
  for (std::size_t m = 0; m < n; ++m) w.at.emplace(w.where[m], static_cast<std::uint32_t>(m));
  if (n > 0 && w.reached_from(w.where[0], false) != n) {
    return failure(std::nullopt, "the start configuration is disconnected");
  }

  // Per step: which move uses a cell (start, target, corner).
  std::unordered_map<Cell, std::size_t, graph::CellHash> used_by;
  for (std::size_t s = 0; s < steps.size(); ++s) {
    if (auto bad = check_step(w, moves, steps, s, used_by)) return *bad;
  }
  if (auto bad = check_final(start, moves, w)) return *bad;
  return StepCheckResult{true, std::nullopt, ""};
}

}  // namespace mrs::proofs
