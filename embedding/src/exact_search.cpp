// SPDX-License-Identifier: BSD-3-Clause
// Complete search for labelled topological-minor containment on general graphs (docs/design/embedding.md "exact",
// thesis ch. 5).
//
// Problem. S1 embeds in S2 when an injective h: M1 -> M2 with functions(m) ⊆ functions(h(m)) exists and every
// link (a, b) of S1 maps to a simple path h(a) ~> h(b) of S2, the paths internally vertex-disjoint and their
// interiors free of every branch vertex h(·). NP-complete (C_n embeds in G iff G has a cycle of length >= n, so
// C_|G| decides Hamiltonicity), hence a complete search under limits.
//
// Search. Depth-first over two kinds of decisions, interleaved:
//  1. place: choose the next S1 vertex u and its image v (a free S2 vertex: not a branch vertex, not inside a
//     path);
//  2. route: right after u is placed, every link (u, x) whose other end x is already placed is routed, one link
//     after the other, by enumerating the paths h(u) ~> h(x) whose interior vertices are free, extending the path
//     one vertex at a time (each extension is a branch point of the search).
//  A leaf with every vertex placed (hence every link routed) is a yes; its mapping and paths are the witness.
//
// Why it is complete. Take any embedding (h*, P*). Along the branch where every placement agrees with h* and
// every routing step follows P*, each choice is legal: a vertex of h* is never inside a path of P* nor another
// image, and two paths of P* share no interior vertex, so every vertex the branch needs is still free when it
// is needed. The pruning rules below only cut a branch when a necessary condition fails for every completion,
// and the one dominance rule (chordless paths) replaces P* by paths using a subset of its vertices, which keeps
// every condition of the definition true. So if an embedding exists the search finds one, and if it ends
// without one (and without hitting a limit), "no" is proved. Variable and value orders only change speed.
//
// Pruning rules (all are necessary conditions of any completion of the current partial embedding):
//  - Root: |M1| <= |M2|; |L1| <= |L2| (paths are edge-disjoint: two of them sharing a link would share both of
//    its ends); a matching in the bipartite graph "u may map to v" (functions(u) ⊆ functions(v) and
//    deg(v) >= deg(u)) saturates M1 — this subsumes degree-sequence and function-count conditions.
//  - Candidates: v is free, functions(u) ⊆ functions(v), and v has at least deg(u) usable neighbours (free ones,
//    or images of S1 neighbours of u), since the deg(u) paths at v leave v through distinct neighbours.
//  - Reachability: for every placed neighbour x of an unplaced u, the image of u must lie in a component of the
//    free vertices that touches h(x) (the path h(x) ~> h(u) has a free interior).
//  - Free exits: a placed u with p unplaced neighbours needs p free neighbours of h(u) (distinct first steps).
//  - Counting: the number of free S2 vertices is at least the number of unplaced S1 vertices.
//  - Forward check: after each placement and its routings, every unplaced vertex must keep a candidate; the
//    next vertex is the frontier vertex (one with a placed neighbour) with the fewest candidates, ties to the
//    higher degree (connected order, most constrained first); a new component of S1 starts at its highest degree.
//  - Leaf rule (dominance): a leaf of S1 whose neighbour is placed only tries the compatible free vertices that
//    a breadth-first search from the neighbour's image reaches through incompatible free vertices (moving the leaf
//    to the first compatible vertex of its path, and cutting the path there, frees vertices and breaks nothing).
//    Leaves are placed after the other frontier vertices.
//  - Chordless paths (dominance): a path with a chord p_i p_j (j > i + 1) can be shortened to one using a subset
//    of its vertices, and every solution stays a solution with the shorter path (all constraints only forbid
//    vertices). So the routing only extends by a vertex w adjacent to no path vertex except the tip, and when the
//    tip is adjacent to the target it finishes there (the direct link first). Extensions are tried nearest to the
//    target first (a BFS from the target through free vertices, which also prunes extensions that cannot reach).
//
// Complexity. Worst case exponential: at most |M2|^|M1| placements times the chordless path systems. Each search
// node costs O(|M1|·|M2|·d) for the forward check (d the maximum degree of S2) and O(|M2| + |L2|) for a routing
// step. Memory O(|M1|·|M2| + |L2|). A node is one placement or one path extension; the node limit and the
// deadline (checked at the first node and every 256 nodes) stop the search with `undecided`, never with a guess.

