// SPDX-License-Identifier: BSD-3-Clause
// The paths of the topological search (topological_routes.hpp).

#include "topological_routes.hpp"

#include <algorithm>
#include <functional>
#include <queue>
#include <tuple>
#include <utility>

namespace mrs::embedding::detail {

void ArcRoutes::size_route_buffers() {
  stamp_.assign(n2_, 0);
  dist_.assign(n2_, kUnreached);
  parent_.assign(n2_, -1);
  hops_.assign(n2_, 0);
}

// The path found by a search from its start: `to`, reached from `x`, back along parent_ to the start, in order.
std::vector<int> ArcRoutes::path_through(int x, int to) const {
  std::vector<int> path{to};
  for (int p = x; p >= 0; p = parent_[static_cast<std::size_t>(p)]) path.push_back(p);
  std::reverse(path.begin(), path.end());
  return path;
}

// A shortest path from `from` to `to` through free modules (both ends taken), or empty.
std::vector<int> ArcRoutes::shortest_path(int from, int to) {
  for (const int w : adj2_[static_cast<std::size_t>(from)]) {
    if (w == to) return {from, to};
  }
  ++generation_;
  queue_.assign(1, from);
  stamp_[static_cast<std::size_t>(from)] = generation_;
  parent_[static_cast<std::size_t>(from)] = -1;
  for (std::size_t head = 0; head < queue_.size(); ++head) {
    const int x = queue_[head];
    for (const int w : adj2_[static_cast<std::size_t>(x)]) {
      const auto wi = static_cast<std::size_t>(w);
      if (stamp_[wi] == generation_) continue;
      if (w == to && x != from) return path_through(x, to);
      if (owner_[wi] != kFree || (!geometric_ && reserved(wi))) continue;
      stamp_[wi] = generation_;
      parent_[wi] = x;
      queue_.push_back(w);
    }
  }
  return {};
}

// On abstract designs: a path from `from` to `to` through free, unreserved modules that is cheapest when a plain
// module of degree 2 costs 1 and any other module kBranchStep (Dijkstra), among equal costs the one with more links
// (fewer modules that are not plain degree 2: snake 40's chain otherwise tied with a cut through two branch copies);
// it runs along subdivided chains and leaves the modules that could hold a branch module of the sub free; or empty.
// With `penalty` > 0 it may also cross other arcs' interiors at that much more per module (route_ripping). The
// costs are small integers, so the queue is a ring of buckets one longer than the largest step (Dial's algorithm): a
// step never lands in the bucket being drained (a binary heap's operations were a third of the search's time).
std::vector<int> ArcRoutes::chain_path(int from, int to, int penalty) {
  for (const int w : adj2_[static_cast<std::size_t>(from)]) {
    if (w == to) return {from, to};
  }
  // Costs live in dist_ where stamp_ holds this call's generation; the buckets are members so no call allocates.
  ++generation_;
  const auto cost_of = [&](int v) {
    const auto vi = static_cast<std::size_t>(v);
    return stamp_[vi] == generation_ ? dist_[vi] : kUnreached;
  };
  for (auto& bucket : buckets_) bucket.clear();
  stamp_[static_cast<std::size_t>(from)] = generation_;
  dist_[static_cast<std::size_t>(from)] = 0;
  parent_[static_cast<std::size_t>(from)] = -1;
  hops_[static_cast<std::size_t>(from)] = 0;
  buckets_[0].push_back(from);
  std::size_t queued = 1;
  // Among paths of equal cost the one with more links, that is with fewer modules other than plain degree 2: a
  // bucket's modules all have their final cost and links when it is drained (every step costs at least 1). The path
  // ends at `to` from the module x with the cheapest end, its cost plus what x strands (stranded()).
  int best_end = -1;
  int best_end_cost = kUnreached;
  for (int c = 0; queued > 0 && c < best_end_cost; ++c) {
    std::vector<int>& bucket = buckets_[static_cast<std::size_t>(c) % buckets_.size()];
    for (std::size_t i = 0; i < bucket.size(); ++i) {
      const int x = bucket[i];
      const auto xi = static_cast<std::size_t>(x);
      if (cost_of(x) != c) continue;  // reached more cheaply since it was queued
      const int strand = x == from ? 0 : stranded(x, -1);
      for (const int w : adj2_[xi]) {
        const auto wi = static_cast<std::size_t>(w);
        if (w == to && x != from) {
          const int end = c + kStrandStep * std::min(strand, kStrandCap);
          if (end < best_end_cost || (end == best_end_cost && hops_[xi] > hops_[static_cast<std::size_t>(best_end)])) {
            best_end = x;
            best_end_cost = end;
          }
          continue;
        }
        const bool crossing = owner_[wi] == kInterior && penalty > 0;
        if (owner_[wi] == kFree ? reserved(wi) : !crossing) continue;
        // A step on from x into a module x strands is no stranding: the path goes on through it.
        const int left = x == from ? 0 : std::min(strand - (strands(x, w) ? 1 : 0), kStrandCap);
        const int next = c + (plain_chain2_[wi] ? 1 : kBranchStep) + (crossing ? penalty : 0) + kStrandStep * left;
        const int cw = cost_of(w);
        if (next > cw || (next == cw && hops_[xi] + 1 <= hops_[wi])) continue;
        if (next < cw) {
          buckets_[static_cast<std::size_t>(next) % buckets_.size()].push_back(w);
          ++queued;
        }
        stamp_[wi] = generation_;
        dist_[wi] = next;
        parent_[wi] = x;
        hops_[wi] = hops_[xi] + 1;
      }
    }
    queued -= bucket.size();
    bucket.clear();
  }
  if (best_end >= 0) return path_through(best_end, to);
  return {};
}

// Taking the free module x into a path (entered from parent_[x]) strands z when z is a free plain module of degree 2
// whose other neighbour is free too: z is left with one free exit, so it can no longer be a path's interior.
bool ArcRoutes::strands(int x, int z) const {
  const auto zi = static_cast<std::size_t>(z);
  if (z == parent_[static_cast<std::size_t>(x)] || !plain_chain2_[zi] || owner_[zi] != kFree) return false;
  for (const int y : adj2_[zi]) {
    if (y != x && owner_[static_cast<std::size_t>(y)] != kFree) return false;
  }
  return true;
}

// How many free neighbours of x other than `except` taking x strands (strands()).
int ArcRoutes::stranded(int x, int except) const {
  int count = 0;
  for (const int z : adj2_[static_cast<std::size_t>(x)]) count += z != except && strands(x, z) ? 1 : 0;
  return count;
}

// A path from `from` to `to` through free modules with at least `min_edges` links: the shortest path through
// an intermediate free module m, nearest sufficient detours first (a few tries), or empty.
std::vector<int> ArcRoutes::long_path(int from, int to, std::size_t min_edges) {
  if (!geometric_) return chain_long_path(from, to, min_edges);
  std::vector<int> ds;
  std::vector<int> dt;
  free_distances(from, ds);
  free_distances(to, dt);
  std::vector<std::pair<long, int>> via;
  for (std::size_t m = 0; m < n2_; ++m) {
    if (owner_[m] != kFree || ds[m] == kUnreached || dt[m] == kUnreached) continue;
    const long total = static_cast<long>(ds[m]) + dt[m];
    if (total >= static_cast<long>(min_edges)) via.emplace_back(total, static_cast<int>(m));
  }
  std::sort(via.begin(), via.end());
  for (std::size_t i = 0; i < via.size() && i < 6; ++i) {
    const int m = via[i].second;
    owner_[static_cast<std::size_t>(m)] = kInterior;
    std::vector<int> first = shortest_path(from, m);
    owner_[static_cast<std::size_t>(m)] = kFree;
    if (first.empty()) continue;
    for (std::size_t k = 1; k < first.size(); ++k) owner_[static_cast<std::size_t>(first[k])] = kInterior;
    owner_[static_cast<std::size_t>(m)] = kFree;
    std::vector<int> second = shortest_path(m, to);
    for (std::size_t k = 1; k < first.size(); ++k) owner_[static_cast<std::size_t>(first[k])] = kFree;
    if (second.empty()) continue;
    first.insert(first.end(), second.begin() + 1, second.end());
    if (first.size() >= min_edges + 1) return first;
  }
  return {};
}

void ArcRoutes::chain_costs(int source, CostTree& tree) {
  tree.cost.assign(n2_, kUnreached);
  tree.hops.assign(n2_, 0);
  tree.parent.assign(n2_, -1);
  using Entry = std::pair<int, int>;  // (cost, module)
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> queue;
  tree.cost[static_cast<std::size_t>(source)] = 0;
  queue.emplace(0, source);
  while (!queue.empty()) {
    const auto [c, x] = queue.top();
    queue.pop();
    if (c != tree.cost[static_cast<std::size_t>(x)]) continue;
    for (const int w : adj2_[static_cast<std::size_t>(x)]) {
      const auto wi = static_cast<std::size_t>(w);
      if (owner_[wi] != kFree || reserved(wi)) continue;
      const int next = c + (plain_chain2_[wi] ? 1 : kLongBranchStep);
      if (next > tree.cost[wi] ||
          (next == tree.cost[wi] && tree.hops[static_cast<std::size_t>(x)] + 1 <= tree.hops[wi]))
        continue;
      if (next < tree.cost[wi]) queue.emplace(next, w);  // an equal cost with more links is queued already
      tree.cost[wi] = next;
      tree.hops[wi] = tree.hops[static_cast<std::size_t>(x)] + 1;
      tree.parent[wi] = x;
    }
  }
}

// On abstract designs, an arc whose chain needs more interior modules than its cheapest path has: the cheapest
// path through one intermediate free module m (cheapest halves from both ends at chain_costs' costs) among those
// with enough links; where the two halves meet, the second is searched again off the first (chain_path from m);
// or empty. A long sub chain is a long subdivided chain of the super: its true path runs along plain modules,
// whereas the fewest links (the lattice pairs' rule) cut across through the extra links and the modules other arcs
// need (cane 50's shaft of 31 chain modules, whose two halves always met: its arc failed on every try).
std::vector<int> ArcRoutes::chain_long_path(int from, int to, std::size_t min_edges) {
  CostTree ts;
  CostTree tt;
  chain_costs(from, ts);
  chain_costs(to, tt);
  std::vector<std::tuple<long, long, int>> via;  // (cost, -links, m)
  for (std::size_t m = 0; m < n2_; ++m) {
    if (owner_[m] != kFree || ts.cost[m] == kUnreached || tt.cost[m] == kUnreached) continue;
    const long links = static_cast<long>(ts.hops[m]) + tt.hops[m];
    if (links >= static_cast<long>(min_edges))
      via.emplace_back(static_cast<long>(ts.cost[m]) + tt.cost[m], -links, static_cast<int>(m));
  }
  std::sort(via.begin(), via.end());
  for (std::size_t i = 0; i < via.size() && i < 6; ++i) {
    const int m = std::get<2>(via[i]);
    std::vector<int> first;
    for (int x = m; x >= 0; x = ts.parent[static_cast<std::size_t>(x)]) first.push_back(x);
    std::reverse(first.begin(), first.end());  // from .. m
    ++generation_;
    for (const int x : first) stamp_[static_cast<std::size_t>(x)] = generation_;
    bool disjoint = true;
    for (int x = tt.parent[static_cast<std::size_t>(m)]; x >= 0 && disjoint;
         x = tt.parent[static_cast<std::size_t>(x)]) {
      disjoint = stamp_[static_cast<std::size_t>(x)] != generation_;
      first.push_back(x);
    }
    if (disjoint) return first;  // from .. m .. to
    // The halves meet: the second half again, as the cheapest path from m that keeps off the first.
    first.erase(std::find(first.begin(), first.end(), m) + 1, first.end());
    for (std::size_t k = 1; k + 1 < first.size(); ++k) owner_[static_cast<std::size_t>(first[k])] = kBlocked;
    std::vector<int> second = chain_path(m, to);
    for (std::size_t k = 1; k + 1 < first.size(); ++k) owner_[static_cast<std::size_t>(first[k])] = kFree;
    if (second.empty() || first.size() + second.size() - 2 < min_edges) continue;
    first.insert(first.end(), second.begin() + 1, second.end());
    return first;
  }
  return {};
}

// A path with at least `need` interior modules through free modules, chain costs (abstract pairs), or empty.
std::vector<int> ArcRoutes::free_route(int from, int to, std::size_t need) {
  std::vector<int> path = chain_path(from, to);
  if (!path.empty() && path.size() < need + 2) path = chain_long_path(from, to, need + 1);
  return path;
}

// Rip-up and reroute (abstract pairs): the cheapest path that may cross other arcs' interiors at kRipStep more per
// module; when it crosses at most two arcs, those are ripped up, this arc takes the path, and each ripped arc is
// routed again through what is free. False (nothing changed) when the path crosses no arc or a reroute fails: the
// caller routes as before.
bool ArcRoutes::route_ripping(int from, int to, int arc, std::size_t need) {
  std::vector<int> path = chain_path(from, to, kRipStep);
  if (path.size() < need + 2) return false;
  std::vector<int> blockers;
  for (std::size_t k = 1; k + 1 < path.size(); ++k) {
    const int b = arc_at_[static_cast<std::size_t>(path[k])];
    if (b >= 0 && std::find(blockers.begin(), blockers.end(), b) == blockers.end()) blockers.push_back(b);
  }
  if (blockers.empty()) {
    set_path(arc, std::move(path));
    return true;
  }
  if (blockers.size() > 2) return false;
  const std::size_t mark = ops_.size();
  for (const int b : blockers) set_path(b, {});
  set_path(arc, std::move(path));
  for (const int b : blockers) {
    const ChainArc& ripped = arcs_[static_cast<std::size_t>(b)];
    std::vector<int> again = free_route(image_[static_cast<std::size_t>(ripped.a)],
                                        image_[static_cast<std::size_t>(ripped.b)], ripped.inner.size());
    if (again.empty()) {
      undo_to(mark);
      return false;
    }
    set_path(b, std::move(again));
  }
  return true;
}

// Sets an arc's path (empty: none), its interior taken, and logs the old one in ops_ for undo_to().
void ArcRoutes::set_path(int arc, std::vector<int> path) {
  auto& current = paths_[static_cast<std::size_t>(arc)];
  for (std::size_t k = 1; k + 1 < current.size(); ++k) {
    release(current[k]);
    arc_at_[static_cast<std::size_t>(current[k])] = -1;
  }
  ops_.push_back({arc, std::move(current)});
  current = std::move(path);
  for (std::size_t k = 1; k + 1 < current.size(); ++k) {
    take(current[k], kInterior);
    arc_at_[static_cast<std::size_t>(current[k])] = arc;
  }
}

// Undoes the path changes logged since `mark`, last first.
void ArcRoutes::undo_to(std::size_t mark) {
  while (ops_.size() > mark) {
    PathOp op = std::move(ops_.back());
    ops_.pop_back();
    auto& current = paths_[static_cast<std::size_t>(op.arc)];
    for (std::size_t k = 1; k + 1 < current.size(); ++k) {
      release(current[k]);
      arc_at_[static_cast<std::size_t>(current[k])] = -1;
    }
    current = std::move(op.old);
    for (std::size_t k = 1; k + 1 < current.size(); ++k) {
      take(current[k], kInterior);
      arc_at_[static_cast<std::size_t>(current[k])] = op.arc;
    }
  }
}

}  // namespace mrs::embedding::detail
