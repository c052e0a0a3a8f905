// The topological search of `auto` (issue 11 item 3): place every sub module on a super module, link by link
// prefer a direct super link, and fall back to a detour (a shortest path through free super modules) when no
// direct link is free. It is the monomorphism search with links allowed to stretch, which is what the catalogue
// pairs need: a small chair's function modules sit at other relative places than a large chair's, so a rigid or
// axis-stretched copy does not exist, but the small chair folds into the large one with a few rows stretched.
//
// Why not only branch vertices. The catalogue designs are thick polycubes: most modules have degree ≥ 3, so the
// branch vertices are nearly all the modules, and the degree-2 chains are short (legs, rims). Mapping every
// module with a detour fallback treats a chain like any other module and costs nothing extra: a degree-2 module
// whose two links both become paths is the same as routing its chain as one path.
//
// Search. State: image h(u) or none per sub module; per super module free, an image, or the interior of a path.
//  - Variable order: the unplaced module with the most placed neighbours (closes 4-cycles of the lattice as soon
//    as possible, so a wrong value fails early), ties to the fewest compatible super modules (rare functions
//    first), then higher degree; a new component starts at its rarest module.
//  - Values: free, compatible (functions ⊆, degree ≥) super modules v with enough usable exits (free neighbours
//    plus images of the module's placed neighbours ≥ its degree), reachable through free modules from the image
//    of every placed neighbour. Ordered by the sum of those free distances (a direct link counts 1: edge-first),
//    then, for lattice designs, by geometric resemblance (a sub link that continues a straight line of the sub
//    should continue the straight line of the images), then by a seeded random key; from the second run on a
//    little random noise is added to the distances so that runs explore detours.
//  - Routing: right after u ↦ v, every link to a placed neighbour x is routed by breadth-first search from v to
//    h(x) through free modules (direct links first); the interior modules are taken.
//  - Forward checks (necessary for any completion, used here only as pruning): a placed module with p unplaced
//    neighbours keeps p free neighbours; for every function set of the sub, the unplaced modules needing it are
//    at most the free super modules that have it.
//  - Restarts: a run is cut after a Luby sequence of failures (× kLubyUnit); the next run draws new random keys.
//
// Incomplete by design (one path per link, not every path): an exhausted or cut search is not a no, so the stage
// answers yes (a witness that decide() still sends through proofs::check_embedding) or nothing.
//
// Cost per search node: one breadth-first search of the free modules per placed neighbour, O(d·(|M2| + |L2|)),
// plus O(|M1|) for the variable choice. Memory O(|M1|·|M2|) bytes for the compatibility table.

#include "topological.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <random>
#include <string>
#include <tuple>
#include <vector>

namespace mrs::embedding::detail {
namespace {

using Clock = std::chrono::steady_clock;

constexpr int kFree = -1;
constexpr int kInterior = -2;
constexpr int kUnreached = std::numeric_limits<int>::max();
constexpr std::uint64_t kLubyUnit = 64;
// Above this many (sub, super) pairs the stage declines (its table would be large and its searches slow).
constexpr std::size_t kMaxPairs = 64'000'000;

std::uint64_t luby(std::uint64_t i) {
  for (std::uint64_t k = 1;; ++k) {
    const std::uint64_t full = (std::uint64_t{1} << k) - 1;
    if (i == full) return std::uint64_t{1} << (k - 1);
    if (i < full) return luby(i - ((std::uint64_t{1} << (k - 1)) - 1));
  }
}

using Adjacency = std::vector<std::vector<int>>;

Adjacency adjacency_of(const graph::Design& design) {
  Adjacency adj(design.module_count());
  for (std::size_t i = 0; i < design.module_count(); ++i) {
    for (const graph::ModuleId n : design.neighbours(graph::ModuleId{static_cast<std::uint32_t>(i)}))
      adj[i].push_back(static_cast<int>(n.value));
  }
  return adj;
}

enum class Run { found, failed, restart, limit };

class Topological {
public:
  Topological(const graph::Design& sub, const graph::Design& super, const TopologicalLimits& limits)
      : sub_(sub), super_(super), limits_(limits), adj1_(adjacency_of(sub)), adj2_(adjacency_of(super)),
        n1_(sub.module_count()), n2_(super.module_count()), rng_(limits.seed) {}

