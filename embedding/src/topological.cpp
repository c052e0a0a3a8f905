// SPDX-License-Identifier: BSD-3-Clause
// The topological search of `auto`: the monomorphism search with links allowed to stretch. Branch modules are placed
// on super modules; each chain of plain degree-2 modules between two of them is routed as one path through free super
// modules (a direct link where one is free). That is what the catalogue pairs need: a small chair's function modules
// sit elsewhere than a large chair's, so no rigid copy exists, but the small chair folds into the large one. The
// variable order, the values, the routing, the forward checks and the restarts are described in embedding/README.md
// ("Topological search"); each member below says why its rule is there. The routes, the class counts and the undo log
// of the paths live in topological_routes.{hpp,cpp} (ArcRoutes, the base of the search).
//
// Incomplete by design (one path per link, not every path): an exhausted or cut search is not a no, so the stage
// answers yes (a witness that decide() still sends through proofs::check_embedding) or nothing.
//
// Cost per search node: one breadth-first search of the free modules per placed neighbour, O(d·(|M2| + |L2|)),
// plus O(|M1|) for the variable choice. Memory O(|M1|·|M2|) bytes for the compatibility table.

#include "topological.hpp"
#include "mrs/core/random.hpp"
#include "adjacency.hpp"
#include "topological_arcs.hpp"
#include "topological_routes.hpp"
#include "topological_signature.hpp"
#include "mrs/graph/rotation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <queue>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace mrs::embedding::detail {
namespace {

constexpr std::uint64_t kLubyUnit = 64;
// Above this many (sub, super) pairs the stage declines (its table would be large and its searches slow).
constexpr std::size_t kMaxPairs = 64'000'000;

enum class Run { found, failed, restart, limit };

class Topological : ArcRoutes {
 public:
  Topological(const graph::Design& sub, const graph::Design& super, const StageLimits& limits)
      : ArcRoutes(sub, super, limits), rng_(limits.seed) {}

  StageOutcome run() {
    StageOutcome out;
    out.stage = Stage::topological;
    if (n1_ == 0 || n1_ > n2_ || n1_ * n2_ > kMaxPairs) {
      out.note = n1_ == 0 ? "nothing to place" : "outside the stage's size range";
      return out;
    }
    if (!prepare()) {
      out.note = "time limit reached before the first placement (topological search)";
      return out;
    }
    for (std::uint64_t r = 1;; ++r) {
      run_index_ = r - 1;
      reset();
      const std::uint64_t nodes_before = nodes_;
      failure_limit_ = luby(r) * kLubyUnit;
      failures_ = 0;
      const Run result = search();
      out.stats.nodes = nodes_;
      if (result == Run::found) {
        out.answer = Answer::yes;
        out.witness = witness();
        out.note = "found by the topological search after " + std::to_string(r - 1) + " restarts";
        return out;
      }
      if (result == Run::limit) {
        out.note = stop_reason_ + " (topological search, " + std::to_string(nodes_) + " placements, " +
                   std::to_string(r - 1) + " restarts)";
        return out;
      }
      if (result == Run::failed && nodes_ == nodes_before) {
        out.note = "no compatible start for the topological search";
        return out;
      }
      // A failed run (cut or exhausted) says nothing, since the search is incomplete: the next run differs by
      // its random keys.
    }
  }

