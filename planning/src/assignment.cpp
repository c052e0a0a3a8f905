// Goal assignment: which start module is matched with which goal cell, and the lower bound on moves it gives.
#include <algorithm>
#include <cstdint>
#include <limits>
#include <tuple>
#include <unordered_set>
#include <vector>

#include "mrs/core/assert.hpp"
#include "hungarian.hpp"
#include "mrs/planning/plan.hpp"

namespace mrs::planning {
namespace {

using graph::Cell;

}  // namespace

int move_distance(Cell a, Cell b) {
  const int dx = std::abs(a.x - b.x);
  const int dy = std::abs(a.y - b.y);
  const int dz = std::abs(a.z - b.z);
  const int linf = std::max({dx, dy, dz});
  const int l1 = dx + dy + dz;
  return std::max(linf, (l1 + 1) / 2);
}

AssignmentResult min_cost_assignment(const graph::Configuration& start, const graph::Configuration& goal,
                                     std::size_t exact_limit) {
  MRS_ASSERT(start.module_count() == goal.module_count(), "assignment needs equal module counts");
  const std::size_t n = start.module_count();
  AssignmentResult result;
  result.assigned_cell.resize(n);
  const std::vector<Cell> start_cells = start.cells();
  const std::unordered_set<Cell, graph::CellHash> start_set(start_cells.begin(), start_cells.end());
  // Common cells match themselves: with a metric cost some optimal matching does so (exchange argument:
  // s→g', s'→s costs at least d(s', g') by the triangle inequality).
  std::vector<std::size_t> rows;  // start modules not on a goal cell
  std::vector<Cell> cols;         // goal cells not holding a start module
  {
    const std::vector<Cell> goal_cells = goal.cells();
    const std::unordered_set<Cell, graph::CellHash> goal_set(goal_cells.begin(), goal_cells.end());
    for (std::size_t i = 0; i < n; ++i) {
      if (goal_set.contains(start_cells[i])) {
        result.assigned_cell[i] = start_cells[i];
      } else {
        rows.push_back(i);
      }
    }
    for (const Cell c : goal_cells) {
      if (!start_set.contains(c)) cols.push_back(c);
    }
  }
  MRS_ASSERT(rows.size() == cols.size(), "equal counts leave equally many unmatched cells");
  const std::size_t k = rows.size();
  const auto cost = [&](std::size_t r, std::size_t c) -> std::int64_t {
    return move_distance(start_cells[rows[r]], cols[c]);
  };
  if (k <= exact_limit) {
    const std::vector<std::size_t> match = detail::hungarian(k, cost);
    for (std::size_t r = 0; r < k; ++r) {
      result.assigned_cell[rows[r]] = cols[match[r]];
      result.cost += static_cast<std::size_t>(cost(r, match[r]));
    }
    result.lower_bound = result.cost;
    result.exact = true;
    return result;
  }
  // Approximation for large differences: each unmatched start cell (in id order) takes its nearest free goal
  // cell. The bound is then the larger of the two relaxations "every start cell to its nearest goal cell" and
  // "every goal cell from its nearest start cell", each a true lower bound of the optimum.
  std::vector<char> taken(k, 0);
  std::vector<std::int64_t> col_min(k, std::numeric_limits<std::int64_t>::max());
  std::int64_t row_min_sum = 0;
  for (std::size_t r = 0; r < k; ++r) {
    std::int64_t best = std::numeric_limits<std::int64_t>::max();
    std::int64_t row_min = best;
    std::size_t best_c = 0;
    for (std::size_t c = 0; c < k; ++c) {
      const std::int64_t d = cost(r, c);
      row_min = std::min(row_min, d);
      col_min[c] = std::min(col_min[c], d);
      if (!taken[c] && d < best) {
        best = d;
        best_c = c;
      }
    }
    taken[best_c] = 1;
    result.assigned_cell[rows[r]] = cols[best_c];
    result.cost += static_cast<std::size_t>(best);
    row_min_sum += row_min;
  }
  std::int64_t col_min_sum = 0;
  for (const std::int64_t d : col_min) col_min_sum += d;
  result.lower_bound = static_cast<std::size_t>(std::max(row_min_sum, col_min_sum));
  result.exact = false;
  return result;
}

graph::Configuration place_goal(const graph::Configuration& start, const graph::Configuration& goal,
                                Placement placement) {
  if (placement == Placement::as_given || start.module_count() == 0 || goal.module_count() == 0) return goal;
  // Vote for every translation that puts some goal cell on some start cell; packed into one integer so that a
  // sort counts the votes (O(n² log n), no hashing of n² entries).
  const std::vector<Cell> s = start.cells();
  const std::vector<Cell> g = goal.cells();
  const auto pack = [](Cell t) {
    constexpr std::int64_t kOff = 1 << 20;
    return ((static_cast<std::int64_t>(t.x) + kOff) << 42) | ((static_cast<std::int64_t>(t.y) + kOff) << 21) |
           (static_cast<std::int64_t>(t.z) + kOff);
  };
  const auto unpack = [](std::int64_t p) {
    constexpr std::int64_t kOff = 1 << 20;
    constexpr std::int64_t kMask = (std::int64_t{1} << 21) - 1;
    return Cell{static_cast<int>(((p >> 42) & kMask) - kOff), static_cast<int>(((p >> 21) & kMask) - kOff),
                static_cast<int>((p & kMask) - kOff)};
  };
  std::vector<std::int64_t> votes;
  votes.reserve(s.size() * g.size());
  for (const Cell a : s) {
    for (const Cell b : g) votes.push_back(pack(a - b));
  }
  std::sort(votes.begin(), votes.end());
  Cell best{};
  std::size_t best_count = 0;
  const auto better = [](Cell t, std::size_t count, Cell old, std::size_t old_count) {
    if (count != old_count) return count > old_count;
    const int lt = std::abs(t.x) + std::abs(t.y) + std::abs(t.z);
    const int lo = std::abs(old.x) + std::abs(old.y) + std::abs(old.z);
    if (lt != lo) return lt < lo;
    return std::tie(t.x, t.y, t.z) < std::tie(old.x, old.y, old.z);
  };
  for (std::size_t i = 0; i < votes.size();) {
    std::size_t j = i;
    while (j < votes.size() && votes[j] == votes[i]) ++j;
    const Cell t = unpack(votes[i]);
    if (better(t, j - i, best, best_count)) {
      best = t;
      best_count = j - i;
    }
    i = j;
  }
  std::vector<graph::Module> modules(goal.design().modules().begin(), goal.design().modules().end());
  for (graph::Module& m : modules) m.cell = *m.cell + best;
  if (goal.design().links_are_face_adjacency()) {
    return graph::Configuration::from_design(graph::Design::with_face_links(goal.design().name(), std::move(modules)));
  }
  std::vector<graph::Link> links(goal.design().links().begin(), goal.design().links().end());
  return graph::Configuration::from_design(
      graph::Design::with_links(goal.design().name(), std::move(modules), std::move(links)));
}

}  // namespace mrs::planning
