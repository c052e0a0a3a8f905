// SPDX-License-Identifier: BSD-3-Clause
// A* over unlabelled configurations (modules are identical for the planner: a state is the sorted list of
// occupied cells). Successors: every legal move of every module that is not an articulation point.
#include <algorithm>
#include <cstdint>
#include <deque>
#include <queue>
#include <unordered_map>

#include "hungarian.hpp"
#include "lattice.hpp"
#include "planner_runs.hpp"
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

std::optional<std::size_t> assignment_bound_until(const std::vector<Cell>& cells, const std::vector<Cell>& goal,
                                                  const StopFn& stop) {
  // The cells off the goal and the goal cells left empty, each in its given order (membership by binary search in
  // sorted copies: the same rows and columns, so the same matching, as a linear search each, which was quadratic).
  std::vector<Cell> sorted_goal = goal;
  std::sort(sorted_goal.begin(), sorted_goal.end());
  std::vector<Cell> sorted_cells = cells;
  std::sort(sorted_cells.begin(), sorted_cells.end());
  std::vector<Cell> rows;
  std::vector<Cell> cols;
  for (const Cell c : cells) {
    if (!std::binary_search(sorted_goal.begin(), sorted_goal.end(), c)) rows.push_back(c);
  }
  for (const Cell c : goal) {
    if (!std::binary_search(sorted_cells.begin(), sorted_cells.end(), c)) cols.push_back(c);
  }
  const auto cost = [&](std::size_t r, std::size_t c) -> std::int64_t { return move_distance(rows[r], cols[c]); };
  const std::optional<std::vector<std::size_t>> match =
      hungarian_until(rows.size(), cost, [&] { return stop && stop(); });
  if (!match) return std::nullopt;
  std::size_t total = 0;
  for (std::size_t r = 0; r < rows.size(); ++r) total += static_cast<std::size_t>(cost(r, (*match)[r]));
  return total;
}

std::size_t assignment_bound(const std::vector<Cell>& cells, const std::vector<Cell>& goal) {
  return *assignment_bound_until(cells, goal, {});
}

/// The memory A*'s stored states may take.
constexpr std::size_t kAstarMemoryBytes = std::size_t{192} << 20;

namespace {

// A state lists the cells colour block by colour block, each block sorted (modules of one colour are
// interchangeable, modules of different colours are not).
struct Blocks {
  std::size_t n = 0;
  std::vector<std::size_t> offset;    // block k holds the positions offset[k] .. offset[k + 1] - 1
  std::vector<std::size_t> block_of;  // the block of each position

  // The cells laid out by colour (blocks not yet sorted).
  [[nodiscard]] State layout(const std::vector<Cell>& cells, const std::vector<std::int32_t>& colour) const {
    State st(n);
    std::vector<std::size_t> fill(offset.begin(), offset.end() - 1);
    for (std::size_t i = 0; i < n; ++i) st[fill[static_cast<std::size_t>(colour[i])]++] = cells[i];
    return st;
  }
  void normalise_block(State& st, std::size_t k) const {
    std::sort(st.begin() + static_cast<std::ptrdiff_t>(offset[k]),
              st.begin() + static_cast<std::ptrdiff_t>(offset[k + 1]));
  }
};

Blocks blocks_of(const std::vector<std::int32_t>& sc) {
  Blocks b;
  b.n = sc.size();
  std::int32_t kinds = 0;
  for (const std::int32_t c : sc) kinds = std::max(kinds, c + 1);
  b.offset.assign(static_cast<std::size_t>(kinds) + 1, 0);
  for (const std::int32_t c : sc) ++b.offset[static_cast<std::size_t>(c) + 1];
  for (std::size_t k = 1; k < b.offset.size(); ++k) b.offset[k] += b.offset[k - 1];
  b.block_of.resize(b.n);
  for (std::size_t k = 0; k + 1 < b.offset.size(); ++k)
    for (std::size_t i = b.offset[k]; i < b.offset[k + 1]; ++i) b.block_of[i] = k;
  return b;
}

struct Node {
  State state;
  std::uint32_t g;
  std::int64_t parent;
  CellMove move;
};

struct Entry {
  double f;
  std::uint32_t g;
  std::size_t node;
  bool operator<(const Entry& o) const { return f != o.f ? f > o.f : g < o.g; }  // min f, then max g
};

// The moves from the start to `node`, along the parents.
std::vector<CellMove> path_to(const std::vector<Node>& nodes, std::size_t node) {
  std::vector<CellMove> moves;
  for (std::int64_t i = static_cast<std::int64_t>(node); nodes[static_cast<std::size_t>(i)].parent >= 0;
       i = nodes[static_cast<std::size_t>(i)].parent) {
    moves.push_back(nodes[static_cast<std::size_t>(i)].move);
  }
  std::reverse(moves.begin(), moves.end());
  return moves;
}

}  // namespace