 private:
  // The tables of the search; false when the deadline passed while they were built (row by row).
  bool prepare() {
    if (!compute_compatibility()) return false;
    domain_size_.assign(n1_, 0);
    for (std::size_t u = 0; u < n1_; ++u) {
      for (std::size_t v = 0; v < n2_; ++v) domain_size_[u] += compatible(u, v) ? 1 : 0;
    }
    // Function classes of the sub (distinct non-empty function sets) and which super modules have each.
    std::map<std::vector<std::string>, int> index;
    class_of_.assign(n1_, -1);
    for (std::size_t u = 0; u < n1_; ++u) {
      const auto& f = sub_.modules()[u].functions;
      if (f.empty()) continue;
      const auto [it, fresh] = index.try_emplace(f.names(), static_cast<int>(class_functions_.size()));
      if (fresh) class_functions_.push_back(&f);
      class_of_[u] = it->second;
    }
    classes_of_super_.assign(n2_, {});
    for (std::size_t v = 0; v < n2_; ++v) {
      for (std::size_t c = 0; c < class_functions_.size(); ++c) {
        if (class_functions_[c]->subset_of(super_.modules()[v].functions))
          classes_of_super_[v].push_back(static_cast<int>(c));
      }
    }
    ChainArcs arcs = build_arcs(sub_, adj1_, link_index_of(sub_));
    chain_ = std::move(arcs.chain);
    arcs_ = std::move(arcs.arcs);
    arcs_of_ = std::move(arcs.arcs_of);
    geometric_ = sub_.has_cells() && super_.has_cells();
    if (geometric_) {
      for (std::size_t u = 0; u < n1_; ++u) cell1_.push_back(*sub_.modules()[u].cell);
      for (std::size_t v = 0; v < n2_; ++v) cell2_.push_back(*super_.modules()[v].cell);
    }
    plain_chain2_.assign(n2_, 0);
    for (std::size_t v = 0; v < n2_; ++v)
      plain_chain2_[v] = adj2_[v].size() == 2 && super_.modules()[v].functions.empty() ? 1 : 0;
    size_route_buffers();
    if (!geometric_) {
      signature_ = signature_mismatch(adj1_, adj2_, chain_, plain_chain2_, class_of_, classes_of_super_,
                                      class_functions_.size(), kMaxSignaturePairs);
    }
    return true;
  }

  void reset() {
    image_.assign(n1_, kFree);
    owner_.assign(n2_, kFree);
    placed_neighbours_.assign(n1_, 0);
    paths_.assign(arcs_.size(), {});
    arc_at_.assign(n2_, -1);
    ops_.clear();
    unplaced_of_class_.assign(class_functions_.size(), 0);
    free_of_class_.assign(class_functions_.size(), 0);
    for (std::size_t u = 0; u < n1_; ++u)
      if (class_of_[u] >= 0) ++unplaced_of_class_[static_cast<std::size_t>(class_of_[u])];
    for (std::size_t v = 0; v < n2_; ++v)
      for (const int c : classes_of_super_[v]) ++free_of_class_[static_cast<std::size_t>(c)];
    placed_ = 0;
    set_targets();
  }

  // Even runs of a lattice pair aim every sub module at a target cell: the sub turned by one of the 24 rotations
  // (the identity first) and its bounding box stretched onto the super's, axis by axis. A module whose functions
  // sit at other relative places then still lands near where the shape says it belongs. Odd runs use no targets.
  void set_targets() {
    targets_.clear();
    if (!geometric_ || run_index_ % 2 == 1) return;
    targets_ = stretched_targets(cell1_, cell2_, graph::lattice_rotations()[(run_index_ / 2) % 24]);
  }

  long target_distance(std::size_t u, std::size_t v) const {
    if (targets_.empty()) return 0;
    const graph::Cell c = cell2_[v];
    return std::lround(std::abs(c.x - targets_[u][0]) + std::abs(c.y - targets_[u][1]) +
                       std::abs(c.z - targets_[u][2]));
  }

  bool tick() {
    ++nodes_;
    if (nodes_ > limits_.node_limit) {
      stop_reason_ = "node limit reached";
      return false;
    }
    if ((nodes_ & 63U) == 1 && limits_.past_deadline()) {
      stop_reason_ = "time limit reached";
      return false;
    }
    return true;
  }

