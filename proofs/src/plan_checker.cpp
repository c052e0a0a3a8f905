// SPDX-License-Identifier: BSD-3-Clause
// The plan checker replays the moves on its own occupancy index. It deliberately re-derives everything
// (move legality, articulation, connectivity) from the definitions in docs/design/moves.md, sharing nothing with
// planning/. Connectivity is decided exactly: a local test around the moving module when it is conclusive, else
// breadth-first searches from the mover's neighbours until they meet or one side runs out.
#include "mrs/proofs/plan_checker.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "mrs/graph/algorithms.hpp"

namespace mrs::proofs {
namespace {

using graph::Cell;

std::string show(Cell c) {
  return "(" + std::to_string(c.x) + ", " + std::to_string(c.y) + ", " + std::to_string(c.z) + ")";
}

// Which module holds a cell. A dense box when the cells involved fit in a modest volume (the usual case),
// a hash map otherwise, so that the checker stays linear per step on large plans.
class Occupancy {
 public:
  Occupancy(Cell low, Cell high) {
    const auto span = [](int a, int b) { return static_cast<std::int64_t>(b) - a + 1; };
    const std::int64_t volume = span(low.x, high.x) * span(low.y, high.y) * span(low.z, high.z);
    if (volume <= kDenseLimit) {
      low_ = low;
      sx_ = span(low.x, high.x);
      sy_ = span(low.y, high.y);
      sz_ = span(low.z, high.z);
      dense_.assign(static_cast<std::size_t>(volume), kEmpty);
      use_dense_ = true;
    }
  }
  [[nodiscard]] std::int64_t get(Cell c) const {
    if (use_dense_) {
      const auto i = index(c);
      return i < 0 ? kEmpty : dense_[static_cast<std::size_t>(i)];
    }
    const auto it = sparse_.find(c);
    return it == sparse_.end() ? kEmpty : it->second;
  }
  [[nodiscard]] bool occupied(Cell c) const { return get(c) != kEmpty; }
  // Cells set here are always inside the box (the box covers every cell of the plan).
  void set(Cell c, std::int64_t module) {
    if (use_dense_) {
      dense_[static_cast<std::size_t>(index(c))] = module;
    } else if (module == kEmpty) {
      sparse_.erase(c);
    } else {
      sparse_[c] = module;
    }
  }
  static constexpr std::int64_t kEmpty = -1;

