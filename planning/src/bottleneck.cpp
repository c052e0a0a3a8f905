// SPDX-License-Identifier: BSD-3-Clause
// The makespan's lower bound (docs/design/planning.md, "Parallel steps"): the bottleneck assignment. A move changes a
// module's move_distance to any cell by at most one (a slide changes one coordinate by one, a convex transition two),
// so a module at distance t from its goal cell moves in at least t distinct steps. Over every function-compatible
// assignment the least possible largest distance is therefore a lower bound on the makespan.
//
// Method: the answer is one of the pairwise distances; a threshold t is feasible when the bipartite graph of
// compatible pairs within distance t has a perfect matching (Hopcroft–Karp, O(E √n)). The search starts at the
// largest of the row and column minima (every module must reach some cell, every cell be reached), which is
// usually the answer or close to it, probes upwards by doubling, then bisects.
#include <algorithm>
#include <cstdint>
#include <deque>
#include <limits>
#include <vector>

#include "function_kinds.hpp"
#include "hopcroft_karp.hpp"
#include "mrs/planning/schedule.hpp"

namespace mrs::planning {
namespace {

using detail::Matching;
using graph::Cell;

}  // namespace

std::optional<std::size_t> bottleneck_bound(const graph::Configuration& start, const graph::Configuration& goal,
                                            const graph::Pose& placement) {
  const std::size_t n = start.module_count();
  if (n != goal.module_count()) return std::nullopt;
  if (n == 0) return 0;
  std::vector<Cell> from = start.cells();
  std::vector<Cell> to;
  to.reserve(n);
  for (const graph::Module& m : goal.design().modules()) to.push_back(placement.apply(*m.cell));
  // Function kinds, so that compatibility is a small table.
  detail::FunctionKinds kinds;
  const auto kind_of = [&](const graph::FunctionSet& f) { return kinds.of(f); };
  std::vector<std::size_t> start_kind, goal_kind;
  for (const graph::Module& m : start.design().modules()) start_kind.push_back(kind_of(m.functions));
  for (const graph::Module& m : goal.design().modules()) goal_kind.push_back(kind_of(m.functions));
  std::vector<char> fits(kinds.size() * kinds.size(), 0);  // fits[s * k + g]: goal kind g ⊆ start kind s
  for (std::size_t s = 0; s < kinds.size(); ++s)
    for (std::size_t g = 0; g < kinds.size(); ++g)
      fits[s * kinds.size() + g] = kinds.sets[g].subset_of(kinds.sets[s]) ? 1 : 0;
  const auto compatible = [&](std::size_t s, std::size_t g) {
    return fits[start_kind[s] * kinds.size() + goal_kind[g]] != 0;
  };

  constexpr int kFar = std::numeric_limits<int>::max();
  std::vector<int> row_min(n, kFar), column_min(n, kFar);
  int largest = 0;
  for (std::size_t s = 0; s < n; ++s) {
    for (std::size_t g = 0; g < n; ++g) {
      if (!compatible(s, g)) continue;
      const int d = move_distance(from[s], to[g]);
      row_min[s] = std::min(row_min[s], d);
      column_min[g] = std::min(column_min[g], d);
      largest = std::max(largest, d);
    }
  }
  int low = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (row_min[i] == kFar || column_min[i] == kFar) return std::nullopt;
    low = std::max({low, row_min[i], column_min[i]});
  }

  std::vector<std::size_t> row_start(n + 1);
  std::vector<std::uint32_t> adj;
  const auto feasible = [&](int t) {
    adj.clear();
    for (std::size_t s = 0; s < n; ++s) {
      row_start[s] = adj.size();
      for (std::size_t g = 0; g < n; ++g) {
        if (compatible(s, g) && move_distance(from[s], to[g]) <= t) adj.push_back(static_cast<std::uint32_t>(g));
      }
    }
    row_start[n] = adj.size();
    return Matching(n, n, row_start, adj).maximum() == n;
  };
  // Invariant: every t < `bad` + 1 below the answer is infeasible; `good` is feasible.
  if (feasible(low)) return static_cast<std::size_t>(low);
  int bad = low;
  int good = -1;
  for (int step = 1;; step *= 2) {
    const int t = std::min(largest, low + step);
    if (feasible(t)) {
      good = t;
      break;
    }
    bad = t;
    if (t == largest) return std::nullopt;  // no perfect compatible matching at all
  }
  while (good - bad > 1) {
    const int mid = bad + (good - bad) / 2;
    if (feasible(mid)) {
      good = mid;
    } else {
      bad = mid;
    }
  }
  return static_cast<std::size_t>(good);
}

}  // namespace mrs::planning