  // The next module to place, or -1 when all are placed.
  int choose() const {
    // Every third run places leaves last: a leaf (a wheel at the end of a leg, say) placed as soon as its
    // neighbour is takes the nearest compatible module and may wall off the room the rest of the shape needs;
    // reachable_ok() keeps a deferred leaf reachable. Trees, mostly leaves, are better served the other way.
    const bool defer_leaves = run_index_ % 3 == 2;
    int best = -1;
    for (std::size_t u = 0; u < n1_; ++u) {
      if (image_[u] != kFree || chain_[u]) continue;
      if (best < 0) {
        best = static_cast<int>(u);
        continue;
      }
      const auto b = static_cast<std::size_t>(best);
      const auto key = [&](std::size_t w) {
        return std::make_tuple(!defer_leaves || adj1_[w].size() > 1 || placed_ == 0, placed_neighbours_[w],
                               -static_cast<long>(domain_size_[w]), static_cast<long>(adj1_[w].size()));
      };
      if (key(u) > key(b)) best = static_cast<int>(u);
    }
    if (best >= 0 && placed_ == 0 && run_index_ % 4 >= 2) {
      // Runs 2, 3 (mod 4) start at another function module each time: the k-th, k = run / 4 (mod their count).
      // A start far from the hard part lets the shape stretch before it reaches it; measured, this is what
      // decides the walls and mtran-chairs of the catalogue (the rarest module alone leaves them undecided).
      std::vector<int> starts;
      for (std::size_t u = 0; u < n1_; ++u) {
        if (!chain_[u] && !sub_.modules()[u].functions.empty()) starts.push_back(static_cast<int>(u));
      }
      if (!starts.empty()) best = starts[(run_index_ / 4) % starts.size()];
    }
    return best;
  }

  // Geometric resemblance of u ↦ v: for each placed neighbour x of u and each placed neighbour y of x with u, x,
  // y on a straight line of the sub, a point when v, h(x), h(y) are on a straight line of the super too.
  int resemblance(std::size_t u, std::size_t v) const {
    if (!geometric_) return 0;
    int score = 0;
    for (const int x : adj1_[u]) {
      const int hx = image_[static_cast<std::size_t>(x)];
      if (hx < 0) continue;
      const graph::Cell dx = cell1_[u] - cell1_[static_cast<std::size_t>(x)];
      const graph::Cell ex = cell2_[v] - cell2_[static_cast<std::size_t>(hx)];
      for (const int y : adj1_[static_cast<std::size_t>(x)]) {
        const int hy = image_[static_cast<std::size_t>(y)];
        if (hy < 0 || static_cast<std::size_t>(y) == u) continue;
        if (cell1_[static_cast<std::size_t>(x)] - cell1_[static_cast<std::size_t>(y)] == dx &&
            cell2_[static_cast<std::size_t>(hx)] - cell2_[static_cast<std::size_t>(hy)] == ex)
          ++score;
      }
    }
    return score;
  }

  // On abstract designs: free distances from `source` counted in super branch modules only (a step onto a plain
  // module of degree 2 costs nothing), so that an arc along one subdivided chain costs 1 however many modules the
  // chain has. Another arc's interior is passed at kRipDistance more per module: a value whose route crosses an arc
  // rips it up (route_ripping), so it is that much dearer, not out of reach (table 50: the arc 17-18 took the one exit
  // of 49's copy, and 48's copy came eighth of fourteen values). Dial's queue (steps cost 0 to 1 + kRipDistance).
  // Unreached as in free_distances().
  void chain_distances(int source, std::vector<int>& dist) {
    dist.assign(n2_, kUnreached);
    dist[static_cast<std::size_t>(source)] = 0;
    for (auto& bucket : distance_buckets_) bucket.clear();
    distance_buckets_[0].push_back(source);
    std::size_t queued = 1;
    for (int d = 0; queued > 0; ++d) {
      std::vector<int>& bucket = distance_buckets_[static_cast<std::size_t>(d) % distance_buckets_.size()];
      for (std::size_t i = 0; i < bucket.size(); ++i) {  // a step of cost 0 lands in this bucket: by index
        const int x = bucket[i];
        --queued;
        if (dist[static_cast<std::size_t>(x)] != d) continue;  // reached again more cheaply since
        const int leave = owner_[static_cast<std::size_t>(x)] == kInterior ? kRipDistance : 0;
        for (const int w : adj2_[static_cast<std::size_t>(x)]) {
          const auto wi = static_cast<std::size_t>(w);
          if (owner_[wi] != kFree && owner_[wi] != kInterior) continue;
          const int to = d + leave + (plain_chain2_[wi] ? 0 : 1);
          if (to >= dist[wi]) continue;
          dist[wi] = to;
          // Reserved modules are reached, never passed (a path through one fails the class count).
          if (owner_[wi] == kFree && reserved(wi)) continue;
          distance_buckets_[static_cast<std::size_t>(to) % distance_buckets_.size()].push_back(w);
          ++queued;
        }
      }
      bucket.clear();
    }
  }