SearchOutcome astar_search(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                           double weight, std::uint64_t node_limit, const StopFn& stop) {
  SearchOutcome out;
  const std::size_t n = start.size();
  // A state lists the cells colour block by colour block, each block sorted (modules of one colour are
  // interchangeable, modules of different colours are not).
  const std::vector<std::int32_t> sc = colours.start.empty() ? std::vector<std::int32_t>(n, 0) : colours.start;
  const std::vector<std::int32_t> gc = colours.goal.empty() ? std::vector<std::int32_t>(n, 0) : colours.goal;
  const Blocks blocks = blocks_of(sc);
  const std::vector<std::size_t>& offset = blocks.offset;
  State s0 = blocks.layout(start, sc);
  State target = blocks.layout(goal, gc);
  for (std::size_t k = 0; k + 1 < offset.size(); ++k) {
    blocks.normalise_block(s0, k);
    blocks.normalise_block(target, k);
  }
  // The labelled bound of a state; a Hungarian matching per colour, each polling `stop` per row (at 4000 modules
  // one takes about a second). Once stopped, `stopped` is set and the search ends at its next check.
  bool stopped = false;
  const auto heuristic = [&](const State& st) {
    std::size_t total = 0;
    for (std::size_t k = 0; k + 1 < offset.size() && !stopped; ++k) {
      const auto b = static_cast<std::ptrdiff_t>(offset[k]);
      const auto e = static_cast<std::ptrdiff_t>(offset[k + 1]);
      const std::optional<std::size_t> part =
          assignment_bound_until(std::vector<Cell>(st.begin() + b, st.begin() + e),
                                 std::vector<Cell>(target.begin() + b, target.begin() + e), stop);
      if (!part) stopped = true;
      total += part.value_or(0);
    }
    return total;
  };
  std::vector<Node> nodes;
  std::unordered_map<State, std::size_t, StateHash> index;
  std::priority_queue<Entry> open;
  std::vector<char> closed;
  // The open list generates many more states than it expands: the stored states are bounded by a memory budget
  // (each is held twice, in `nodes` and as the key of `index`), so that A* answers undecided instead of growing
  // until the machine runs out of memory (60 MB/s on a 30-module chair -> table).
  const std::size_t bytes_per_state = 2 * n * sizeof(Cell) + 128;
  const std::size_t state_limit = std::max<std::size_t>(1024, kAstarMemoryBytes / bytes_per_state);
  bool out_of_memory = false;
  nodes.push_back({s0, 0, -1, {}});
  closed.push_back(0);
  index.emplace(s0, 0);
  open.push({weight * static_cast<double>(heuristic(s0)), 0, 0});
  while (!open.empty()) {
    const Entry e = open.top();
    open.pop();
    if (closed[e.node] || e.g != nodes[e.node].g) continue;
    closed[e.node] = 1;
    if (nodes[e.node].state == target) {
      out.moves = path_to(nodes, e.node);
      return out;
    }
    if (++out.expanded > node_limit) {
      out.note = "astar: node limit of " + std::to_string(node_limit) + " expanded states reached";
      return out;
    }
    // Every expansion polls the clock: one scores hundreds of successors by a Hungarian matching each at 100
    // modules (every 256 expansions overshot a 0.1 s limit by a minute), which a clock read is nothing beside.
    if (stop && stop()) {
      out.note = "astar: time limit reached after " + std::to_string(out.expanded) + " expanded states";
      return out;
    }
    if (out_of_memory) {
      out.note = "astar: memory budget of " + std::to_string(kAstarMemoryBytes >> 20) + " MiB (" +
                 std::to_string(state_limit) + " stored states) reached after " + std::to_string(out.expanded) +
                 " expanded states";
      return out;
    }
    const State state = nodes[e.node].state;  // copied: nodes grows below
    State all = state;                        // every occupied cell, sorted
    std::sort(all.begin(), all.end());
    const std::uint32_t g = nodes[e.node].g + 1;
    for (std::size_t i = 0; i < state.size(); ++i) {
      if (stopped || (stop && (i & 7U) == 7U && stop())) {
        out.note = "astar: time limit reached after " + std::to_string(out.expanded) + " expanded states";
        return out;
      }
      const Cell from = state[i];
      const auto at = static_cast<std::size_t>(std::lower_bound(all.begin(), all.end(), from) - all.begin());
      if (!connected_without(all, at)) continue;
      const auto occ = [&](Cell c) { return c != from && contains(all, c); };
      for_each_move(from, occ, [&](Cell to, MoveKind kind) {
        if (stopped) return;
        State next = state;
        next[i] = to;
        blocks.normalise_block(next, blocks.block_of[i]);
        const auto it = index.find(next);
        if (it != index.end()) {
          Node& old = nodes[it->second];
          if (old.g <= g || closed[it->second]) return;
          old.g = g;
          old.parent = static_cast<std::int64_t>(e.node);
          old.move = {from, to, kind};
          open.push({g + weight * static_cast<double>(heuristic(next)), g, it->second});
          return;
        }
        if (nodes.size() >= state_limit) {
          out_of_memory = true;
          return;
        }
        const double f = g + weight * static_cast<double>(heuristic(next));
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

// The row `astar` of MRS_PLANNING_PLANNERS (planner_runs.hpp): exact A* under params.astar_node_limit.
SearchOutcome run_astar(PlannerRun& run) {
  run.used = Planner::astar;
  return run.timed("astar", [&] {
    return astar_search(run.start, run.goal, run.colours, 1.0, run.params.astar_node_limit, run.stop);
  });
}

}  // namespace mrs::planning::detail