#include "exact_search.hpp"
#include "adjacency.hpp"

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace mrs::embedding::detail {
namespace {

constexpr int kInterior = -2;

// Above this many (sub, super) pairs the forward check looks at frontier vertices only, and the root matching
// is skipped: both are necessary conditions, so dropping them keeps the search complete, only slower to refute.
constexpr std::size_t kFullCheckPairs = 200'000;
constexpr std::size_t kMatchingPairs = 4'000'000;
// A no's proof log (docs/design/embedding.md "search", proofs::SearchCertificate) is kept up to this many steps; a
// longer search's no is still a no, without a certificate (its note says so).
constexpr std::size_t kMaxLogSteps = 8'000'000;
using Step = proofs::SearchStep::Kind;

bool sorted_contains(const std::vector<int>& sorted, int value) {
  return std::binary_search(sorted.begin(), sorted.end(), value);
}

class Search : SearchPair {
 public:
  Search(const graph::Design& sub, const graph::Design& super, const StageLimits& limits)
      : SearchPair(sub, super, limits) {}

  StageOutcome run() {
    StageOutcome out;
    out.stage = Stage::exact;
    if (n1_ == 0) {
      out.answer = Answer::yes;
      out.witness = proofs::EmbeddingWitness{};
      out.note = "the empty design embeds in every design";
      return out;
    }
    if (n1_ > n2_) {
      return refuted("the sub-design has more modules than the super-design",
                     proofs::CountingCertificate{proofs::CountedClass::modules, 0, n1_, n2_});
    }
    if (sub_.link_count() > super_.link_count()) {
      return refuted(
          "the sub-design has more links than the super-design (paths are link-disjoint)",
          proofs::CountingCertificate{proofs::CountedClass::links, 0, sub_.link_count(), super_.link_count()});
    }
    if (!compute_compatibility()) return stopped_at_set_up(out);
    if (n1_ * n2_ <= kMatchingPairs) {
      const RootMatching root = candidate_matching_exists();
      if (root == RootMatching::stopped) return stopped_at_set_up(out);
      if (root == RootMatching::none)
        return refuted("no injective assignment respects functions and degrees", std::nullopt);
    }

    image_.assign(n1_, kFree);
    owner_.assign(n2_, kFree);
    unplaced_neighbours_.resize(n1_);
    for (std::size_t u = 0; u < n1_; ++u) unplaced_neighbours_[u] = static_cast<int>(adj1_[u].size());
    link_index_.resize(n1_);
    for (std::size_t i = 0; i < sub_.links().size(); ++i) {
      const auto& link = sub_.links()[i];
      link_index_[link.a.index()].emplace_back(static_cast<int>(link.b.value), static_cast<int>(i));
      link_index_[link.b.index()].emplace_back(static_cast<int>(link.a.value), static_cast<int>(i));
    }
    paths_.assign(sub_.links().size(), {});
    near_.assign(n2_, 0);
    component_.assign(n2_, -1);
    full_check_ = n1_ * n2_ <= kFullCheckPairs;

    const int first = choose_next();
    const bool found = first >= 0 && place(first);
    out.stats.nodes = nodes_;
    if (found) {
      out.answer = Answer::yes;
      out.witness = witness();
      out.note = "found by complete search";
    } else if (stopped_) {
      out.answer = Answer::undecided;
      out.note = stop_reason_;
    } else {
      out.answer = Answer::no;
      out.note = "refuted by complete search";
      if (log_full_) {
        out.uncertified = "the complete search's proof log passed " + std::to_string(kMaxLogSteps) + " steps";
      } else {
        out.certificate = proofs::NoCertificate{proofs::SearchCertificate{std::move(log_)}};
      }
    }
    return out;
  }

 private:
  StageOutcome refuted(std::string why, std::optional<proofs::CountingCertificate> counted) const {
    StageOutcome out;
    out.stage = Stage::exact;
    out.answer = Answer::no;
    out.stats.nodes = nodes_;
    out.note = std::move(why);
    if (counted) {
      out.certificate = proofs::NoCertificate{*counted};
    } else {
      out.uncertified = "the complete search's root matching keeps no Hall set (the necessary conditions give one)";
    }
    return out;
  }

  // Appends a step to the proof log (the search tree in preorder, proofs::SearchStep), until it is too long.
  void log(Step kind, std::size_t value = 0) {
    if (log_full_) return;
    if (log_.size() >= kMaxLogSteps) {
      log_full_ = true;
      log_.clear();
      log_.shrink_to_fit();
      return;
    }
    log_.push_back(proofs::SearchStep{kind, static_cast<std::uint32_t>(value)});
  }

  StageOutcome stopped_at_set_up(StageOutcome& out) const {
    out.answer = Answer::undecided;
    out.note = "time limit reached before the first search node";
    return out;
  }

  enum class RootMatching { exists, none, stopped };

  // Kuhn's augmenting paths on the compatibility graph: every S1 vertex needs its own image. A greedy pass first
  // gives each S1 vertex a free compatible image where it can (without it, every augmentation walked the chain of
  // earlier matches: quadratic in n1 on a 1000-into-4000 pair); the deadline is polled per S1 vertex.
  RootMatching candidate_matching_exists() const {
    std::vector<int> match_of_super(n2_, -1);
    std::vector<char> matched(n1_, 0);
    for (std::size_t u = 0; u < n1_; ++u) {
      if (u % 16 == 0 && limits_.past_deadline()) return RootMatching::stopped;
      for (std::size_t v = 0; v < n2_; ++v) {
        if (compatible(u, v) && match_of_super[v] < 0) {
          match_of_super[v] = static_cast<int>(u);
          matched[u] = 1;
          break;
        }
      }
    }
    std::vector<char> seen(n2_, 0);
    const auto augment = [&](auto&& self, std::size_t u) -> bool {
      for (std::size_t v = 0; v < n2_; ++v) {
        if (!compatible(u, v) || seen[v]) continue;
        seen[v] = 1;
        if (match_of_super[v] < 0 || self(self, static_cast<std::size_t>(match_of_super[v]))) {
          match_of_super[v] = static_cast<int>(u);
          return true;
        }
      }
      return false;
    };
    for (std::size_t u = 0; u < n1_; ++u) {
      if (matched[u] != 0) continue;
      if (limits_.past_deadline()) return RootMatching::stopped;
      std::fill(seen.begin(), seen.end(), 0);
      if (!augment(augment, u)) return RootMatching::none;
    }
    return RootMatching::exists;
  }

  // Counts a node; false once a limit is hit (then the whole search unwinds and answers undecided).
  bool tick() {
    if (stopped_) return false;
    ++nodes_;
    if (nodes_ > limits_.node_limit) {
      stopped_ = true;
      stop_reason_ = "node limit reached";
      return false;
    }
    if ((nodes_ & 255U) == 1 && limits_.past_deadline()) {
      stopped_ = true;
      stop_reason_ = "time limit reached";
      return false;
    }
    return true;
  }

  // Neighbours of v that a path of u could leave v through: free ones, or images of S1 neighbours of u.
  bool has_enough_exits(std::size_t u, std::size_t v) const {
    std::size_t usable = 0;
    for (const int w : adj2_[v]) {
      const int o = owner_[static_cast<std::size_t>(w)];
      if (o == kFree || (o >= 0 && sorted_contains(adj1_[u], o))) ++usable;
    }
    return usable >= adj1_[u].size();
  }

  bool component_touches(int component, int branch) const {
    for (const int w : adj2_[static_cast<std::size_t>(branch)]) {
      if (component_[static_cast<std::size_t>(w)] == component) return true;
    }
    return false;
  }

  // A candidate image of the unplaced u under the current state (free components must be labelled).
  bool viable(std::size_t u, std::size_t v) const {
    if (owner_[v] != kFree || !compatible(u, v) || !has_enough_exits(u, v)) return false;
    for (const int x : adj1_[u]) {
      const int hx = image_[static_cast<std::size_t>(x)];
      if (hx >= 0 && !component_touches(component_[v], hx)) return false;
    }
    return true;
  }

  // Forward check and variable choice. Returns the next vertex to place, -1 when every vertex is placed, or -2
  // when some necessary condition fails (dead end).
  int choose_next() {
    std::size_t free_count = 0;
    for (std::size_t v = 0; v < n2_; ++v) free_count += owner_[v] == kFree ? 1 : 0;
    std::size_t unplaced = 0;
    for (std::size_t u = 0; u < n1_; ++u) {
      if (image_[u] >= 0) {
        std::size_t exits = 0;
        for (const int w : adj2_[static_cast<std::size_t>(image_[u])]) exits += is_free(w) ? 1 : 0;
        if (exits < static_cast<std::size_t>(unplaced_neighbours_[u])) {
          log(Step::fail_exits, u);
          return -2;
        }
      } else {
        ++unplaced;
      }
    }
    if (unplaced == 0) return -1;
    if (unplaced > free_count) {
      log(Step::fail_count);
      return -2;
    }
    label_free_components(component_);

    // Frontier vertices (with a placed neighbour) come first, then frontier leaves, fewest candidates first, ties
    // to the higher degree; without a frontier (the start, or a new component of S1) the highest degree starts,
    // ties to fewer candidates (measured: starting at the rarest vertex instead is slower on lattice designs).
    int best = -1;
    int best_rank = -1;
    std::size_t best_count = 0;
    int fallback = -1;  // highest-degree unplaced vertex, used when the frontier-only check counted nothing
    for (std::size_t u = 0; u < n1_; ++u) {
      if (image_[u] >= 0) continue;
      const bool frontier = static_cast<int>(adj1_[u].size()) != unplaced_neighbours_[u];
      if (!full_check_ && !frontier) {
        if (fallback < 0 || adj1_[u].size() > adj1_[static_cast<std::size_t>(fallback)].size())
          fallback = static_cast<int>(u);
        continue;
      }
      std::size_t count = 0;
      for (std::size_t v = 0; v < n2_; ++v) count += viable(u, v) ? 1 : 0;
      if (count == 0) {
        log(Step::fail_empty, u);
        return -2;
      }
      // Leaves go last: they constrain nobody, and their images are cut down by the leaf rule in place().
      const int rank = frontier ? (adj1_[u].size() == 1 ? 1 : 2) : 0;
      bool better = best < 0 || rank > best_rank;
      if (!better && rank == best_rank) {
        const std::size_t du = adj1_[u].size();
        const std::size_t db = adj1_[static_cast<std::size_t>(best)].size();
        better = frontier ? (count < best_count || (count == best_count && du > db))
                          : (du > db || (du == db && count < best_count));
      }
      if (better) {
        best = static_cast<int>(u);
        best_rank = rank;
        best_count = count;
      }
    }
    return best >= 0 ? best : fallback;
  }

  // Leaf rule (dominance): a leaf u hangs on one path from the image of its neighbour. If an embedding puts u at
  // the end of a path whose interior holds a vertex compatible with u, moving u to the first such vertex and
  // cutting the path there uses a subset of the vertices, so it is an embedding too. Hence a leaf only needs the
  // compatible free vertices that a breadth-first search from `anchor` reaches through incompatible free ones.
  void leaf_images(std::size_t u, int anchor, std::vector<std::pair<int, int>>& out) {
    std::vector<int> dist(n2_, kUnreached);
    dist[static_cast<std::size_t>(anchor)] = 0;
    queue_.assign(1, anchor);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int x = queue_[head];
      for (const int w : adj2_[static_cast<std::size_t>(x)]) {
        const auto wi = static_cast<std::size_t>(w);
        if (!is_free(w) || dist[wi] != kUnreached) continue;
        dist[wi] = dist[static_cast<std::size_t>(x)] + 1;
        if (compatible(u, wi)) {
          if (viable(u, wi)) out.emplace_back(dist[wi], w);
        } else {
          queue_.push_back(w);
        }
      }
    }
  }

  bool place(int u) {
    // Candidate images, nearest to the image of a placed neighbour first (direct links first); a vertex that
    // starts a new component of S1 tries the roomiest images first. choose_next() labelled the components.
    int anchor = -1;
    for (const int x : adj1_[static_cast<std::size_t>(u)]) {
      if (image_[static_cast<std::size_t>(x)] >= 0) {
        anchor = image_[static_cast<std::size_t>(x)];
        break;
      }
    }
    std::vector<std::pair<int, int>> candidates;  // (order key, v)
    std::vector<int> dist;
    if (anchor >= 0 && adj1_[static_cast<std::size_t>(u)].size() == 1) {
      leaf_images(static_cast<std::size_t>(u), anchor, candidates);
    } else {
      if (anchor >= 0) free_distances(anchor, dist);
      for (std::size_t v = 0; v < n2_; ++v) {
        if (!viable(static_cast<std::size_t>(u), v)) continue;
        const int key = anchor >= 0 ? dist[v] : -static_cast<int>(adj2_[v].size());
        candidates.emplace_back(key, static_cast<int>(v));
      }
    }
    std::sort(candidates.begin(), candidates.end());

    std::vector<std::pair<int, int>> to_route;  // (placed neighbour x, link index)
    for (const auto& [x, link] : link_index_[static_cast<std::size_t>(u)]) {
      if (image_[static_cast<std::size_t>(x)] >= 0) to_route.emplace_back(x, link);
    }
    log(Step::place, static_cast<std::size_t>(u));
    for (const auto& [key, v] : candidates) {
      (void)key;
      if (!tick()) return false;
      log(Step::to, static_cast<std::size_t>(v));
      assign(u, v);
      const bool found = route(u, to_route, 0);
      unassign(u, v);
      if (found) {
        assign(u, v);  // keep the solution in the state for witness()
        return true;
      }
      if (stopped_) return false;
    }
    log(Step::done);
    return false;
  }

  void assign(int u, int v) {
    image_[static_cast<std::size_t>(u)] = v;
    owner_[static_cast<std::size_t>(v)] = u;
    for (const int x : adj1_[static_cast<std::size_t>(u)]) --unplaced_neighbours_[static_cast<std::size_t>(x)];
  }

  void unassign(int u, int v) {
    image_[static_cast<std::size_t>(u)] = kFree;
    owner_[static_cast<std::size_t>(v)] = kFree;
    for (const int x : adj1_[static_cast<std::size_t>(u)]) ++unplaced_neighbours_[static_cast<std::size_t>(x)];
  }

  // Routes to_route[i..] (links from u to placed neighbours), then continues with the next placement.
  bool route(int u, const std::vector<std::pair<int, int>>& to_route, std::size_t i) {
    if (i == to_route.size()) {
      const int next = choose_next();
      if (next == -1) return true;
      if (next == -2) return false;
      return place(next);
    }
    const auto [x, link] = to_route[i];
    auto& path = paths_[static_cast<std::size_t>(link)];
    path.assign(1, image_[static_cast<std::size_t>(u)]);
    push_near(path.front());
    const bool found = extend(u, to_route, i, image_[static_cast<std::size_t>(x)]);
    if (!found) {  // on success extend() has already lifted this path from the chord counters
      pop_near(path.front());
      path.clear();
    }
    return found;
  }

  void push_near(int v) {
    for (const int w : adj2_[static_cast<std::size_t>(v)]) ++near_[static_cast<std::size_t>(w)];
  }
  void pop_near(int v) {
    for (const int w : adj2_[static_cast<std::size_t>(v)]) --near_[static_cast<std::size_t>(w)];
  }

  // Extends the path of to_route[i] (its last vertex is the tip) towards `target` through free vertices.
  bool extend(int u, const std::vector<std::pair<int, int>>& to_route, std::size_t i, int target) {
    if (!tick()) return false;
    auto& path = paths_[static_cast<std::size_t>(to_route[i].second)];
    const int tip = path.back();
    if (sorted_contains(adj2_[static_cast<std::size_t>(tip)], target)) {
      // Dominance: finishing here uses a subset of the vertices of any longer completion. The chord counters
      // describe the path being routed only, so this path's share is lifted while the next links are routed.
      log(Step::finish, static_cast<std::size_t>(to_route[i].second));
      path.push_back(target);
      for (std::size_t k = 0; k + 1 < path.size(); ++k) pop_near(path[k]);
      if (route(u, to_route, i + 1)) return true;
      for (std::size_t k = 0; k + 1 < path.size(); ++k) push_near(path[k]);
      path.pop_back();
      return false;
    }
    std::vector<int> dist;
    free_distances(target, dist);
    std::vector<std::pair<int, int>> steps;
    for (const int w : adj2_[static_cast<std::size_t>(tip)]) {
      // near_[w] == 1: w touches only the tip among the path's vertices (chordless).
      if (is_free(w) && near_[static_cast<std::size_t>(w)] == 1 && dist[static_cast<std::size_t>(w)] != kUnreached)
        steps.emplace_back(dist[static_cast<std::size_t>(w)], w);
    }
    std::sort(steps.begin(), steps.end());
    log(Step::route, static_cast<std::size_t>(to_route[i].second));
    for (const auto& [d, w] : steps) {
      (void)d;
      log(Step::via, static_cast<std::size_t>(w));
      owner_[static_cast<std::size_t>(w)] = kInterior;
      path.push_back(w);
      push_near(w);
      const bool found = extend(u, to_route, i, target);
      if (found) return true;
      pop_near(w);
      path.pop_back();
      owner_[static_cast<std::size_t>(w)] = kFree;
      if (stopped_) return false;
    }
    log(Step::done);
    return false;
  }

  proofs::EmbeddingWitness witness() const {
    // Paths are routed from the later-placed end; witness_from turns them to run from h(a) to h(b).
    return witness_from(sub_, image_, paths_);
  }

  std::vector<int> image_;                                    // S1 vertex -> S2 vertex, or kFree
  std::vector<int> unplaced_neighbours_;                      // per S1 vertex
  std::vector<std::vector<std::pair<int, int>>> link_index_;  // per S1 vertex: (neighbour, link index)
  std::vector<std::vector<int>> paths_;                       // per S1 link, from the later-placed end
  std::vector<int> near_;       // per S2 vertex: path vertices adjacent to it (current path)
  std::vector<int> component_;  // free components, labelled by choose_next()
  bool full_check_ = true;
  std::uint64_t nodes_ = 0;
  bool stopped_ = false;
  std::string stop_reason_;
  std::vector<proofs::SearchStep> log_;  // the proof log of a no (docs/design/embedding.md "search")
  bool log_full_ = false;
};

}  // namespace

StageOutcome exact_search(const graph::Design& sub, const graph::Design& super, const StageLimits& limits) {
  return Search(sub, super, limits).run();
}

}  // namespace mrs::embedding::detail
