// SPDX-License-Identifier: BSD-3-Clause
// Routed targets for the front planner (planning/README.md, "Parallel steps"): one matching of the modules with the
// holes made once, kept across steps, and each module's own way to its hole by a bounded A* search.
//
// Why. With targets claimed anew every step (nearest hole first), the far holes are left to the last modules: on the
// 4000-module polycube pair the modules settling after step 50 travel a move distance of 12–14 where the bottleneck
// assignment asks at most 7, and make 30–40 moves each, holes traded from one step to the next. Here the matching is
// the bottleneck one (every module within the least possible largest move distance of its hole; among those, each
// module in turn its nearest free hole, then augmenting paths), and it holds: a module keeps its hole until it
// settles. A module that lands on another hole of its kind settles there and hands its own hole to the module that
// held that one (the matching stays one for one). A hole with no occupied neighbour cannot be entered yet: its module
// heads for the fillable hole of its kind nearest it through empty goal cells, fills that one, and hands its hole on.
#include <algorithm>
#include <cstdlib>
#include <cstdint>
#include <deque>
#include <limits>
#include <optional>
#include <queue>
#include <tuple>
#include <unordered_map>
#include <vector>

#include "front_internal.hpp"
#include "hopcroft_karp.hpp"

namespace mrs::planning::detail {
namespace {

// The bottleneck matching of `movers` with `holes` (one kind, as many of each) under move_distance: the least t with
// a perfect matching among the pairs within t, each mover's row in ascending distance so that the greedy start gives
// it its nearest free hole. Returns, per mover, the index of its hole in `holes`.
std::vector<std::uint32_t> bottleneck_matching(const std::vector<Cell>& movers, const std::vector<Cell>& holes) {
  const std::size_t n = movers.size();
  int low = 0;
  std::vector<int> column_min(n, std::numeric_limits<int>::max());
  for (std::size_t i = 0; i < n; ++i) {
    int row_min = std::numeric_limits<int>::max();
    for (std::size_t j = 0; j < n; ++j) {
      const int d = move_distance(movers[i], holes[j]);
      row_min = std::min(row_min, d);
      column_min[j] = std::min(column_min[j], d);
    }
    low = std::max(low, row_min);
  }
  for (const int c : column_min) low = std::max(low, c);
  std::vector<std::size_t> row_start(n + 1);
  std::vector<std::uint32_t> adj;
  std::vector<std::pair<int, std::uint32_t>> row;
  for (int t = low;; ++t) {  // the answer is a few above `low` at most on the instances measured
    adj.clear();
    for (std::size_t i = 0; i < n; ++i) {
      row_start[i] = adj.size();
      row.clear();
      for (std::size_t j = 0; j < n; ++j) {
        const int d = move_distance(movers[i], holes[j]);
        if (d <= t) row.emplace_back(d, static_cast<std::uint32_t>(j));
      }
      std::sort(row.begin(), row.end());
      for (const auto& [d, j] : row) adj.push_back(j);
    }
    row_start[n] = adj.size();
    Matching matching(n, n, row_start, adj);
    if (matching.maximum() == n) return matching.left_matches();
  }
}

std::int64_t box_index(const Box& box, Cell c) { return box.index(c); }

Cell box_cell(const Box& box, std::int64_t i) {
  const auto x = static_cast<int>(i % box.sx);
  const auto y = static_cast<int>(i / box.sx % box.sy);
  const auto z = static_cast<int>(i / (box.sx * box.sy));
  return {box.low.x + x, box.low.y + y, box.low.z + z};
}

bool fillable(const Fronts& fr, Cell c) {
  return std::any_of(kUnitSteps.begin(), kUnitSteps.end(), [&](Cell d) { return fr.occupied(c + d); });
}

// Where module m should head for its hole g now: g itself when a neighbour is held, else the fillable empty goal cell
// of m's kind nearest g through empty goal cells (none: g itself, and the search fails).
Cell way_in(const Fronts& fr, std::size_t g) {
  if (fillable(fr, fr.placed[g])) return fr.placed[g];
  std::unordered_map<std::size_t, char> seen{{g, 1}};
  std::deque<std::size_t> queue{g};
  while (!queue.empty()) {
    const std::size_t h = queue.front();
    queue.pop_front();
    for (const Cell d : kUnitSteps) {
      const auto it = fr.goal_at.find(fr.placed[h] + d);
      if (it == fr.goal_at.end() || fr.occupied(it->first) || seen.contains(it->second)) continue;
      seen.emplace(it->second, 1);
      if (fr.goal_kind[it->second] == fr.goal_kind[g] && !fr.filled[it->second] && fillable(fr, it->first))
        return it->first;
      queue.push_back(it->second);
    }
  }
  return fr.placed[g];
}

}  // namespace

void assign_routes(const Fronts& fr, std::size_t kind_count, Routes& r) {
  const std::size_t n = fr.where.size();
  const std::vector<std::uint32_t> before = r.target_of;
  r.target_of.assign(n, kUnmatched);
  r.owner_of.assign(fr.placed.size(), kUnmatched);
  r.path.resize(n);
  r.retry_at.resize(n, 0);
  for (std::size_t k = 0; k < kind_count; ++k) {
    std::vector<std::uint32_t> movers, holes;
    std::vector<Cell> from, to;
    for (std::size_t m = 0; m < n; ++m) {
      if (!fr.settled[m] && fr.module_kind[m] == k) {
        movers.push_back(static_cast<std::uint32_t>(m));
        from.push_back(fr.where[m]);
      }
    }
    for (std::size_t g = 0; g < fr.placed.size(); ++g) {
      if (!fr.filled[g] && fr.goal_kind[g] == k) {
        holes.push_back(static_cast<std::uint32_t>(g));
        to.push_back(fr.placed[g]);
      }
    }
    if (movers.empty() || movers.size() != holes.size()) continue;  // open_fronts matched the kinds one for one
    const std::vector<std::uint32_t> match = bottleneck_matching(from, to);
    for (std::size_t i = 0; i < movers.size(); ++i) {
      r.target_of[movers[i]] = holes[match[i]];
      r.owner_of[holes[match[i]]] = movers[i];
    }
  }
  for (std::size_t m = 0; m < n; ++m) {
    if (before.size() == n && before[m] == r.target_of[m]) continue;
    r.path[m].clear();
    r.retry_at[m] = 0;
  }
}

std::vector<Cell> route(Fronts& fr, Routes& r, Cell from, Cell target) {
  const Box& box = fr.box;
  if (r.g.size() != box.volume()) {
    r.g.assign(box.volume(), 0);
    r.parent.assign(box.volume(), -1);
    r.stamp.assign(box.volume(), 0);
  }
  ++r.generation;
  // The module lifted: its later moves do not lean on the cell it left.
  const std::uint32_t self = fr.lat.at.get(from);
  fr.lat.at.set(from, Holders::kEmpty);
  // (f = g + h, h, g, cell index), least f first, then nearest the target.
  using Entry = std::tuple<std::int32_t, std::int32_t, std::int32_t, std::int64_t>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  const std::int64_t s = box_index(box, from), t = box_index(box, target);
  std::vector<Cell> path;
  if (s >= 0 && t >= 0) {
    r.stamp[static_cast<std::size_t>(s)] = r.generation;
    r.g[static_cast<std::size_t>(s)] = 0;
    r.parent[static_cast<std::size_t>(s)] = -1;
    open.emplace(move_distance(from, target), move_distance(from, target), 0, s);
  }
  for (std::size_t expanded = 0; !open.empty() && expanded < r.expansions;) {
    const auto [f, h, g, i] = open.top();
    open.pop();
    if (r.g[static_cast<std::size_t>(i)] != g) continue;  // a stale entry
    if (i == t) {
      for (std::int64_t k = t; k != s; k = r.parent[static_cast<std::size_t>(k)]) path.push_back(box_cell(box, k));
      break;
    }
    ++expanded;
    options_from(fr.lat, box_cell(box, i), r.options);
    for (const Option& o : r.options) {
      const std::int64_t j = box_index(box, o.to);
      if (j < 0) continue;
      const auto ju = static_cast<std::size_t>(j);
      if (r.stamp[ju] == r.generation && r.g[ju] <= g + 1) continue;
      r.stamp[ju] = r.generation;
      r.g[ju] = g + 1;
      r.parent[ju] = i;
      const std::int32_t hj = move_distance(o.to, target);
      open.emplace(g + 1 + hj, hj, g + 1, j);
    }
  }
  fr.lat.at.set(from, self);
  return path;  // the next cell at the back
}

std::optional<Cell> next_on_route(Fronts& fr, Routes& r, std::uint32_t m, const std::vector<Option>& opts,
                                  std::size_t step_no) {
  if (r.target_of[m] == kUnmatched) return std::nullopt;
  std::vector<Cell>& path = r.path[m];
  const auto legal = [&](Cell c) {
    return std::any_of(opts.begin(), opts.end(), [&](const Option& o) { return o.to == c; });
  };
  if (!path.empty() && legal(path.back())) return path.back();
  path.clear();
  if (step_no < r.retry_at[m]) return std::nullopt;
  path = route(fr, r, fr.where[m], way_in(fr, r.target_of[m]));
  if (path.empty() || !legal(path.back())) {
    // No way within the search's bound: the kind's field for a few steps, then search again.
    path.clear();
    r.retry_at[m] = step_no + kRetryAfter;
    return std::nullopt;
  }
  return path.back();
}

void settle_routed(Routes& r, std::uint32_t m, std::size_t g) {
  const std::uint32_t own = r.target_of[m];
  const std::uint32_t holder = r.owner_of[g];
  r.target_of[m] = kUnmatched;
  r.owner_of[g] = m;
  r.path[m].clear();
  if (own == kUnmatched || own == g) return;
  // m filled another module's hole: that module takes m's.
  r.owner_of[own] = holder;
  if (holder != kUnmatched) {
    r.target_of[holder] = own;
    r.path[holder].clear();
  }
}

void bubble_routed(Routes& r, std::uint32_t p, std::size_t g, std::size_t h) {
  const std::uint32_t holder = r.owner_of[h];
  r.owner_of[h] = p;
  r.owner_of[g] = holder;
  if (holder == kUnmatched) return;
  r.target_of[holder] = static_cast<std::uint32_t>(g);
  r.path[holder].clear();
  r.retry_at[holder] = 0;
}

void choose_bubbles(Fronts& fr, Routes& r, std::unordered_map<Cell, char, graph::CellHash>& used,
                    std::unordered_map<Cell, char, graph::CellHash>& leaned,
                    std::vector<std::pair<std::uint32_t, Option>>& chosen, std::size_t step_no, std::size_t& searches,
                    std::size_t search_cap) {
  Lattice& lat = fr.lat;
  const auto allowed = [&](const Option& o) { return step_allows(o, used, lat); };
  const auto l1 = [](Cell a, Cell b) { return std::abs(a.x - b.x) + std::abs(a.y - b.y) + std::abs(a.z - b.z); };
  for (std::size_t h = 0; h < fr.placed.size(); ++h) {
    const std::uint32_t o = r.owner_of[h];
    if (fr.filled[h] || o == kUnmatched || used.contains(fr.placed[h])) continue;
    const Cell hole = fr.placed[h];
    const Cell far = fr.where[o];
    // Its module has no route, or a route longer than the L1 distance (round the surface): the hole comes to meet it
    // through the placed modules, one cell a step, while it comes on.
    const bool stuck = r.retry_at[o] > step_no;
    const bool long_way = !r.path[o].empty() && static_cast<int>(r.path[o].size()) > l1(hole, far);
    if (!stuck && !long_way) continue;
    // The placed neighbour nearest the hole's module, nearer it than the hole, whose step in the step allows. Nearer
    // by L1, not by move distance: a hole diagonal to a buried module must first come face to face with it.
    std::optional<std::pair<std::uint32_t, Option>> best;
    int best_distance = l1(hole, far);
    for (const Cell d : kUnitSteps) {
      const Cell n = hole + d;
      const std::uint32_t p = lat.at.get(n);
      if (p == Holders::kEmpty || !fr.settled[p] || lat.moving[p] || fr.module_kind[p] != fr.goal_kind[h]) continue;
      if (used.contains(n) || leaned.contains(n)) continue;
      const int dn = l1(n, far);
      if (dn >= best_distance) continue;
      options_from(lat, n, r.options);
      for (const Option& opt : r.options) {
        if (opt.to == hole && allowed(opt)) {
          best.emplace(p, opt);
          best_distance = dn;
          break;
        }
      }
    }
    if (!best) continue;
    const Cell from = fr.where[best->first];
    bool keeps = lat.joined_locally(from);
    if (!keeps && searches < search_cap) {
      ++searches;
      keeps = lat.static_connected_without(from);
    }
    if (!keeps) continue;
    lat.moving[best->first] = 1;
    used.emplace(from, 1);
    used.emplace(best->second.to, 1);
    for (std::size_t k = 0; k < best->second.corner_count; ++k) used.emplace(best->second.corners[k], 1);
    for (std::size_t k = 0; k < best->second.lean_count; ++k) leaned.emplace(best->second.leans[k], 1);
    chosen.push_back(*best);
  }
}

}  // namespace mrs::planning::detail