 private:
  static constexpr std::int64_t kDenseLimit = 1 << 24;
  [[nodiscard]] std::int64_t index(Cell c) const {
    const std::int64_t x = static_cast<std::int64_t>(c.x) - low_.x;
    const std::int64_t y = static_cast<std::int64_t>(c.y) - low_.y;
    const std::int64_t z = static_cast<std::int64_t>(c.z) - low_.z;
    if (x < 0 || y < 0 || z < 0 || x >= sx_ || y >= sy_ || z >= sz_) return -1;
    return (z * sy_ + y) * sx_ + x;
  }
  bool use_dense_ = false;
  Cell low_;
  std::int64_t sx_ = 0, sy_ = 0, sz_ = 0;
  std::vector<std::int64_t> dense_;
  std::unordered_map<Cell, std::int64_t, graph::CellHash> sparse_;
};

constexpr std::array<Cell, 6> kUnit{{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}}};

bool is_unit(Cell v) { return std::abs(v.x) + std::abs(v.y) + std::abs(v.z) == 1; }
bool perpendicular(Cell a, Cell b) { return a.x * b.x + a.y * b.y + a.z * b.z == 0; }

// The module on `from` counts as absent: it cannot support itself.
bool legal_slide(const Occupancy& occ, Cell from, Cell to) {
  const Cell d = to - from;
  if (!is_unit(d)) return false;
  for (const Cell n : kUnit) {
    if (perpendicular(d, n) && occ.occupied(from + n) && occ.occupied(to + n)) return true;
  }
  return false;
}

bool legal_convex(const Occupancy& occ, Cell from, Cell to) {
  const Cell v = to - from;
  for (const Cell d : kUnit) {
    const Cell n = v - d;
    if (!is_unit(n) || !perpendicular(d, n)) continue;
    if (occ.occupied(from + n) && !occ.occupied(from + d)) return true;
  }
  return false;
}

bool touches_module(const Occupancy& occ, Cell c) {
  for (const Cell d : kUnit) {
    if (occ.occupied(c + d)) return true;
  }
  return false;
}

// Whether the face neighbours of `v` that hold modules are pairwise joined by paths of modules inside the 3x3x3
// block around v, not through v. Such paths are paths of the configuration without v, so a true answer proves
// that they lie in one component of it; false proves nothing (they may be joined further away).
bool neighbours_joined_locally(const Occupancy& occ, Cell v) {
  // Block cells as indices 0..26 ((dz+1)*9 + (dy+1)*3 + dx+1); v itself (13) is never entered.
  std::array<char, 27> held{};
  std::array<char, 27> seen{};
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx) {
        const int i = (dz + 1) * 9 + (dy + 1) * 3 + dx + 1;
        held[static_cast<std::size_t>(i)] = i != 13 && occ.occupied(v + Cell{dx, dy, dz}) ? 1 : 0;
      }
  const auto index_of = [](Cell o) { return (o.z + 1) * 9 + (o.y + 1) * 3 + o.x + 1; };
  int first = -1;
  int face_neighbours = 0;
  for (const Cell d : kUnit) {
    if (!held[static_cast<std::size_t>(index_of(d))]) continue;
    ++face_neighbours;
    if (first < 0) first = index_of(d);
  }
  if (face_neighbours <= 1) return true;
  std::array<int, 27> stack{};
  std::size_t top = 0;
  stack[top++] = first;
  seen[static_cast<std::size_t>(first)] = 1;
  while (top > 0) {
    const int i = stack[--top];
    const Cell c{i % 3 - 1, i / 3 % 3 - 1, i / 9 - 1};
    for (const Cell d : kUnit) {
      const Cell o = c + d;
      if (std::abs(o.x) > 1 || std::abs(o.y) > 1 || std::abs(o.z) > 1) continue;
      const auto j = static_cast<std::size_t>(index_of(o));
      if (!held[j] || seen[j]) continue;
      seen[j] = 1;
      stack[top++] = static_cast<int>(j);
    }
  }
  for (const Cell d : kUnit) {
    const auto j = static_cast<std::size_t>(index_of(d));
    if (held[j] && !seen[j]) return false;
  }
  return true;
}

// Whether the n - 1 modules other than the one on `v` are connected, given that all n are (the replay keeps that
// invariant: the start is checked connected, and every accepted step leaves the whole connected). Every component
// of the configuration without v contains a face neighbour of v (the whole is connected through v), so when the
// local test joins all of v's face neighbours the others are connected. Otherwise the local test is inconclusive
// and breadth-first searches decide, one from each face neighbour, never entering v, taking one cell each in
// turn: two that reach each other's cells join (union-find over at most six); all joined, the others are
// connected; a joined group whose searches all run out of cells first has explored a whole component of the
// rest without the other neighbours, so the others are not. Exact either way; a search stops at the smaller side
// (a dangling branch after its own size, neighbours joined by a short cycle after a few cells), where one full
// search was O(n) per step (a tenth of a 4000-module plan's time).
class Connectivity {
 public:
  explicit Connectivity(std::size_t n) : mark_(n, 0) {}

