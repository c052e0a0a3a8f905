// SPDX-License-Identifier: BSD-3-Clause
// The complete fallback (planning/README.md, "Complete fallback"). Under the sliding-cube model any two connected
// configurations of n modules are reconfigurable (Abel, Akitaya, Kominers, Korman, Stock, SoCG 2024), and the
// classical way to show it goes through a canonical shape: reshape the start into it, reshape the goal into it,
// and play the second sequence backwards (every move is reversible over the same supports or pivot). Here the
// canonical shape is a flat slab (one layer of rows), which has two properties the method needs:
//  - it is compact: reaching it costs about the sum of the modules' distances to it (O(n^(4/3)) on compact
//    inputs, O(n²) in the worst case), not n² per module;
//  - its top is a free road: a module lifted onto the slab slides anywhere over it (both cells under a slide
//    are slab modules), so two slab cells can exchange their modules through the top. That is the labelled
//    phase: the goal's reshaping says which colour (function set) every slab cell must hold, and transpositions
//    through the top put it there.
// Reshaping fills the slab's cells one module at a time, each moving alone over the fixed others (breadth-first
// search over legal moves, the rest connected without it, every target touching a support, so the structure is
// connected at every step). Progress is a lexicographic potential: the number of filled slab cells, then the sum
// of the ranks of the filled slab cells (a slab module moves only to a lower-ranked empty slab cell), then the
// sum of the off-slab modules' distances to the slab (an approach move only gets a module strictly closer).
// Every round lowers it, so the number of rounds is bounded; the search fails only when no legal round exists.
#include "complete.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <optional>
#include <unordered_map>

#include "lattice.hpp"
#include "planner_runs.hpp"
#include "repair.hpp"
#include "reshaper.hpp"