  TopologicalOutcome run() {
    TopologicalOutcome out;
    if (n1_ == 0 || n1_ > n2_ || n1_ * n2_ > kMaxPairs) {
      out.note = n1_ == 0 ? "nothing to place" : "outside the stage's size range";
      return out;
    }
    prepare();
    for (std::uint64_t r = 1;; ++r) {
      reset();
      const std::uint64_t nodes_before = nodes_;
      run_index_ = r - 1;
      failure_limit_ = luby(r) * kLubyUnit;
      failures_ = 0;
      const Run result = search();
      out.nodes = nodes_;
      out.restarts = r - 1;
      if (result == Run::found) {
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
  void prepare() {
    compatible_.assign(n1_ * n2_, 0);
    domain_size_.assign(n1_, 0);
    for (std::size_t u = 0; u < n1_; ++u) {
      const auto& fu = sub_.modules()[u].functions;
      for (std::size_t v = 0; v < n2_; ++v) {
        const bool ok = adj2_[v].size() >= adj1_[u].size() && fu.subset_of(super_.modules()[v].functions);
        compatible_[u * n2_ + v] = ok ? 1 : 0;
        domain_size_[u] += ok ? 1 : 0;
      }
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
    link_index_.assign(n1_, {});
    for (std::size_t i = 0; i < sub_.links().size(); ++i) {
      const auto& link = sub_.links()[i];
      link_index_[link.a.index()].emplace_back(static_cast<int>(link.b.value), static_cast<int>(i));
      link_index_[link.b.index()].emplace_back(static_cast<int>(link.a.value), static_cast<int>(i));
    }
    geometric_ = sub_.has_cells() && super_.has_cells();
    if (geometric_) {
      for (std::size_t u = 0; u < n1_; ++u) cell1_.push_back(*sub_.modules()[u].cell);
      for (std::size_t v = 0; v < n2_; ++v) cell2_.push_back(*super_.modules()[v].cell);
    }
    stamp_.assign(n2_, 0);
    dist_.assign(n2_, kUnreached);
    parent_.assign(n2_, -1);
  }

  void reset() {
    image_.assign(n1_, kFree);
    owner_.assign(n2_, kFree);
    placed_neighbours_.assign(n1_, 0);
    paths_.assign(sub_.links().size(), {});
    unplaced_of_class_.assign(class_functions_.size(), 0);
    free_of_class_.assign(class_functions_.size(), 0);
    for (std::size_t u = 0; u < n1_; ++u)
      if (class_of_[u] >= 0) ++unplaced_of_class_[static_cast<std::size_t>(class_of_[u])];
    for (std::size_t v = 0; v < n2_; ++v)
      for (const int c : classes_of_super_[v]) ++free_of_class_[static_cast<std::size_t>(c)];
    placed_ = 0;
  }

  bool tick() {
    ++nodes_;
    if (nodes_ > limits_.node_limit) {
      stop_reason_ = "node limit reached";
      return false;
    }
    if (limits_.deadline && (nodes_ & 63U) == 1 && Clock::now() >= *limits_.deadline) {
      stop_reason_ = "time limit reached";
      return false;
    }
    return true;
  }

  bool compatible(std::size_t u, std::size_t v) const { return compatible_[u * n2_ + v] != 0; }
  bool is_free(int v) const { return owner_[static_cast<std::size_t>(v)] == kFree; }

  void take(int v, int what) {
    owner_[static_cast<std::size_t>(v)] = what;
    for (const int c : classes_of_super_[static_cast<std::size_t>(v)]) --free_of_class_[static_cast<std::size_t>(c)];
  }
  void release(int v) {
    owner_[static_cast<std::size_t>(v)] = kFree;
    for (const int c : classes_of_super_[static_cast<std::size_t>(v)]) ++free_of_class_[static_cast<std::size_t>(c)];
  }

  // The next module to place, or -1 when all are placed.
  int choose() const {
    int best = -1;
    for (std::size_t u = 0; u < n1_; ++u) {
      if (image_[u] != kFree) continue;
      if (best < 0) {
        best = static_cast<int>(u);
        continue;
      }
      const auto b = static_cast<std::size_t>(best);
      const auto key = [&](std::size_t w) {
        return std::make_tuple(placed_neighbours_[w], -static_cast<long>(domain_size_[w]),
                               static_cast<long>(adj1_[w].size()));
      };
      if (key(u) > key(b)) best = static_cast<int>(u);
    }
    return best;
  }

  // Breadth-first distances from `source` through free modules into dist (stamped: only valid where stamp_ ==
  // current). The source itself may be taken.
  void free_bfs(int source, std::vector<int>& dist) {
    dist.assign(n2_, kUnreached);
    dist[static_cast<std::size_t>(source)] = 0;
    queue_.assign(1, source);
    for (std::size_t head = 0; head < queue_.size(); ++head) {
      const int x = queue_[head];
      for (const int w : adj2_[static_cast<std::size_t>(x)]) {
        const auto wi = static_cast<std::size_t>(w);
        if (owner_[wi] == kFree && dist[wi] == kUnreached) {
          dist[wi] = dist[static_cast<std::size_t>(x)] + 1;
          queue_.push_back(w);
        }
      }
    }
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

  struct Candidate {
    long key;
    int v;
  };

  void candidates(std::size_t u, std::vector<Candidate>& out) {
    out.clear();
    std::vector<int> anchors;
    for (const int x : adj1_[u]) {
      if (image_[static_cast<std::size_t>(x)] >= 0) anchors.push_back(image_[static_cast<std::size_t>(x)]);
    }
    std::vector<std::vector<int>> dists(anchors.size());
    for (std::size_t k = 0; k < anchors.size(); ++k) free_bfs(anchors[k], dists[k]);
    const long noise = run_index_ == 0 ? 0 : 3;
    std::uniform_int_distribution<long> jitter(0, 1023);
    for (std::size_t v = 0; v < n2_; ++v) {
      if (owner_[v] != kFree || !compatible(u, v)) continue;
      long total = 0;
      bool reachable = true;
      for (std::size_t k = 0; k < anchors.size() && reachable; ++k) {
        if (dists[k][v] == kUnreached) reachable = false;
        total += dists[k][v];
      }
      if (!reachable) continue;
      std::size_t exits = 0;
      for (const int w : adj2_[v]) {
        if (is_free(w) || std::find(anchors.begin(), anchors.end(), w) != anchors.end()) ++exits;
      }
      if (exits < adj1_[u].size()) continue;
      long key = total * 4 - resemblance(u, v) * 2;
      if (noise > 0) key += std::uniform_int_distribution<long>(0, noise * 4)(rng_);
      out.push_back({key * 1024 + jitter(rng_), static_cast<int>(v)});
    }
    std::sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) { return a.key < b.key; });
  }

  // A shortest path from `from` to `to` through free modules (both ends taken), or empty.
  std::vector<int> shortest_path(int from, int to) {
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
        if (w == to && x != from) {
          std::vector<int> path{to};
          for (int p = x; p >= 0; p = parent_[static_cast<std::size_t>(p)]) path.push_back(p);
          std::reverse(path.begin(), path.end());
          return path;
        }
        if (owner_[wi] != kFree) continue;
        stamp_[wi] = generation_;
        parent_[wi] = x;
        queue_.push_back(w);
      }
    }
    return {};
  }

  void assign(std::size_t u, int v) {
    image_[u] = v;
    take(v, static_cast<int>(u));
    for (const int x : adj1_[u]) ++placed_neighbours_[static_cast<std::size_t>(x)];
    if (class_of_[u] >= 0) --unplaced_of_class_[static_cast<std::size_t>(class_of_[u])];
    ++placed_;
  }
  void unassign(std::size_t u) {
    release(image_[u]);
    image_[u] = kFree;
    for (const int x : adj1_[u]) --placed_neighbours_[static_cast<std::size_t>(x)];
    if (class_of_[u] >= 0) ++unplaced_of_class_[static_cast<std::size_t>(class_of_[u])];
    --placed_;
  }

  // Routes every link of u to a placed neighbour; on failure undoes what it routed.
  bool route_links(std::size_t u, std::vector<int>& routed) {
    routed.clear();
    // Direct links first, so that a detour does not take a module a direct link needs.
    std::vector<std::pair<int, int>> todo;  // (0 direct / 1 detour, link)
    for (const auto& [x, link] : link_index_[u]) {
      const int hx = image_[static_cast<std::size_t>(x)];
      if (hx < 0) continue;
      const auto& n = adj2_[static_cast<std::size_t>(image_[u])];
      todo.emplace_back(std::find(n.begin(), n.end(), hx) != n.end() ? 0 : 1, link);
    }
    std::sort(todo.begin(), todo.end());
    for (const auto& [kind, link] : todo) {
      (void)kind;
      const auto& l = sub_.links()[static_cast<std::size_t>(link)];
      const int other = static_cast<int>(l.a.index() == u ? l.b.value : l.a.value);
      std::vector<int> path = shortest_path(image_[u], image_[static_cast<std::size_t>(other)]);
      if (path.empty()) {
        unroute(routed);
        return false;
      }
      for (std::size_t k = 1; k + 1 < path.size(); ++k) take(path[k], kInterior);
      paths_[static_cast<std::size_t>(link)] = std::move(path);
      routed.push_back(link);
    }
    return true;
  }

  void unroute(const std::vector<int>& routed) {
    for (const int link : routed) {
      auto& path = paths_[static_cast<std::size_t>(link)];
      for (std::size_t k = 1; k + 1 < path.size(); ++k) release(path[k]);
      path.clear();
    }
  }

  bool forward_ok() const {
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
    return true;
  }

  Run search() {
    const int next = choose();
    if (next < 0) return Run::found;
    const auto u = static_cast<std::size_t>(next);
    std::vector<Candidate> values;
    candidates(u, values);
    std::vector<int> routed;
    for (const Candidate& c : values) {
      if (!tick()) return Run::limit;
      assign(u, c.v);
      if (route_links(u, routed)) {
        if (forward_ok()) {
          const Run r = search();
          if (r == Run::found) return r;
          if (r != Run::failed) {
            unroute(routed);
            unassign(u);
            return r;
          }
        }
        unroute(routed);
      }
      unassign(u);
    }
    if (++failures_ > failure_limit_) return Run::restart;
    return Run::failed;
  }

  proofs::EmbeddingWitness witness() const {
    proofs::EmbeddingWitness w;
    for (std::size_t u = 0; u < n1_; ++u) w.image.push_back(graph::ModuleId{static_cast<std::uint32_t>(image_[u])});
    for (std::size_t i = 0; i < sub_.links().size(); ++i) {
      const auto& link = sub_.links()[i];
      std::vector<graph::ModuleId> path;
      for (const int v : paths_[i]) path.push_back(graph::ModuleId{static_cast<std::uint32_t>(v)});
      if (!path.empty() && path.front().index() != static_cast<std::size_t>(image_[link.a.index()]))
        std::reverse(path.begin(), path.end());
      w.paths.push_back(proofs::LinkPath{link.a, link.b, std::move(path)});
    }
    return w;
  }

  const graph::Design& sub_;
  const graph::Design& super_;
  const TopologicalLimits& limits_;
  Adjacency adj1_;
  Adjacency adj2_;
  std::size_t n1_;
  std::size_t n2_;
  std::mt19937_64 rng_;
  std::vector<char> compatible_;
  std::vector<std::size_t> domain_size_;
  std::vector<int> class_of_;
  std::vector<const graph::FunctionSet*> class_functions_;
  std::vector<std::vector<int>> classes_of_super_;
  std::vector<std::vector<std::pair<int, int>>> link_index_;
  bool geometric_ = false;
  std::vector<graph::Cell> cell1_;
  std::vector<graph::Cell> cell2_;
  std::vector<int> image_;
  std::vector<int> owner_;
  std::vector<int> placed_neighbours_;
  std::vector<std::vector<int>> paths_;
  std::vector<int> unplaced_of_class_;
  std::vector<int> free_of_class_;
  std::vector<std::uint32_t> stamp_;
  std::uint32_t generation_ = 0;
  std::vector<int> dist_;
  std::vector<int> parent_;
  std::vector<int> queue_;
  std::size_t placed_ = 0;
  std::uint64_t nodes_ = 0;
  std::uint64_t run_index_ = 0;
  std::uint64_t failures_ = 0;
  std::uint64_t failure_limit_ = 0;
  std::string stop_reason_;
};

}  // namespace

TopologicalOutcome find_topological_embedding(const graph::Design& sub, const graph::Design& super,
                                              const TopologicalLimits& limits) {
  return Topological(sub, super, limits).run();
}

}  // namespace mrs::embedding::detail
