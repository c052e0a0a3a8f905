// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/topological_routes.hpp  (private to embedding/)
// The paths of the topological search (topological.cpp): who holds each super module, the function-class counts that
// make a free module reserved, and the routes of the arcs — shortest paths on lattice pairs, chain-cost paths on
// abstract ones, long chains through an intermediate module, and rip-up and reroute. Every change of a path is logged
// so that the search undoes it when it backtracks (embedding/README.md, "Topological search" and the subdivisions).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "adjacency.hpp"
#include "topological_arcs.hpp"

namespace mrs::embedding::detail {

/// The routing state of the topological search over a SearchPair. The search (topological.cpp) derives from it and
/// fills the tables below in its set-up (class counts, arcs, geometric_, plain_chain2_, size_route_buffers()).
class ArcRoutes : protected SearchPair {
 protected:
  using SearchPair::SearchPair;

  static constexpr int kInterior = -2;  // owner_ of a module inside an arc's path
  static constexpr int kBlocked = -3;   // owner_ of a free module kept out of routes for a moment

  /// Sizes the searches' per-module buffers; once the designs are read.
  void size_route_buffers();

  // Cheapest paths from `source` through free, unreserved modules, a plain degree-2 module costing 1 and any other
  // kLongBranchStep (ties to more links): per module its cost, the number of links on that path, and its
  // predecessor (-1 at the source and where unreached, cost kUnreached).
  struct CostTree {
    std::vector<int> cost;
    std::vector<int> hops;
    std::vector<int> parent;
  };

  // A free super module that a path must not run through: every free super module of one of its function classes is
  // needed by the class's unplaced sub modules, so a path through it fails forward_ok(). The abstract pairs' routes
  // and distances step around it (see embedding/README.md, subdivisions); it may still be a value for its class.
  [[nodiscard]] bool reserved(std::size_t v) const {
    for (const int c : classes_of_super_[v]) {
      if (unplaced_of_class_[static_cast<std::size_t>(c)] >= free_of_class_[static_cast<std::size_t>(c)]) return true;
    }
    return false;
  }

  void take(int v, int what) {
    owner_[static_cast<std::size_t>(v)] = what;
    for (const int c : classes_of_super_[static_cast<std::size_t>(v)]) --free_of_class_[static_cast<std::size_t>(c)];
  }

  void release(int v) {
    owner_[static_cast<std::size_t>(v)] = kFree;
    for (const int c : classes_of_super_[static_cast<std::size_t>(v)]) ++free_of_class_[static_cast<std::size_t>(c)];
  }

  // The path found by a search from its start: `to`, reached from `x`, back along parent_ to the start, in order.
  std::vector<int> path_through(int x, int to) const;

  // A shortest path from `from` to `to` through free modules (both ends taken), or empty.
  std::vector<int> shortest_path(int from, int to);

  // On abstract designs: a path from `from` to `to` through free, unreserved modules that is cheapest when a plain
  // module of degree 2 costs 1 and any other module kBranchStep (Dijkstra), among equal costs the one with more links
  // (fewer modules that are not plain degree 2: snake 40's chain otherwise tied with a cut through two branch copies);
  // it runs along subdivided chains and leaves the modules that could hold a branch module of the sub free; or empty.
  // With `penalty` > 0 it may also cross other arcs' interiors at that much more per module (route_ripping). The
  // costs are small integers, so the queue is a ring of buckets one longer than the largest step (Dial's algorithm): a
  // step never lands in the bucket being drained (a binary heap's operations were a third of the search's time).
  std::vector<int> chain_path(int from, int to, int penalty = 0);

  // A path from `from` to `to` through free modules with at least `min_edges` links: the shortest path through
  // an intermediate free module m, nearest sufficient detours first (a few tries), or empty.
  std::vector<int> long_path(int from, int to, std::size_t min_edges);

  void chain_costs(int source, CostTree& tree);

  // chain_path's look-ahead (abstract pairs): whether taking the free module x (entered from parent_[x]) leaves the
  // free plain degree-2 module z with one free exit, and how many neighbours of x other than `except` it strands. A
  // stranded module can no longer be a path's interior: table 50's arc 17-18 ran through the one module beside 49's
  // copy that 49's chain needs (cost 4) instead of along its own chain (cost 5).
  [[nodiscard]] bool strands(int x, int z) const;
  [[nodiscard]] int stranded(int x, int except) const;

  // On abstract designs, an arc whose chain needs more interior modules than its cheapest path has: the cheapest
  // path through one intermediate free module m (cheapest halves from both ends at chain_costs' costs) among those
  // with enough links; where the two halves meet, the second is searched again off the first (chain_path from m);
  // or empty. A long sub chain is a long subdivided chain of the super: its true path runs along plain modules,
  // whereas the fewest links (the lattice pairs' rule) cut across through the extra links and the modules other arcs
  // need (cane 50's shaft of 31 chain modules, whose two halves always met: its arc failed on every try).
  std::vector<int> chain_long_path(int from, int to, std::size_t min_edges);

  // A path with at least `need` interior modules through free modules, chain costs (abstract pairs), or empty.
  std::vector<int> free_route(int from, int to, std::size_t need);

  // Rip-up and reroute (abstract pairs): the cheapest path that may cross other arcs' interiors at kRipStep more per
  // module; when it crosses at most two arcs, those are ripped up, this arc takes the path, and each ripped arc is
  // routed again through what is free. False (nothing changed) when the path crosses no arc or a reroute fails: the
  // caller routes as before.
  bool route_ripping(int from, int to, int arc, std::size_t need);

  // Sets an arc's path (empty: none), its interior taken, and logs the old one in ops_ for undo_to().
  void set_path(int arc, std::vector<int> path);

  // Undoes the path changes logged since `mark`, last first.
  void undo_to(std::size_t mark);

  std::vector<std::vector<int>> classes_of_super_;  // per super module, the sub's function classes it has
  std::vector<int> unplaced_of_class_;
  std::vector<int> free_of_class_;
  std::vector<ChainArc> arcs_;
  std::vector<int> image_;               // per sub module, its super module or kFree
  std::vector<std::vector<int>> paths_;  // per arc, from the later-placed end
  std::vector<int> arc_at_;              // per super module: the arc whose path interior holds it, or -1
  struct PathOp {
    int arc;
    std::vector<int> old;
  };
  std::vector<PathOp> ops_;  // path changes in search order (set_path), undone by undo_to
  bool geometric_ = false;
  std::vector<char> plain_chain2_;  // per super module: 1 when plain with degree 2 (chain_distances)

 private:
  static constexpr int kBranchStep = 4;       // chain_path: the cost of a step through a module not plain degree 2
  static constexpr int kRipStep = 8;          // chain_path's extra cost for crossing another arc's interior (rip-up)
  static constexpr int kLongBranchStep = 12;  // chain_costs: a long chain follows the super's chains more closely
  static constexpr int kStrandStep = 2;       // chain_path: per module a step strands (strands()), at most kStrandCap
  static constexpr int kStrandCap = 2;
  std::array<std::vector<int>, kBranchStep + kRipStep + kStrandStep * kStrandCap + 1>
      buckets_;  // chain_path's ring of buckets, cost mod size
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  std::vector<int> dist_;
  std::vector<int> parent_;
  std::vector<int> hops_;  // chain_path: links from the source on the cheapest path found
};

}  // namespace mrs::embedding::detail
