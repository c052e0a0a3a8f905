// SPDX-License-Identifier: BSD-3-Clause
// The ranked legal moves of a state (ompl_problem.hpp).
#include "ompl_problem.hpp"

#include <deque>
#include <unordered_map>

namespace mrs::planning::detail {
namespace {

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

}  // namespace

RankedMoves rank_moves(const Problem& pb, const std::vector<Cell>& cells, const mrs::Deadline& deadline) {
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
    if (deadline.expired()) return {};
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

}  // namespace mrs::planning::detail
