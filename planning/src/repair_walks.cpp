// SPDX-License-Identifier: BSD-3-Clause
// Repairs that move few modules a short way (repair.hpp; planning/README.md, "Endgame"): a misplaced module
// walked into a hole of its colour as in a sliding puzzle, a cell opened for such a walk instead of a
// transposition, and bridges of borrowed modules around a module that holds the shape together. Each all or
// nothing, through the token model's snapshots.
#include <algorithm>
#include <optional>
#include <unordered_map>

#include "lattice.hpp"
#include "repair.hpp"

namespace mrs::planning::detail {
namespace {

using graph::Cell;

constexpr int kOpenedReach = 24;               // farthest misplaced module walked into a cell opened for it
constexpr std::size_t kWalkStates = 1u << 19;  // largest (module, hole) state space searched exactly
constexpr int kTokenMargin = 1;                // a walk's box: the two cells' box, this much wider on every side
constexpr std::size_t kBridgeLength = 6;  // longest bridge of borrowed modules around a module that holds the shape
constexpr std::size_t kBridges = 3;       // bridges built around one module (one per pair of parts it joins)

bool listed(const std::vector<Cell>& list, Cell c) { return std::find(list.begin(), list.end(), c) != list.end(); }

// A walk's box: the two cells' box, kTokenMargin wider on every side, its cells indexed densely.
struct TokenBox {
  Cell low, high;
  int nx = 0, ny = 0, nz = 0;
  std::size_t size = 0;

  TokenBox(Cell e, Cell s)
      : low(Cell{std::min(e.x, s.x), std::min(e.y, s.y), std::min(e.z, s.z)} -
            Cell{kTokenMargin, kTokenMargin, kTokenMargin}),
        high(Cell{std::max(e.x, s.x), std::max(e.y, s.y), std::max(e.z, s.z)} +
             Cell{kTokenMargin, kTokenMargin, kTokenMargin}),
        nx(high.x - low.x + 1),
        ny(high.y - low.y + 1),
        nz(high.z - low.z + 1),
        size(static_cast<std::size_t>(nx) * static_cast<std::size_t>(ny) * static_cast<std::size_t>(nz)) {}