  bool others_connected_without(const Occupancy& occ, Cell v) {
    if (neighbours_joined_locally(occ, v)) return touches_module(occ, v);
    ++stamp_;
    std::array<std::size_t, 6> group{};
    std::array<std::size_t, 6> head{};
    std::size_t k = 0;
    for (const Cell d : kUnit) {
      const std::int64_t m = occ.get(v + d);
      if (m == Occupancy::kEmpty) continue;
      queue_[k].assign(1, v + d);
      mark_[static_cast<std::size_t>(m)] = stamp_ * 8 + k;
      group[k] = k;
      ++k;
    }
    if (k == 0) return false;
    const auto find = [&](std::size_t x) {
      while (group[x] != x) x = group[x] = group[group[x]];
      return x;
    };
    std::size_t groups = k;
    while (groups > 1) {
      for (std::size_t q = 0; q < k && groups > 1; ++q) {
        if (head[q] == queue_[q].size()) {
          bool alive = false;
          for (std::size_t r = 0; r < k && !alive; ++r) alive = find(r) == find(q) && head[r] < queue_[r].size();
          if (!alive) return false;
          continue;
        }
        const Cell c = queue_[q][head[q]++];
        for (const Cell d : kUnit) {
          const Cell next = c + d;
          if (next == v) continue;
          const std::int64_t m = occ.get(next);
          if (m == Occupancy::kEmpty) continue;
          std::uint64_t& mark = mark_[static_cast<std::size_t>(m)];
          if (mark / 8 != stamp_) {
            mark = stamp_ * 8 + q;
            queue_[q].push_back(next);
            continue;
          }
          const std::size_t a = find(q);
          const std::size_t b = find(static_cast<std::size_t>(mark % 8));
          if (a != b) {
            group[a] = b;
            --groups;
          }
        }
      }
    }
    return true;
  }

 private:
  std::vector<std::uint64_t> mark_;  // per module: stamp_ * 8 + the search that reached it
  std::uint64_t stamp_ = 0;
  std::array<std::vector<Cell>, 6> queue_;
};

PlanCheckResult failure(std::optional<std::size_t> step, std::string reason) {
  return PlanCheckResult{false, step, std::move(reason)};
}

// Replays the steps on the start and checks each one against the goal's cells `goal_cells` (which must be where
// the goal is built); on success, `where` holds every start module's final cell.
// Steps between two looks at the clock: a step costs well under a microsecond when the local test decides, a
// few breadth-first searches (at most O(n), usually the smaller side) otherwise.
constexpr std::size_t kDeadlinePoll = 256;

using Deadline = std::optional<mrs::Deadline>;