  struct Candidate {
    long key;
    int v;
    std::array<int, 2> rip{-1, -1};  // abstract pairs: arcs ripped up for this value (rip_value), -1 for none
  };

  // Abstract pairs: the arcs to rip up so that v can hold u — the arc through v, and when v lacks free exits for u's
  // links the arcs through its neighbours — or false when v cannot hold u that way (more than two arcs, too few exits).
  bool rip_value(std::size_t u, std::size_t v, const std::vector<int>& anchors, std::array<int, 2>& rip) const {
    rip = {-1, -1};
    std::size_t count = 0;
    const auto add = [&](int arc) {
      if (arc < 0 || rip[0] == arc || rip[1] == arc) return true;
      if (count == rip.size()) return false;
      rip[count++] = arc;
      return true;
    };
    if (owner_[v] == kInterior && (geometric_ || !add(arc_at_[v]))) return false;
    std::size_t exits = 0;
    std::size_t blocked = 0;
    for (const int w : adj2_[v]) {
      const auto wi = static_cast<std::size_t>(w);
      if (is_free(w) || std::find(anchors.begin(), anchors.end(), w) != anchors.end() ||
          (arc_at_[wi] >= 0 && arc_at_[wi] == arc_at_[v]))
        ++exits;
      else if (owner_[wi] == kInterior)
        ++blocked;
    }
    if (exits >= adj1_[u].size()) return true;
    if (geometric_ || exits + blocked < adj1_[u].size()) return false;
    for (const int w : adj2_[v]) {
      if (owner_[static_cast<std::size_t>(w)] == kInterior && !add(arc_at_[static_cast<std::size_t>(w)])) return false;
    }
    return true;
  }

  // The free distances from the images of u's placed neighbours, computed once per search node: they order the
  // values, and on lattice pairs route_links() follows them down instead of searching again (see descend_path).
  struct Anchors {
    std::vector<int> images;
    std::vector<std::vector<int>> dists;  // per image, free distances from it (free_distances or chain_distances)
  };