  [[nodiscard]] bool inside(Cell c) const {
    return c.x >= low.x && c.y >= low.y && c.z >= low.z && c.x <= high.x && c.y <= high.y && c.z <= high.z;
  }
  [[nodiscard]] std::size_t index(Cell c) const {
    return static_cast<std::size_t>(((c.z - low.z) * ny + (c.y - low.y)) * nx + (c.x - low.x));
  }
  [[nodiscard]] Cell cell_at(std::size_t i) const {
    const int x = static_cast<int>(i) % nx, y = static_cast<int>(i) / nx % ny, z = static_cast<int>(i) / (nx * ny);
    return Cell{low.x + x, low.y + y, low.z + z};
  }
};

// The hole's cells of the fewest-steps walk of the module on s to e, by a breadth-first search over (module,
// hole) positions in the box; empty when there is none.
template <typename CanCross, typename LegalStep>
std::vector<Cell> exact_hole_walk(const TokenBox& box, Cell s, Cell e, bool own_colour, const CanCross& can_cross,
                                  const LegalStep& legal_step) {
  const std::size_t size = box.size;
  std::vector<Cell> holes;
  const std::size_t start = box.index(s) * size + box.index(e);
  std::vector<std::int64_t> parent(size * size, -1);
  parent[start] = static_cast<std::int64_t>(start);
  std::vector<std::size_t> queue{start};
  std::optional<std::size_t> reached;
  // Whether the neighbour on hole + kUnit[i] may step into the hole depends on the hole alone (the module walked is
  // one of the others), so each of the box's size x 6 steps is tested once, not once per module position.
  std::vector<signed char> legal(size * kUnit.size(), -1);
  for (std::size_t head = 0; head < queue.size() && !reached; ++head) {
    const std::size_t state = queue[head];
    const Cell token = box.cell_at(state / size), hole = box.cell_at(state % size);
    for (std::size_t i = 0; i < kUnit.size(); ++i) {
      const Cell from = hole + kUnit[i];
      if (!can_cross(from)) continue;
      signed char& known = legal[(state % size) * kUnit.size() + i];
      if (known < 0) known = legal_step(from, hole) ? 1 : 0;
      if (known == 0) continue;
      const Cell next_token = from == token ? hole : token;
      const std::size_t next = box.index(next_token) * size + box.index(from);
      if (parent[next] >= 0) continue;
      parent[next] = static_cast<std::int64_t>(state);
      queue.push_back(next);
      if (next_token == e && (!own_colour || from == s)) {
        reached = next;
        break;
      }
    }
  }
  if (!reached) return holes;
  for (std::size_t st = *reached;; st = static_cast<std::size_t>(parent[st])) {
    holes.push_back(box.cell_at(st % size));
    if (st == start) break;
  }
  std::reverse(holes.begin(), holes.end());
  return holes;
}

// Step by step, for walks too long for the exact search: the module's shortest path over crossable cells, and
// before each of its steps the hole brought round to the cell ahead of it (a breadth-first search over the
// hole's positions, the module's cell left alone). The hole's cells; empty when a search fails.
template <typename CanCross, typename LegalStep>
std::vector<Cell> stepwise_hole_walk(Cell s, Cell e, bool own_colour, const CanCross& can_cross,
                                     const LegalStep& legal_step) {
  std::vector<Cell> holes;
  const auto path_over = [&](Cell from, Cell to, Cell barred, bool hole_moves) {
    std::unordered_map<Cell, Cell, graph::CellHash> parent{{from, from}};
    std::vector<Cell> queue{from};
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const Cell c = queue[head];
      if (c == to) break;
      for (const Cell d : kUnit) {
        const Cell n = c + d;
        if (!can_cross(n) || n == barred || parent.count(n) || (hole_moves && !legal_step(n, c))) continue;
        parent.emplace(n, c);
        queue.push_back(n);
      }
    }
    std::vector<Cell> path;
    if (!parent.count(to)) return path;
    for (Cell c = to; c != from; c = parent.at(c)) path.push_back(c);
    std::reverse(path.begin(), path.end());  // without `from`
    return path;
  };
  const std::vector<Cell> route = path_over(s, e, s, false);
  if (route.empty()) return {};
  Cell token = s, hole = e;
  holes.push_back(e);
  for (const Cell ahead : route) {
    if (hole != ahead) {
      const std::vector<Cell> round = path_over(hole, ahead, token, true);
      if (round.empty()) return {};
      holes.insert(holes.end(), round.begin(), round.end());
      hole = ahead;
    }
    if (!legal_step(token, hole)) return {};
    holes.push_back(token);
    std::swap(token, hole);
  }
  if (own_colour && hole != s) {
    const std::vector<Cell> back = path_over(hole, s, token, true);
    if (back.empty()) return {};
    holes.insert(holes.end(), back.begin(), back.end());
  }
  return holes;
}

}  // namespace

// The misplaced modules of the colour the empty target cell k wants, nearest first, walked into it (walk_token).
bool Repair::walk_token_into(std::size_t k, int reach, bool own_colour) {
  const Cell e = cells_[k];
  std::vector<std::pair<int, std::size_t>> misplaced;
  for (std::size_t j = 0; j < cells_.size(); ++j) {
    if (j == k || r_.at(cells_[j]) < 0 || wanted_[j] == wanted_[k] || colour_at(j) != wanted_[k]) continue;
    const int d = manhattan(cells_[j], e);
    if (d <= reach) misplaced.emplace_back(d, j);
  }
  std::sort(misplaced.begin(), misplaced.end());
  if (misplaced.size() > kCandidates) misplaced.resize(kCandidates);
  for (const auto& [d, j] : misplaced) {
    if (walk_token(k, j, own_colour)) return true;
  }
  return false;
}