namespace mrs::planning::detail {
namespace {

constexpr std::int32_t kNone = -1;
// The slab method from 9 modules on (three full rows of three); A* below, with this many nodes.
constexpr std::size_t kSlabModules = 9;
constexpr std::uint64_t kSmallSearchNodes = 5'000'000;
// Movers searched in a reshaping round before the slab's flood filters the rest.
constexpr std::size_t kUnfilteredSearches = 4;

int slab_distance(Cell c, const Slab& slab) {
  // Distance (in single-module moves, an admissible count) from c to the slab's bounding rectangle.
  const auto gap = [](int v, int lo, int hi) { return v < lo ? lo - v : (v > hi ? v - hi : 0); };
  const int dx = gap(c.x, slab.origin.x, slab.origin.x + slab.width - 1);
  const int dy = gap(c.y, slab.origin.y, slab.origin.y + slab.rows);
  const int dz = std::abs(c.z - slab.origin.z);
  return std::max({dx, dy, dz, (dx + dy + dz + 1) / 2});
}

// Fills every cell of the slab (|slab| == modules). Returns false when a round finds no legal move.
bool reshape_into(Reshaper& r, const Slab& slab, const StopFn& stop) {
  const std::size_t n = r.size();
  std::unordered_map<Cell, std::int32_t, graph::CellHash> rank;
  for (std::size_t k = 0; k < slab.cells.size(); ++k) rank.emplace(slab.cells[k], static_cast<std::int32_t>(k));
  const auto rank_of = [&](Cell c) {
    const auto it = rank.find(c);
    return it == rank.end() ? kNone : it->second;
  };
  const std::size_t round_limit = 64 * n + 1000;
  for (std::size_t round = 0; round < round_limit; ++round) {
    if (stop && stop()) return false;
    std::size_t filled = 0;
    for (const Cell c : slab.cells) filled += r.at(c) >= 0 ? 1 : 0;
    if (filled == slab.cells.size()) return true;
    const std::vector<char> ap = r.articulation();
    // Movers: off-slab modules first, nearest to the slab first; then slab modules from the highest rank.
    std::vector<std::size_t> off, on;
    for (std::size_t m = 0; m < n; ++m) {
      if (ap[m]) continue;
      (rank_of(r.where(m)) == kNone ? off : on).push_back(m);
    }
    std::sort(off.begin(), off.end(), [&](std::size_t a, std::size_t b) {
      const int da = slab_distance(r.where(a), slab), db = slab_distance(r.where(b), slab);
      return da != db ? da < db : a < b;
    });
    std::sort(on.begin(), on.end(),
              [&](std::size_t a, std::size_t b) { return rank_of(r.where(a)) > rank_of(r.where(b)); });
    bool moved = false;
    const auto into_slab = [&](std::size_t m) { return r.route(m, [&](Cell c) { return rank_of(c) != kNone; }); };
    // 1. An off-slab module into any empty slab cell (the nearest); after a few failed searches, only among the
    // movers the slab's flood reaches (the search of a mover that cannot get there visits all it can reach).
    bool flooded = false;
    std::size_t searched = 0;
    for (const std::size_t m : off) {
      if (searched == kUnfilteredSearches && !flooded) {
        r.flood_from(slab.cells, [](Cell) { return true; });
        flooded = true;
      }
      if (flooded && !r.touches_flood(m)) continue;
      ++searched;
      if (into_slab(m)) {
        moved = true;
        break;
      }
    }
    // 2. A slab module into a lower-ranked empty slab cell.
    for (std::size_t i = 0; !moved && i < on.size(); ++i) {
      const std::int32_t own = rank_of(r.where(on[i]));
      moved = r.route(on[i], [&](Cell c) {
        const std::int32_t k = rank_of(c);
        return k != kNone && k < own;
      });
    }
    // 3. An off-slab module strictly closer to the slab (the structure crawls towards it), farthest first.
    for (auto it = off.rbegin(); !moved && it != off.rend(); ++it) {
      const int own = slab_distance(r.where(*it), slab);
      moved = r.route(*it, [&](Cell c) { return slab_distance(c, slab) < own; });
    }
    // 4. Step 1 without the flood's filter (a mover whose own absence opens the way).
    for (std::size_t i = 0; !moved && flooded && i < off.size(); ++i)
      moved = !r.touches_flood(off[i]) && into_slab(off[i]);
    if (!moved) return false;
  }
  return false;
}

}  // namespace

Slab canonical_slab(const std::vector<Cell>& a, const std::vector<Cell>& b) {
  Slab slab;
  const std::size_t n = a.size();
  slab.width = std::max(3, static_cast<int>(std::floor(std::sqrt(static_cast<double>(n)))));
  slab.rows = static_cast<int>(n) / slab.width;
  const int rows_total = slab.rows + (static_cast<int>(n) % slab.width ? 1 : 0);
  double cx = 0, cy = 0;
  int low_a = std::numeric_limits<int>::max(), low_b = low_a;
  for (const Cell c : a) {
    cx += c.x;
    cy += c.y;
    low_a = std::min(low_a, c.z);
  }
  for (const Cell c : b) {
    cx += c.x;
    cy += c.y;
    low_b = std::min(low_b, c.z);
  }
  const double count = static_cast<double>(a.size() + b.size());
  slab.origin = {static_cast<int>(std::lround(cx / count)) - slab.width / 2,
                 static_cast<int>(std::lround(cy / count)) - rows_total / 2, std::max(low_a, low_b)};
  // Row-major; a lone cell past the full rows would hang on one neighbour (its module could never be lifted
  // while the one under it is away), so then the last full row gives up its last cell to a partial row of two.
  const int total = static_cast<int>(n);
  const int lone = total % slab.width == 1 ? slab.width * slab.rows - 1 : -1;
  for (int i = 0; i < total + (lone >= 0 ? 1 : 0); ++i) {
    if (i == lone) continue;
    slab.cells.push_back(slab.origin + Cell{i % slab.width, i / slab.width, 0});
  }
  return slab;
}

SearchOutcome complete_search(const std::vector<Cell>& start, const std::vector<Cell>& goal, const Colours& colours,
                              const StopFn& stop) {
  SearchOutcome out;
  if (start.size() < kSlabModules) {
    // Below nine modules the slab has fewer than three full rows and the permutation phase has no room: the
    // configurations are few enough for A*, which is complete (it finds a plan whenever one exists, given the
    // nodes; 2-module dimers and 8-module shapes need at most a few hundred thousand).
    out = astar_search(start, goal, colours, 1.0, kSmallSearchNodes, stop);
    out.note = "complete fallback: A* over the " + std::to_string(start.size()) + "-module configurations" +
               (out.moves ? std::string() : " found no plan (" + out.note + ")");
    return out;
  }
  const Slab slab = canonical_slab(start, goal);
  Cell low = slab.cells.front(), high = low;
  for (const auto* cells : {&start, &goal, &slab.cells}) widen(low, high, *cells);
  const Cell margin{2, 2, 2};
  const auto stopped = [&] {
    out.note = "complete fallback: time limit reached";
    return out;
  };
  Reshaper forward(start, low - margin, high + margin);
  if (!reshape_into(forward, slab, stop)) {
    if (stop && stop()) return stopped();
    out.note = "complete fallback: the start found no legal round towards the canonical slab";
    return out;
  }
  Reshaper backward(goal, low - margin, high + margin);
  if (!reshape_into(backward, slab, stop)) {
    if (stop && stop()) return stopped();
    out.note = "complete fallback: the goal found no legal round towards the canonical slab";
    return out;
  }
  const std::size_t start_moves = forward.moves().size();
  std::size_t swaps = 0;
  if (!colours.start.empty()) {
    std::vector<std::int32_t> wanted;
    for (const Cell c : slab.cells) wanted.push_back(colours.goal[static_cast<std::size_t>(backward.at(c))]);
    Repair permuter(forward, slab.cells, colours.start, std::move(wanted));
    if (!permuter.put_colours_right(stop)) {
      if (stop && stop()) return stopped();
      out.note = "complete fallback: a transposition inside the canonical slab found no legal route";
      return out;
    }
    swaps = permuter.transpositions();
  }
  std::vector<CellMove> moves = forward.moves();
  const std::size_t permute_moves = moves.size() - start_moves;
  const std::vector<CellMove>& back = backward.moves();
  for (auto it = back.rbegin(); it != back.rend(); ++it) moves.push_back({it->to, it->from, it->kind});
  out.expanded = moves.size();
  out.note = "complete fallback: " + std::to_string(start_moves) + " moves into a " + std::to_string(slab.width) +
             "-wide slab, " + std::to_string(permute_moves) + " permuting it (" + std::to_string(swaps) +
             " transpositions), " + std::to_string(back.size()) + " out of it into the goal";
  out.moves = std::move(moves);
  return out;
}

bool xyz_monotone(const std::vector<Cell>& cells) {
  if (cells.empty()) return true;
  Cell low = cells.front(), high = low;
  widen(low, high, cells);
  Grid grid(low, high);
  for (const Cell c : cells) grid.set(c, 0);
  for (const Cell c : cells) {
    if ((c.x > low.x && !grid.occupied(c - Cell{1, 0, 0})) || (c.y > low.y && !grid.occupied(c - Cell{0, 1, 0})) ||
        (c.z > low.z && !grid.occupied(c - Cell{0, 0, 1}))) {
      return false;
    }
  }
  return true;
}

// The row `complete` of MRS_PLANNING_PLANNERS (planner_runs.hpp): the complete fallback alone.
SearchOutcome run_complete(PlannerRun& run) {
  return run.timed("complete", [&] { return complete_search(run.start, run.goal, run.colours, run.stop); });
}

SearchOutcome compact_monotone(const std::vector<Cell>& cells, const StopFn& stop) {
  SearchOutcome out;
  Cell low = cells.front(), high = low;
  widen(low, high, cells);
  const Cell margin{2, 2, 2};
  Reshaper r(cells, low - margin, high + margin);
  const auto potential = [&](Cell c) { return (c.x - low.x) + (c.y - low.y) + (c.z - low.z); };
  const auto in_octant = [&](Cell c) { return c.x >= low.x && c.y >= low.y && c.z >= low.z; };
  const std::size_t n = cells.size();
  const std::size_t round_limit = static_cast<std::size_t>(potential(high)) * n + n + 10;
  std::vector<std::size_t> order(n);
  for (std::size_t round = 0; round < round_limit; ++round) {
    if (stop && stop()) {
      out.note = "compaction: time limit reached";
      return out;
    }
    const std::vector<char> ap = r.articulation();
    order.clear();
    for (std::size_t m = 0; m < n; ++m) {
      if (!ap[m]) order.push_back(m);
    }
    // The highest module first (the farthest from the corner), to the nearest reachable cell strictly lower.
    std::sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      const int pa = potential(r.where(a)), pb = potential(r.where(b));
      return pa != pb ? pa > pb : a < b;
    });
    bool moved = false;
    for (const std::size_t m : order) {
      const int own = potential(r.where(m));
      if (own == 0) break;
      if (r.route(m, [&](Cell c) { return in_octant(c) && potential(c) < own; })) {
        moved = true;
        break;
      }
    }
    if (!moved) break;
  }
  out.moves = r.moves();
  std::vector<Cell> final_cells;
  for (std::size_t m = 0; m < n; ++m) final_cells.push_back(r.where(m));
  out.note = xyz_monotone(final_cells) ? "xyz-monotone" : "not xyz-monotone (no module could go lower)";
  return out;
}

std::vector<Cell> replay(std::vector<Cell> cells, const std::vector<CellMove>& moves) {
  std::unordered_map<Cell, std::size_t, graph::CellHash> at;
  for (std::size_t i = 0; i < cells.size(); ++i) at.emplace(cells[i], i);
  for (const CellMove& m : moves) {
    const auto it = at.find(m.from);
    if (it == at.end()) break;
    const std::size_t i = it->second;
    at.erase(it);
    at.emplace(m.to, i);
    cells[i] = m.to;
  }
  return cells;
}

}  // namespace mrs::planning::detail
