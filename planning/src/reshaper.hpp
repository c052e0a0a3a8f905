// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The token model of the complete fallback and its repairs (complete.cpp, repair.cpp): the modules of one
// configuration on a dense grid, each moved alone over the fixed others along a legal route (breadth-first
// search over sliding-cube moves, the rest connected without the mover), every move recorded.

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <vector>

#include "lattice.hpp"
#include "search.hpp"

namespace mrs::planning::detail {

// The modules (tokens) of one configuration on a dense grid, moved one at a time along legal routes.
// The modules reached from module `from` over face contacts, module m removed (seen[m] stays 0): `grid` holds
// each module's index on its cell pos[i] (negative where empty). Shared by the Reshaper and the compaction.
inline std::vector<char> modules_reached_without(const std::vector<Cell>& pos, const Grid& grid, std::size_t m,
                                                 std::size_t from) {
  std::vector<std::size_t> stack{from};
  std::vector<char> seen(pos.size(), 0);
  seen[from] = 1;
  while (!stack.empty()) {
    const std::size_t v = stack.back();
    stack.pop_back();
    for (const Cell d : kUnit) {
      const std::int32_t w = grid.at(pos[v] + d);
      if (w < 0 || static_cast<std::size_t>(w) == m || seen[static_cast<std::size_t>(w)]) continue;
      seen[static_cast<std::size_t>(w)] = 1;
      stack.push_back(static_cast<std::size_t>(w));
    }
  }
  return seen;
}

// The shortest route of one module from `from`, the others fixed (`occupied` false on `from` itself), to the
// first cell accept() takes, breadth-first over legal moves into cells allowed() admits: its moves in order, or
// none when no such cell is reached before node_limit cells are. `scratch` (empty on entry) is left empty.
// Shared by the Reshaper and the compaction.
template <class Occupied, class Allowed, class Accept>
std::optional<std::vector<CellMove>> shortest_route(Cell from, const Occupied& occupied, ScratchGrid& scratch,
                                                    const Allowed& allowed, const Accept& accept,
                                                    std::size_t node_limit = std::numeric_limits<std::size_t>::max()) {
  constexpr std::int32_t kRoot = -1;
  struct Node {
    Cell cell;
    std::int32_t parent;
    MoveKind kind;
  };
  std::vector<Node> nodes{{from, kRoot, MoveKind::slide}};
  scratch.clear();
  scratch.set(from, 0);
  std::optional<std::size_t> found;
  for (std::size_t head = 0; head < nodes.size() && !found && nodes.size() < node_limit; ++head) {
    const Cell here = nodes[head].cell;
    for_each_move(here, occupied, [&](Cell to, MoveKind kind) {
      if (found || !allowed(to) || scratch.at(to) >= 0) return;
      scratch.set(to, static_cast<std::int32_t>(nodes.size()));
      nodes.push_back({to, static_cast<std::int32_t>(head), kind});
      if (accept(to)) found = nodes.size() - 1;
    });
  }
  scratch.clear();
  if (!found) return std::nullopt;
  std::vector<CellMove> path;
  for (std::int32_t k = static_cast<std::int32_t>(*found); nodes[static_cast<std::size_t>(k)].parent != kRoot;
       k = nodes[static_cast<std::size_t>(k)].parent) {
    const Node& n = nodes[static_cast<std::size_t>(k)];
    path.push_back({nodes[static_cast<std::size_t>(n.parent)].cell, n.cell, n.kind});
  }
  std::reverse(path.begin(), path.end());
  return path;
}

class Reshaper {
  static constexpr std::int32_t kNone = -1;

 public:
  Reshaper(const std::vector<Cell>& cells, Cell low, Cell high)
      : pos_(cells), grid_(low, high), scratch_(low, high), flood_(low, high), low_(low), high_(high) {
    for (std::size_t i = 0; i < pos_.size(); ++i) grid_.set(pos_[i], static_cast<std::int32_t>(i));
  }

  [[nodiscard]] const std::vector<CellMove>& moves() const { return moves_; }

  // A state to come back to: the moves made after it are dropped (a branch of the plan abandoned), so a failed
  // attempt costs no moves and needs no way back.
  struct Snapshot {
    std::vector<Cell> pos;
    std::size_t moves = 0;
    std::uint64_t version = 0;
  };
  [[nodiscard]] Snapshot snapshot() const { return {pos_, moves_.size(), version_}; }
  // Names the current state: every route gives a new number, a restore the snapshot's (so callers may cache
  // what they derive from the state).
  [[nodiscard]] std::uint64_t version() const { return version_; }
  void restore(const Snapshot& s) {
    version_ = s.version;
    for (const Cell c : pos_) grid_.set(c, kNone);
    pos_ = s.pos;
    for (std::size_t i = 0; i < pos_.size(); ++i) grid_.set(pos_[i], static_cast<std::int32_t>(i));
    moves_.resize(s.moves);
  }
  [[nodiscard]] std::int32_t at(Cell c) const { return grid_.at(c); }
  [[nodiscard]] Cell where(std::size_t m) const { return pos_[m]; }
  [[nodiscard]] std::size_t size() const { return pos_.size(); }
  [[nodiscard]] Cell low() const { return low_; }
  // The cell's index in the box (x fastest), -1 outside it; the box has volume() cells.
  [[nodiscard]] std::int64_t index(Cell c) const { return grid_.index(c); }
  [[nodiscard]] std::size_t volume() const {
    return static_cast<std::size_t>(high_.x - low_.x + 1) * static_cast<std::size_t>(high_.y - low_.y + 1) *
           static_cast<std::size_t>(high_.z - low_.z + 1);
  }
  [[nodiscard]] bool in_box(Cell c) const {
    return c.x >= low_.x && c.y >= low_.y && c.z >= low_.z && c.x <= high_.x && c.y <= high_.y && c.z <= high_.z;
  }