PlanCheckResult replay(const graph::Configuration& start, const graph::Configuration& goal,
                       const std::vector<Cell>& goal_cells_placed, const std::vector<PlanStep>& steps,
                       const std::optional<std::vector<std::size_t>>& stated_actions, std::vector<Cell>& where,
                       const Deadline& deadline) {
  const std::size_t n = start.module_count();
  if (n != goal.module_count()) {
    return failure(std::nullopt,
                   "start has " + std::to_string(n) + " modules but goal has " + std::to_string(goal.module_count()));
  }
  if (n == 0) {
    return steps.empty() ? PlanCheckResult{true, std::nullopt, ""} : failure(0, "no module can move in an empty start");
  }
  if (!graph::is_connected(start.design())) return failure(std::nullopt, "the start configuration is disconnected");
  if (!graph::is_connected(goal.design())) return failure(std::nullopt, "the goal configuration is disconnected");

  // A box around every cell the plan mentions, one cell wider so that support lookups stay inside.
  Cell low = start.cell(graph::ModuleId{0});
  Cell high = low;
  const auto extend = [&](Cell c) {
    low = {std::min(low.x, c.x - 1), std::min(low.y, c.y - 1), std::min(low.z, c.z - 1)};
    high = {std::max(high.x, c.x + 1), std::max(high.y, c.y + 1), std::max(high.z, c.z + 1)};
  };
  for (const Cell c : start.cells()) extend(c);
  for (const Cell c : goal_cells_placed) extend(c);
  for (const PlanStep& s : steps) {
    extend(s.from);
    extend(s.to);
  }
  Occupancy occ(low, high);
  where = start.cells();
  for (std::size_t i = 0; i < n; ++i) occ.set(where[i], static_cast<std::int64_t>(i));

  std::vector<std::size_t> counted(n, 0);
  Connectivity connectivity(n);
  for (std::size_t k = 0; k < steps.size(); ++k) {
    if (deadline && k % kDeadlinePoll == 0 && deadline->expired()) {
      PlanCheckResult stopped = failure(k, "the time limit stopped the check at step " + std::to_string(k));
      stopped.stopped = true;
      return stopped;
    }
    const PlanStep& s = steps[k];
    const std::string at = "step " + std::to_string(k) + ": ";
    if (s.module.index() >= n)
      return failure(k, at + "module id " + std::to_string(s.module.value) + " does not exist");
    const std::size_t m = s.module.index();
    if (where[m] != s.from) {
      return failure(k, at + "module is at " + show(where[m]) + ", not at the stated origin " + show(s.from));
    }
    if (occ.occupied(s.to)) return failure(k, at + "target " + show(s.to) + " is occupied");
    const bool legal = s.kind == StepKind::slide ? legal_slide(occ, s.from, s.to) : legal_convex(occ, s.from, s.to);
    if (!legal) {
      return failure(k, at + "no legal " + std::string(s.kind == StepKind::slide ? "slide" : "convex transition") +
                            " from " + show(s.from) + " to " + show(s.to));
    }
    if (n > 1 && !connectivity.others_connected_without(occ, s.from)) {
      return failure(k, at + "the other modules are disconnected without the moving module at " + show(s.from));
    }
    occ.set(s.from, Occupancy::kEmpty);
    occ.set(s.to, static_cast<std::int64_t>(m));
    where[m] = s.to;
    ++counted[m];
    // The others are connected (just checked; for n = 1 there are none), so the whole is connected exactly when
    // the moved module touches one of them: a module that touches none is a component of its own.
    if (n > 1 && !touches_module(occ, s.to)) {
      return failure(k, at + "the configuration is disconnected after the move to " + show(s.to));
    }
  }

  std::vector<Cell> final_cells = where;
  std::vector<Cell> goal_cells = goal_cells_placed;
  std::sort(final_cells.begin(), final_cells.end());
  std::sort(goal_cells.begin(), goal_cells.end());
  if (final_cells != goal_cells) {
    std::size_t missing = 0;
    for (const Cell c : goal_cells) missing += std::binary_search(final_cells.begin(), final_cells.end(), c) ? 0 : 1;
    return failure(std::nullopt, "the final configuration misses " + std::to_string(missing) + " goal cells");
  }
  if (stated_actions) {
    if (stated_actions->size() != n) {
      return failure(std::nullopt, "action counts name " + std::to_string(stated_actions->size()) +
                                       " modules, the start has " + std::to_string(n));
    }
    for (std::size_t i = 0; i < n; ++i) {
      if ((*stated_actions)[i] != counted[i]) {
        return failure(std::nullopt,
                       "module " +
                           start.design().module(graph::ModuleId{static_cast<std::uint32_t>(i)}).label.to_string() +
                           " is stated to make " + std::to_string((*stated_actions)[i]) + " moves but makes " +
                           std::to_string(counted[i]));
      }
    }
  }
  return PlanCheckResult{true, std::nullopt, ""};
}

// A proper lattice rotation: one ±1 per row and column, determinant +1.
bool proper_rotation(const graph::Rotation& r) {
  for (int i = 0; i < 3; ++i) {
    int row = 0;
    int column = 0;
    for (int j = 0; j < 3; ++j) {
      const int a = r.m[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
      const int b = r.m[static_cast<std::size_t>(j)][static_cast<std::size_t>(i)];
      if (a < -1 || a > 1) return false;
      row += std::abs(a);
      column += std::abs(b);
    }
    if (row != 1 || column != 1) return false;
  }
  const auto& m = r.m;
  const int det = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                  m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) + m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
  return det == 1;
}

}  // namespace