// The module on target cell j walks into the empty target cell k as in a sliding puzzle: a breadth-first search
// over (module, hole) positions in a small box around both, where the hole moves when a neighbour steps into it
// (a legal single move with everything else in place, and the mover's neighbours joined around it within its
// 3x3x3 block, so the rest stays connected) and may cross only j, k and cells that want and hold the colour j
// wants, so every module it displaces ends on a cell of its own colour. With own_colour, the cells crossed want
// and hold the walking module's own colour instead, and the hole ends on j (which the caller fills with the colour
// j wants). The shortest walk is played through the token model (each step checked again there); all or nothing.
bool Repair::walk_token(std::size_t k, std::size_t j, bool own_colour) {
  const Cell e = cells_[k], s = cells_[j];
  const std::int32_t crossing = own_colour ? colour_at(j) : wanted_[j];
  const TokenBox box(e, s);
  const std::size_t size = box.size;
  std::vector<char> crossable(size, 0);
  for (std::size_t i = 0; i < size; ++i) {
    const Cell c = box.cell_at(i);
    const auto t = index_of_.find(c);
    if (c == e || c == s) {
      crossable[i] = 1;
    } else if (t != index_of_.end() && r_.at(c) >= 0 && wanted_[t->second] == crossing &&
               colour_at(t->second) == crossing) {
      crossable[i] = 1;
    }
  }
  const auto can_cross = [&](Cell c) { return box.inside(c) && crossable[box.index(c)] != 0; };
  // Every crossable cell but the hole is occupied (e starts as the hole); the rest of the grid as it is.
  const auto legal_step = [&](Cell from, Cell hole) {
    const auto occupied = [&](Cell c) { return c != from && c != hole && (c == e || r_.at(c) >= 0); };
    bool reaches = false;
    for_each_move(from, occupied, [&](Cell to, MoveKind) { reaches = reaches || to == hole; });
    return reaches && neighbours_joined_locally(from, occupied);
  };
  // The hole's cells, one per step (holes[i]: where it is after step i; step i moves the module on holes[i]
  // into holes[i - 1]).
  const std::vector<Cell> holes = size * size <= kWalkStates
                                      ? exact_hole_walk(box, s, e, own_colour, can_cross, legal_step)
                                      : stepwise_hole_walk(s, e, own_colour, can_cross, legal_step);
  if (holes.empty()) return false;
  const Reshaper::Snapshot before = r_.snapshot();
  for (std::size_t i = 1; i < holes.size(); ++i) {
    if (!r_.route_to(static_cast<std::size_t>(r_.at(holes[i])), holes[i - 1])) {
      r_.restore(before);
      return false;
    }
  }
  return true;
}

// Target cell k holds a module of the wrong colour: k is emptied, colours kept (open_hole_at), a misplaced module
// of the colour k wants walks in (walk_token), and the hole that walk leaves, which wants the colour of the
// module parked by the opening, is filled (fill_hole), with the right colour. A transposition's work for a few
// cells' walks when the two are near each other inside the shape. All or nothing.
bool Repair::walk_into_opened(std::size_t k) {
  const Reshaper::Snapshot before = r_.snapshot();
  // The holes' fills below are part of this way (the caller counts it), not ways of their own.
  const std::array<std::size_t, kWays> count_before = way_count_, moves_before = way_moves_;
  const auto undo = [&] {
    r_.restore(before);
    way_count_ = count_before;
    way_moves_ = moves_before;
    return false;
  };
  if (!open_hole_at(k) || !(walk_token_into(k, kOpenedReach, false) || walk_token_into(k, kOpenedReach, true))) {
    return undo();
  }
  for (std::size_t h = 0; h < cells_.size(); ++h) {
    if (r_.at(cells_[h]) >= 0) continue;
    if (!fill_hole(h) || colour_at(h) != wanted_[h]) return undo();
  }
  way_count_ = count_before;
  way_moves_ = moves_before;
  return true;
}

// Empties target cell k, every colour kept: along a path of cells that hold and want the colour of k's module,
// from k to one whose module can leave for a free cell off the targets, that module leaves, and each of the
// others steps one cell along the path, k's module last. Paths nearest first, kCandidates of them.
bool Repair::open_hole_at(std::size_t k) {
  const Cell t = cells_[k];
  const std::int32_t colour = colour_at(k);
  std::unordered_map<Cell, Cell, graph::CellHash> parent{{t, t}};
  std::vector<Cell> queue{t};
  std::size_t tried = 0;
  const auto open_beside = [&](Cell c) {
    return std::any_of(kUnit.begin(), kUnit.end(),
                       [&](Cell d) { return r_.in_box(c + d) && r_.at(c + d) < 0 && !is_target(c + d); });
  };
  for (std::size_t head = 0; head < queue.size() && tried < kCandidates; ++head) {
    const Cell n = queue[head];
    if (open_beside(n) && manhattan(n, t) <= static_cast<int>(kKeptShiftLength)) {
      ++tried;
      const Reshaper::Snapshot before = r_.snapshot();
      const auto leaver = static_cast<std::size_t>(r_.at(n));
      bool done = r_.rest_connected_without(leaver) &&
                  r_.route(leaver, [&](Cell c) { return !is_target(c) && manhattan(c, n) > 1; });
      for (Cell c = n; done && c != t; c = parent.at(c)) {
        done = r_.route_to(static_cast<std::size_t>(r_.at(parent.at(c))), c);
      }
      if (done) return true;
      r_.restore(before);
    }
    for (const Cell d : kUnit) {
      const Cell m = n + d;
      if (!is_target(m) || r_.at(m) < 0 || parent.count(m)) continue;
      const std::size_t i = index_of_.at(m);
      if (wanted_[i] != colour || colour_at(i) != colour) continue;
      parent.emplace(m, n);
      queue.push_back(m);
    }
  }
  return false;
}