  void candidates(std::size_t u, std::vector<Candidate>& out, Anchors& anchored) {
    out.clear();
    std::vector<int>& anchors = anchored.images;
    anchors.clear();
    for (const auto& [x, arc] : arcs_of_[u]) {
      (void)arc;
      if (image_[static_cast<std::size_t>(x)] >= 0) anchors.push_back(image_[static_cast<std::size_t>(x)]);
    }
    std::vector<std::vector<int>>& dists = anchored.dists;
    dists.resize(anchors.size());
    for (std::size_t k = 0; k < anchors.size(); ++k) {
      if (geometric_)
        free_distances(anchors[k], dists[k]);
      else
        chain_distances(anchors[k], dists[k]);
    }
    const long noise = run_index_ % 2 == 0 ? 0 : 3;
    for (std::size_t v = 0; v < n2_; ++v) {
      if ((owner_[v] != kFree && (owner_[v] != kInterior || geometric_)) || !compatible(u, v)) continue;
      long total = 0;
      bool reachable = true;
      for (std::size_t k = 0; k < anchors.size() && reachable; ++k) {
        if (dists[k][v] == kUnreached) reachable = false;
        total += dists[k][v];
      }
      if (!reachable) continue;
      std::array<int, 2> rip{};
      if (!rip_value(u, v, anchors, rip)) continue;
      const long ripped = (rip[0] >= 0 ? 1 : 0) + (rip[1] >= 0 ? 1 : 0);
      long key = total * 4 - resemblance(u, v) * 2 + target_distance(u, v) * kTargetWeight + ripped * kRipValue;
      if (noise > 0) key += mrs::uniform_int(rng_, 0, noise * 4);
      // Equal keys: on abstract pairs the lower signature mismatch first (topological_signature.hpp), then random.
      const long signature = signature_.empty() ? 0 : signature_[u * n2_ + v];
      out.push_back(
          {(key * kSignatureSpan + signature) * 1024 + mrs::uniform_int(rng_, 0, 1023), static_cast<int>(v), rip});
    }
    std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.key < b.key; });
    if (!geometric_ && !out.empty()) {
      // Abstract pairs try only the values within kValueMargin of the best: after a wrong placement (equally near
      // copies of other modules) the far values only deepen a subtree that fails anyway; the restarts try others.
      constexpr long kPerKey = kSignatureSpan * 1024;
      const long worst = (out.front().key / kPerKey + kValueMargin + 1) * kPerKey - 1;
      out.erase(std::find_if(out.begin(), out.end(), [&](const Candidate& c) { return c.key > worst; }), out.end());
    }
  }

  void assign(std::size_t u, int v) {
    image_[u] = v;
    take(v, static_cast<int>(u));
    for (const auto& [x, arc] : arcs_of_[u]) {
      (void)arc;
      ++placed_neighbours_[static_cast<std::size_t>(x)];
    }
    if (class_of_[u] >= 0) --unplaced_of_class_[static_cast<std::size_t>(class_of_[u])];
    ++placed_;
  }
  void unassign(std::size_t u) {
    release(image_[u]);
    image_[u] = kFree;
    for (const auto& [x, arc] : arcs_of_[u]) {
      (void)arc;
      --placed_neighbours_[static_cast<std::size_t>(x)];
    }
    if (class_of_[u] >= 0) ++unplaced_of_class_[static_cast<std::size_t>(class_of_[u])];
    --placed_;
  }

  // Routes every link of u to a placed neighbour (logged in ops_; the caller undoes them with undo_to on failure).
  bool route_links(std::size_t u, const Anchors& anchored) {
    // Direct links first, so that a detour does not take a module a direct link needs.
    std::vector<std::tuple<int, std::size_t, int, int>> todo;  // (0 direct / 1 detour, interior needed, arc, end)
    for (const auto& [x, arc] : arcs_of_[u]) {
      const int hx = image_[static_cast<std::size_t>(x)];
      if (hx < 0) continue;
      const auto& n = adj2_[static_cast<std::size_t>(image_[u])];
      const std::size_t need = arcs_[static_cast<std::size_t>(arc)].inner.size();
      todo.emplace_back(need == 0 && std::find(n.begin(), n.end(), hx) != n.end() ? 0 : 1, need, arc, hx);
    }
    std::sort(todo.begin(), todo.end());
    for (const auto& [kind, need, link, target] : todo) {
      (void)kind;
      if (!geometric_ && route_ripping(image_[u], target, link, need)) continue;
      std::vector<int> path = geometric_ ? lattice_path(image_[u], target, anchored) : chain_path(image_[u], target);
      if (!path.empty() && path.size() < need + 2) path = long_path(image_[u], target, need + 1);
      if (path.empty()) return false;
      set_path(link, std::move(path));
    }
    return true;
  }

  // Routes the arcs a value ripped up again between their ends' images, off the value's free neighbours (its
  // exits for the links still to route); false when one has no path left.
  bool reroute_around(const Candidate& c) {
    if (c.rip[0] < 0) return true;
    std::vector<int> exits;
    for (const int w : adj2_[static_cast<std::size_t>(c.v)]) {
      if (is_free(w)) exits.push_back(w);
    }
    for (const int w : exits) owner_[static_cast<std::size_t>(w)] = kBlocked;
    bool ok = true;
    for (std::size_t i = 0; i < c.rip.size() && ok; ++i) {
      if (c.rip[i] < 0) continue;
      const ChainArc& a = arcs_[static_cast<std::size_t>(c.rip[i])];
      std::vector<int> path =
          free_route(image_[static_cast<std::size_t>(a.a)], image_[static_cast<std::size_t>(a.b)], a.inner.size());
      ok = !path.empty();
      if (ok) set_path(c.rip[i], std::move(path));
    }
    for (const int w : exits) owner_[static_cast<std::size_t>(w)] = kFree;
    return ok;
  }

  // On lattice pairs: a shortest path from `from` to the anchor image `to`, read off the node's distances when they
  // still hold, else by a fresh breadth-first search.
  std::vector<int> lattice_path(int from, int to, const Anchors& anchored) {
    const auto it = std::find(anchored.images.begin(), anchored.images.end(), to);
    if (it != anchored.images.end()) {
      std::vector<int> path =
          descend_path(from, to, anchored.dists[static_cast<std::size_t>(it - anchored.images.begin())]);
      if (!path.empty()) return path;
    }
    return shortest_path(from, to);
  }

  bool forward_ok() {
    for (std::size_t c = 0; c < unplaced_of_class_.size(); ++c) {
      if (unplaced_of_class_[c] > free_of_class_[c]) return false;
    }
    for (std::size_t y = 0; y < n1_; ++y) {
      if (image_[y] < 0) continue;
      const int need = static_cast<int>(adj1_[y].size()) - placed_neighbours_[y];
      if (need <= 0) continue;
      int free = 0;
      for (const int w : adj2_[static_cast<std::size_t>(image_[y])]) free += is_free(w) ? 1 : 0;
      if (free < need) return false;
    }
    return reachable_ok();
  }

  // Forward checking by free components: an unplaced branch module x with placed arc neighbours y1..yk needs a
  // free compatible super module v whose free component touches every h(yi) (its paths run through free modules
  // only, so v and the interior of each path lie in one free component adjacent to h(yi)). Necessary for any
  // completion; O(|M2| + |L2|) for the labels plus O(|M2|) per such x.
  bool reachable_ok() {
    const int count = label_free_components(component_);
    if (touched_by_.size() < static_cast<std::size_t>(count)) touched_by_.resize(static_cast<std::size_t>(count));
    for (std::size_t x = 0; x < n1_; ++x) {
      if (image_[x] != kFree || chain_[x] || placed_neighbours_[x] == 0) continue;
      // touched_by_[c] counts the placed arc neighbours of x whose image is adjacent to component c (stamped by x).
      int anchors = 0;
      ++touch_stamp_;
      for (const auto& [y, arc] : arcs_of_[x]) {
        (void)arc;
        const int hy = image_[static_cast<std::size_t>(y)];
        if (hy < 0) continue;
        ++anchors;
        ++touch_stamp_inner_;
        for (const int w : adj2_[static_cast<std::size_t>(hy)]) {
          const int c = component_[static_cast<std::size_t>(w)];
          if (c < 0) continue;
          auto& mark = touched_by_[static_cast<std::size_t>(c)];
          if (mark.first != touch_stamp_inner_) {
            mark.first = touch_stamp_inner_;
            if (mark.second.first != touch_stamp_) mark.second = {touch_stamp_, 0};
            ++mark.second.second;
          }
        }
      }
      bool ok = false;
      for (std::size_t v = 0; v < n2_ && !ok; ++v) {
        if (owner_[v] != kFree || !compatible(x, v)) continue;
        const auto& mark = touched_by_[static_cast<std::size_t>(component_[v])];
        ok = mark.second.first == touch_stamp_ && mark.second.second == anchors;
      }
      if (!ok) return false;
    }
    return true;
  }

  Run search() {
    const int next = choose();
    if (next < 0) return Run::found;
    const auto u = static_cast<std::size_t>(next);
    std::vector<Candidate> values;
    Anchors anchored;
    candidates(u, values, anchored);
    for (const Candidate& c : values) {
      if (!tick()) return Run::limit;
      const std::size_t mark = ops_.size();
      for (const int b : c.rip) {
        if (b >= 0) set_path(b, {});
      }
      assign(u, c.v);
      const bool routed_ok = reroute_around(c) && route_links(u, anchored);
      if (routed_ok) {
        if (forward_ok()) {
          const Run r = search();
          if (r == Run::found) return r;
          if (r != Run::failed) {
            unassign(u);
            undo_to(mark);
            return r;
          }
        }
      }
      unassign(u);
      undo_to(mark);
    }
    if (++failures_ > failure_limit_) return Run::restart;
    return Run::failed;
  }

  proofs::EmbeddingWitness witness() const { return witness_of_arcs(sub_, image_, arcs_, paths_); }

  std::mt19937_64 rng_;
  std::vector<std::size_t> domain_size_;
  std::vector<int> class_of_;
  std::vector<const graph::FunctionSet*> class_functions_;
  std::vector<char> chain_;  // per sub module: 1 for a chain module (topological_arcs.hpp)
  std::vector<std::vector<std::pair<int, int>>> arcs_of_;  // per branch module: (other end, arc)
  static constexpr long kValueMargin = 32;     // candidates(), abstract pairs: 8 steps of free distance (4 each)
  static constexpr long kSignatureSpan = 256;  // candidates(): signature_mismatch values, 0..255, under one key
  static constexpr std::size_t kMaxSignaturePairs = 4'000'000;  // above, no signature (its tables grow as |M1|·|M2|)
  std::vector<std::uint8_t> signature_;   // abstract pairs: per (u, v), signature_mismatch (empty: none)
  static constexpr int kRipDistance = 2;  // chain_distances: per interior module of another arc passed (rip-up)
  std::array<std::vector<int>, kRipDistance + 2> distance_buckets_;  // chain_distances' ring, distance mod size
  static constexpr long kRipValue = 4;  // candidates(): per arc a value rips up (a step of free distance counts 4)
  std::vector<graph::Cell> cell1_;
  std::vector<graph::Cell> cell2_;
  static constexpr long kTargetWeight = 2;      // per lattice step off target; a free-distance step counts 4
  std::vector<std::array<double, 3>> targets_;  // per sub module, this run's target cell (empty: none)
  std::vector<int> placed_neighbours_;
  std::vector<int> component_;  // per super module, its free component (reachable_ok), -1 when taken
  // per free component: (stamp of the anchor that last touched it, (stamp of the module x, anchors touching))
  std::vector<std::pair<std::uint64_t, std::pair<std::uint64_t, int>>> touched_by_;
  std::uint64_t touch_stamp_ = 0;
  std::uint64_t touch_stamp_inner_ = 0;
  std::size_t placed_ = 0;
  std::uint64_t nodes_ = 0;
  std::uint64_t run_index_ = 0;
  std::uint64_t failures_ = 0;
  std::uint64_t failure_limit_ = 0;
  std::string stop_reason_;
};

}  // namespace

StageOutcome find_topological_embedding(const graph::Design& sub, const graph::Design& super,
                                        const StageLimits& limits) {
  return Topological(sub, super, limits).run();
}

}  // namespace mrs::embedding::detail