PlanCheckResult check_plan(const graph::Configuration& start, const graph::Configuration& goal,
                           const std::vector<PlanStep>& steps,
                           const std::optional<std::vector<std::size_t>>& stated_actions) {
  std::vector<Cell> where;
  return replay(start, goal, goal.cells(), steps, stated_actions, where, std::nullopt);
}

namespace {

PlanCheckResult check_labelled(const graph::Configuration& start, const graph::Configuration& goal,
                               const graph::Pose& placement, const std::vector<graph::ModuleId>& assignment,
                               const std::vector<PlanStep>& steps,
                               const std::optional<std::vector<std::size_t>>& stated_actions,
                               const Deadline& deadline) {
  if (!proper_rotation(placement.rotation)) {
    return failure(std::nullopt, "the placement's rotation is not a proper lattice rotation");
  }
  const std::size_t n = goal.module_count();
  if (assignment.size() != n) {
    return failure(std::nullopt, "the assignment names " + std::to_string(assignment.size()) +
                                     " goal modules, the goal has " + std::to_string(n));
  }
  std::vector<char> used(start.module_count(), 0);
  for (std::size_t g = 0; g < n; ++g) {
    const std::size_t m = assignment[g].index();
    if (m >= start.module_count()) {
      return failure(std::nullopt, "the assignment names start module id " + std::to_string(assignment[g].value) +
                                       ", which does not exist");
    }
    if (used[m]) {
      return failure(std::nullopt, "the assignment gives start module " +
                                       start.design().module(assignment[g]).label.to_string() + " two goal modules");
    }
    used[m] = 1;
  }
  std::vector<Cell> placed;
  placed.reserve(n);
  for (std::size_t g = 0; g < n; ++g) {
    placed.push_back(placement.apply(*goal.design().modules()[g].cell));
  }
  std::vector<Cell> where;
  PlanCheckResult r = replay(start, goal, placed, steps, stated_actions, where, deadline);
  if (!r.ok) return r;
  for (std::size_t g = 0; g < n; ++g) {
    const graph::Module& wanted = goal.design().modules()[g];
    const graph::Module& given = start.design().module(assignment[g]);
    const std::size_t m = assignment[g].index();
    if (where[m] != placed[g]) {
      return failure(std::nullopt, "goal module " + wanted.label.to_string() + " is assigned module " +
                                       given.label.to_string() + ", which ends on " + show(where[m]) +
                                       ", not on the goal module's placed cell " + show(placed[g]));
    }
    if (!wanted.functions.subset_of(given.functions)) {
      std::string need;
      for (const std::string& f : wanted.functions.names()) need += (need.empty() ? "" : ", ") + f;
      std::string has;
      for (const std::string& f : given.functions.names()) has += (has.empty() ? "" : ", ") + f;
      return failure(std::nullopt, "goal module " + wanted.label.to_string() + " needs functions [" + need +
                                       "] but module " + given.label.to_string() + " with [" + has +
                                       "] ends on its cell " + show(placed[g]));
    }
  }
  return r;
}

}  // namespace

PlanCheckResult check_plan(const graph::Configuration& start, const graph::Configuration& goal,
                           const graph::Pose& placement, const std::vector<graph::ModuleId>& assignment,
                           const std::vector<PlanStep>& steps,
                           const std::optional<std::vector<std::size_t>>& stated_actions) {
  return check_labelled(start, goal, placement, assignment, steps, stated_actions, std::nullopt);
}

PlanCheckResult check_plan(const graph::Configuration& start, const graph::Configuration& goal,
                           const graph::Pose& placement, const std::vector<graph::ModuleId>& assignment,
                           const std::vector<PlanStep>& steps,
                           const std::optional<std::vector<std::size_t>>& stated_actions,
                           const mrs::Deadline& deadline) {
  return check_labelled(start, goal, placement, assignment, steps, stated_actions, deadline);
}

}  // namespace mrs::proofs