// A transposition of j and k where the module on one of them holds the shape together: bridges of modules
// borrowed from elsewhere join its parts around it first, and go back to their cells afterwards.
bool Repair::bridged_exchange(std::size_t j, std::size_t k) {
  const Reshaper::Snapshot before = r_.snapshot();
  std::vector<std::pair<std::size_t, Cell>> borrowed;  // module, its own cell
  const std::vector<Cell> ends{cells_[j], cells_[k]};
  for (const Cell end : ends) {
    const auto m = static_cast<std::size_t>(r_.at(end));
    for (std::size_t b = 0; b < kBridges && !r_.rest_connected_without(m); ++b) {
      if (!bridge_around(m, ends, borrowed)) {
        r_.restore(before);
        return false;
      }
    }
    if (!r_.rest_connected_without(m)) {
      r_.restore(before);
      return false;
    }
  }
  if (borrowed.empty() || !transpose(j, k)) {
    r_.restore(before);
    return false;
  }
  for (auto it = borrowed.rbegin(); it != borrowed.rend(); ++it) {
    if (!r_.route_to(it->first, it->second)) {
      r_.restore(before);
      return false;
    }
  }
  ++transpositions_;
  return true;
}

// One bridge: the shortest path of free cells (at most kBridgeLength) from beside one of m's neighbours to beside
// a neighbour in another part of the shape without m, filled cell by cell, each by the nearest module that can
// leave its cell (not one of `avoid`'s, not one already borrowed). Appends the modules used to `borrowed`.
bool Repair::bridge_around(std::size_t m, const std::vector<Cell>& avoid,
                           std::vector<std::pair<std::size_t, Cell>>& borrowed) {
  const Cell c = r_.where(m);
  std::vector<std::size_t> around;
  for (const Cell d : kUnit) {
    if (r_.at(c + d) >= 0) around.push_back(static_cast<std::size_t>(r_.at(c + d)));
  }
  if (around.size() < 2) return false;
  const std::vector<char> side = r_.reached_without(m, around.front());
  const auto free_cell = [&](Cell p) { return r_.in_box(p) && r_.at(p) < 0 && p != c; };
  std::unordered_map<Cell, Cell, graph::CellHash> parent;
  std::vector<std::pair<Cell, std::size_t>> queue;  // cell, depth
  for (const std::size_t a : around) {
    if (!side[a]) continue;
    for (const Cell d : kUnit) {
      const Cell p = r_.where(a) + d;
      if (free_cell(p) && parent.emplace(p, p).second) queue.emplace_back(p, 1);
    }
  }
  const auto on_far_side = [&](Cell p) {
    for (const std::size_t b : around) {
      if (!side[b] && manhattan(r_.where(b), p) == 1) return true;
    }
    return false;
  };
  std::optional<Cell> end;
  for (std::size_t head = 0; head < queue.size() && !end; ++head) {
    const auto [p, depth] = queue[head];
    if (on_far_side(p)) {
      end = p;
      break;
    }
    if (depth >= kBridgeLength) continue;
    for (const Cell d : kUnit) {
      const Cell q = p + d;
      if (free_cell(q) && parent.emplace(q, p).second) queue.emplace_back(q, depth + 1);
    }
  }
  if (!end) return false;
  std::vector<Cell> path{*end};
  while (parent.at(path.back()) != path.back()) path.push_back(parent.at(path.back()));
  std::reverse(path.begin(), path.end());  // from the near side
  for (const Cell p : path) {
    std::vector<std::pair<int, std::size_t>> helpers;
    for (std::size_t h = 0; h < r_.size(); ++h) {
      const Cell at = r_.where(h);
      if (h == m || listed(avoid, at) || listed(path, at) ||
          std::any_of(borrowed.begin(), borrowed.end(), [h](const auto& b) { return b.first == h; })) {
        continue;
      }
      helpers.emplace_back(manhattan(at, p), h);
    }
    const std::size_t tried = std::min(kCandidates, helpers.size());
    std::partial_sort(helpers.begin(), helpers.begin() + static_cast<std::ptrdiff_t>(tried), helpers.end());
    bool placed = false;
    for (std::size_t i = 0; i < tried && !placed; ++i) {
      const std::size_t h = helpers[i].second;
      const Cell home = r_.where(h);
      if (r_.route_to(h, p)) {
        borrowed.emplace_back(h, home);
        placed = true;
      }
    }
    if (!placed) return false;
  }
  return true;
}

}  // namespace mrs::planning::detail
