// A* over unlabelled configurations (modules are identical for the planner: a state is the sorted list of
// occupied cells). Successors: every legal move of every module that is not an articulation point.
#include <algorithm>
#include <cstdint>
#include <deque>
#include <queue>
#include <unordered_map>

#include "hungarian.hpp"
#include "lattice.hpp"
#include "search.hpp"

namespace mrs::planning::detail {
namespace {

using State = std::vector<Cell>;

struct StateHash {
  std::size_t operator()(const State& s) const noexcept {
    std::size_t h = 0x2545F4914F6CDD1DULL;
    for (const Cell c : s) h = (h ^ graph::CellHash{}(c)) * 0x100000001B3ULL;
    return h;
  }
};

bool contains(const State& s, Cell c) { return std::binary_search(s.begin(), s.end(), c); }

// Whether the cells other than s[skip] are face-connected.
bool connected_without(const State& s, std::size_t skip) {
  if (s.size() <= 2) return true;
  const std::size_t seed = skip == 0 ? 1 : 0;
  std::vector<char> seen(s.size(), 0);
  seen[seed] = 1;
  std::deque<std::size_t> queue{seed};
  std::size_t count = 1;
  while (!queue.empty()) {
    const std::size_t i = queue.front();
    queue.pop_front();
    for (const Cell d : kUnit) {
      const Cell next = s[i] + d;
      const auto it = std::lower_bound(s.begin(), s.end(), next);
      if (it == s.end() || *it != next) continue;
      const auto j = static_cast<std::size_t>(it - s.begin());
      if (j == skip || seen[j]) continue;
      seen[j] = 1;
      ++count;
      queue.push_back(j);
    }
  }
  return count == s.size() - 1;
}

}  // namespace

std::size_t assignment_bound(const std::vector<Cell>& cells, const std::vector<Cell>& goal) {
  std::vector<Cell> rows;
  std::vector<Cell> cols;
  for (const Cell c : cells) {
    if (std::find(goal.begin(), goal.end(), c) == goal.end()) rows.push_back(c);
  }
  for (const Cell c : goal) {
    if (std::find(cells.begin(), cells.end(), c) == cells.end()) cols.push_back(c);
  }
  const auto cost = [&](std::size_t r, std::size_t c) -> std::int64_t { return move_distance(rows[r], cols[c]); };
  const std::vector<std::size_t> match = hungarian(rows.size(), cost);
  std::size_t total = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) total += static_cast<std::size_t>(cost(r, match[r]));
  return total;
}

SearchOutcome astar_search(const std::vector<Cell>& start, const std::vector<Cell>& goal, double weight,
                           std::uint64_t node_limit, const StopFn& stop) {
  SearchOutcome out;
  State s0 = start;
  State target = goal;
  std::sort(s0.begin(), s0.end());
  std::sort(target.begin(), target.end());
  struct Node {
    State state;
    std::uint32_t g;
    std::int64_t parent;
    CellMove move;
  };
  std::vector<Node> nodes;
  std::unordered_map<State, std::size_t, StateHash> index;
  struct Entry {
    double f;
    std::uint32_t g;
    std::size_t node;
    bool operator<(const Entry& o) const { return f != o.f ? f > o.f : g < o.g; }  // min f, then max g
  };
  std::priority_queue<Entry> open;
  std::vector<char> closed;
  nodes.push_back({s0, 0, -1, {}});
  closed.push_back(0);
  index.emplace(s0, 0);
  open.push({weight * static_cast<double>(assignment_bound(s0, target)), 0, 0});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (closed[e.node] || e.g != nodes[e.node].g) continue;
    closed[e.node] = 1;
    if (nodes[e.node].state == target) {
      std::vector<CellMove> moves;
      for (std::int64_t i = static_cast<std::int64_t>(e.node); nodes[static_cast<std::size_t>(i)].parent >= 0;
           i = nodes[static_cast<std::size_t>(i)].parent) {
        moves.push_back(nodes[static_cast<std::size_t>(i)].move);
      }
      std::reverse(moves.begin(), moves.end());
      out.moves = std::move(moves);
      return out;
    }
    if (++out.expanded > node_limit) {
      out.note = "astar: node limit of " + std::to_string(node_limit) + " expanded states reached";
      return out;
    }
    if (stop && (out.expanded & 255U) == 0 && stop()) {
      out.note = "astar: time limit reached after " + std::to_string(out.expanded) + " expanded states";
      return out;
    }
    const State state = nodes[e.node].state;  // copied: nodes grows below
    const std::uint32_t g = nodes[e.node].g + 1;
    for (std::size_t i = 0; i < state.size(); ++i) {
      if (!connected_without(state, i)) continue;
      const Cell from = state[i];
      const auto occ = [&](Cell c) { return c != from && contains(state, c); };
      for_each_move(from, occ, [&](Cell to, MoveKind kind) {
        State next = state;
        next[i] = to;
        std::sort(next.begin(), next.end());
        const auto it = index.find(next);
        if (it != index.end()) {
          Node& old = nodes[it->second];
          if (old.g <= g || closed[it->second]) return;
          old.g = g;
          old.parent = static_cast<std::int64_t>(e.node);
          old.move = {from, to, kind};
          open.push({g + weight * static_cast<double>(assignment_bound(next, target)), g, it->second});
          return;
        }
        const double f = g + weight * static_cast<double>(assignment_bound(next, target));
        nodes.push_back({next, g, static_cast<std::int64_t>(e.node), {from, to, kind}});
        closed.push_back(0);
        index.emplace(std::move(next), nodes.size() - 1);
        open.push({f, g, nodes.size() - 1});
      });
    }
  }
  out.note = "astar: the goal is unreachable from the start";
  return out;
}

}  // namespace mrs::planning::detail