  [[nodiscard]] std::vector<char> articulation() const {
    return articulation_points(
        pos_.size(), [&](std::size_t v, std::size_t k) -> std::int64_t { return grid_.at(pos_[v] + kUnit[k]); });
  }

  // True when the modules other than m are face-connected (so m may travel alone). The configuration is connected
  // (every route keeps it so), so m's neighbours joined within its 3x3x3 block settle it without the search over
  // all modules (a fifth of the labelled 4000-module plan's time, in the endgame's walks, before this test).
  [[nodiscard]] bool rest_connected_without(std::size_t m) const {
    if (pos_.size() <= 2) return true;
    const Cell a = pos_[m];
    if (neighbours_joined_locally(a, [&](Cell c) { return c != a && grid_.occupied(c); })) return true;
    const std::vector<char> seen = reached_without(m, m == 0 ? 1 : 0);
    return static_cast<std::size_t>(std::count(seen.begin(), seen.end(), char{1})) + 1 == pos_.size();
  }

  // The modules reached from module `from` over face contacts, module m removed (seen[m] stays 0).
  [[nodiscard]] std::vector<char> reached_without(std::size_t m, std::size_t from) const {
    return modules_reached_without(pos_, grid_, m, from);
  }

  // Moves module m alone, the others fixed, to the nearest cell (in moves) for which accept(cell) holds; `better`
  // may rank the accepted cells found at the same depth (smaller first). Precondition: the others are connected
  // without m. Returns false (nothing moved) when no accepted cell is reachable within the box.
  template <class Accept>
  bool route(std::size_t m, const Accept& accept, std::size_t node_limit = std::numeric_limits<std::size_t>::max()) {
    const Cell from = pos_[m];
    const auto occupied = [&](Cell c) { return c != from && grid_.occupied(c); };
    const auto allowed = [&](Cell c) { return in_box(c); };
    const std::optional<std::vector<CellMove>> found =
        shortest_route(from, occupied, scratch_, allowed, accept, node_limit);
    if (!found) return false;
    const std::vector<CellMove>& path = *found;
    grid_.set(from, kNone);
    grid_.set(path.back().to, static_cast<std::int32_t>(m));
    pos_[m] = path.back().to;
    version_ = next_version_++;
    moves_.insert(moves_.end(), path.begin(), path.end());
    return true;
  }

  // Marks every empty cell from which a module could move, over legal moves with all modules in place, into a
  // cell for which seed(c) holds (moves are reversible, so a flood from the seeds over legal moves finds them).
  // A cheap filter of the movers worth a search: a mover's own absence can open a way only within a few cells of
  // it, which the caller covers by a second, unfiltered pass.
  template <class Seed>
  void flood_from(const std::vector<Cell>& seeds, const Seed& seed) {
    flood_.clear();
    std::vector<Cell> queue;
    for (const Cell c : seeds) {
      if (!grid_.occupied(c) && seed(c) && flood_.at(c) < 0) {
        flood_.set(c, 1);
        queue.push_back(c);
      }
    }
    const auto occupied = [&](Cell c) { return grid_.occupied(c); };
    for (std::size_t head = 0; head < queue.size(); ++head) {
      for_each_move(queue[head], occupied, [&](Cell to, MoveKind) {
        if (!in_box(to) || flood_.at(to) >= 0) return;
        flood_.set(to, 1);
        queue.push_back(to);
      });
    }
  }
  // True when module m has a legal first move (m itself absent) onto a flooded cell, or stands on one.
  [[nodiscard]] bool touches_flood(std::size_t m) const {
    const Cell a = pos_[m];
    const auto occupied = [&](Cell c) { return c != a && grid_.occupied(c); };
    bool hit = false;
    for_each_move(a, occupied, [&](Cell to, MoveKind) { hit = hit || flood_.at(to) >= 0; });
    return hit;
  }

  bool route_to(std::size_t m, Cell target) {
    if (grid_.occupied(target) || !rest_connected_without(m)) return false;
    return route(m, [target](Cell c) { return c == target; });
  }

 private:
  std::vector<Cell> pos_;
  Grid grid_;
  ScratchGrid scratch_;
  ScratchGrid flood_;
  Cell low_, high_;
  std::vector<CellMove> moves_;
  std::uint64_t version_ = 0;
  std::uint64_t next_version_ = 1;
};

// Widens the box [low, high] to hold `cells`.
inline void widen(Cell& low, Cell& high, const std::vector<Cell>& cells) {
  for (const Cell c : cells) {
    low = {std::min(low.x, c.x), std::min(low.y, c.y), std::min(low.z, c.z)};
    high = {std::max(high.x, c.x), std::max(high.y, c.y), std::max(high.z, c.z)};
  }
}

}  // namespace mrs::planning::detail
