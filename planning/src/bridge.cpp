// SPDX-License-Identifier: BSD-3-Clause
#include "bridge.hpp"

#include <algorithm>
#include <cstdlib>
#include <optional>
#include <unordered_map>
#include <unordered_set>

#include "lattice.hpp"
#include "reshaper.hpp"

namespace mrs::planning::detail {
namespace {

// Each cell of the chain tries this many movers (farthest from the goal first) before the bridge gives up, and
// each route this many search nodes.
constexpr std::size_t kMoversPerCell = 8;
constexpr std::size_t kRouteNodes = 200'000;

// A shortest chain of empty cells (breadth-first over face neighbours inside the box), its first cell beside
// the start and its last beside an empty goal cell; that goal cell is `reached`. Empty when an empty goal cell
// already touches the start, or none is reachable.
std::vector<Cell> chain_towards(const std::vector<Cell>& start,
                                const std::unordered_set<Cell, graph::CellHash>& occupied,
                                const std::unordered_set<Cell, graph::CellHash>& empty_goal, Cell low, Cell high,
                                Cell& reached) {
  const auto inside = [&](Cell c) {
    return c.x >= low.x && c.y >= low.y && c.z >= low.z && c.x <= high.x && c.y <= high.y && c.z <= high.z;
  };
  const auto goal_beside = [&](Cell c) -> std::optional<Cell> {
    for (const Cell d : kUnit) {
      if (empty_goal.count(c + d) != 0) return c + d;
    }
    return std::nullopt;
  };
  for (const Cell c : start) {
    if (goal_beside(c)) return {};
  }
  std::unordered_map<Cell, Cell, graph::CellHash> parent;
  std::vector<Cell> queue;
  for (const Cell c : start) {
    for (const Cell d : kUnit) {
      const Cell e = c + d;
      if (!inside(e) || occupied.count(e) != 0 || parent.count(e) != 0) continue;
      parent.emplace(e, e);
      queue.push_back(e);
    }
  }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const Cell here = queue[head];
    if (const std::optional<Cell> g = goal_beside(here)) {
      reached = *g;
      std::vector<Cell> chain{here};
      for (Cell c = here; parent.at(c) != c; c = parent.at(c)) chain.push_back(parent.at(c));
      std::reverse(chain.begin(), chain.end());
      return chain;
    }
    for (const Cell d : kUnit) {
      const Cell e = here + d;
      if (!inside(e) || occupied.count(e) != 0 || empty_goal.count(e) != 0 || parent.count(e) != 0) continue;
      parent.emplace(e, here);
      queue.push_back(e);
    }
  }
  return {};
}

}  // namespace

std::optional<std::vector<CellMove>> bridge_towards(const std::vector<Cell>& start, const std::vector<Cell>& goal) {
  if (start.size() < 3 || goal.empty()) return std::nullopt;
  const std::unordered_set<Cell, graph::CellHash> occupied(start.begin(), start.end());
  std::unordered_set<Cell, graph::CellHash> goal_cells(goal.begin(), goal.end());
  std::unordered_set<Cell, graph::CellHash> empty_goal;
  for (const Cell c : goal) {
    if (occupied.count(c) == 0) empty_goal.insert(c);
  }
  if (empty_goal.empty()) return std::nullopt;
  Cell low = start.front();
  Cell high = low;
  widen(low, high, start);
  widen(low, high, goal);
  const Cell margin{2, 2, 2};
  low = low - margin;
  high = high + margin;
  Cell reached{};
  const std::vector<Cell> chain = chain_towards(start, occupied, empty_goal, low, high, reached);
  if (chain.empty() || 2 * chain.size() > start.size()) return std::nullopt;

  Reshaper r(start, low, high);
  std::vector<char> on_bridge(start.size(), 0);
  for (const Cell target : chain) {
    const std::vector<char> cut = r.articulation();
    std::vector<std::size_t> movers;
    for (std::size_t m = 0; m < r.size(); ++m) {
      if (!cut[m] && !on_bridge[m] && goal_cells.count(r.where(m)) == 0) movers.push_back(m);
    }
    std::sort(movers.begin(), movers.end(), [&](std::size_t a, std::size_t b) {
      const int da = manhattan(r.where(a), reached);
      const int db = manhattan(r.where(b), reached);
      return da != db ? da > db : a < b;
    });
    if (movers.size() > kMoversPerCell) movers.resize(kMoversPerCell);
    bool placed = false;
    for (const std::size_t m : movers) {
      if (r.route(
              m, [target](Cell c) { return c == target; }, kRouteNodes)) {
        on_bridge[m] = 1;
        placed = true;
        break;
      }
    }
    if (!placed) return std::nullopt;
  }
  return r.moves();
}

}  // namespace mrs::planning::detail
