// SPDX-License-Identifier: BSD-3-Clause
// embedding/src/adjacency.hpp (private to embedding/): a design's neighbour lists as plain ints, the form the
// searches (exact, topological, exit condition) index by module, the pair and compatibility table the exact and
// topological searches share, and the witness those searches return.
#pragma once

#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "mrs/graph/design.hpp"
#include "mrs/proofs/embedding_witness.hpp"
#include "stage.hpp"

namespace mrs::embedding::detail {

using Adjacency = std::vector<std::vector<int>>;

/// The owner of a super module that no sub module images and no path runs through (SearchPair::owner_).
constexpr int kFree = -1;
/// A breadth-first distance not reached.
constexpr int kUnreached = std::numeric_limits<int>::max();

inline Adjacency adjacency_of(const graph::Design& design) {
  Adjacency adj(design.module_count());
  for (std::size_t i = 0; i < design.module_count(); ++i) {
    for (const graph::ModuleId n : design.neighbours(graph::ModuleId{static_cast<std::uint32_t>(i)}))
      adj[i].push_back(static_cast<int>(n.value));
  }
  return adj;
}

/// The pair a search on int ids works on: both designs, the stage's limits, their neighbour lists and sizes, the
/// compatibility table (u may image to v: functions(u) ⊆ functions(v) and deg(v) ≥ deg(u)), and who holds each super
/// module with the breadth-first searches over the free ones. The exact and the topological search derive from it.
class SearchPair {
 protected:
  SearchPair(const graph::Design& sub, const graph::Design& super, const StageLimits& limits)
      : sub_(sub),
        super_(super),
        limits_(limits),
        adj1_(adjacency_of(sub)),
        adj2_(adjacency_of(super)),
        n1_(sub.module_count()),
        n2_(super.module_count()) {}

  /// Fills the compatibility table row by row, O(|M1|·|M2|) subset tests; false when the deadline passed first
  /// (polled every 16 rows).
  bool compute_compatibility() {
    compatible_.assign(n1_ * n2_, 0);
    for (std::size_t u = 0; u < n1_; ++u) {
      if (u % 16 == 0 && limits_.past_deadline()) return false;
      const auto& fu = sub_.modules()[u].functions;
      for (std::size_t v = 0; v < n2_; ++v) {
        compatible_[u * n2_ + v] =
            adj2_[v].size() >= adj1_[u].size() && fu.subset_of(super_.modules()[v].functions) ? 1 : 0;
      }
    }
    return true;
  }

  [[nodiscard]] bool compatible(std::size_t u, std::size_t v) const { return compatible_[u * n2_ + v] != 0; }

  [[nodiscard]] bool is_free(int v) const { return owner_[static_cast<std::size_t>(v)] == kFree; }

  /// Breadth-first distances from `source` through free super modules into `dist` (kUnreached elsewhere); the
  /// source itself may be taken. O(|M2| + |L2|).
  void free_distances(int source, std::vector<int>& dist) {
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

  /// A shortest path from `from` to `to` through free modules, read off `dist` (free distances from `to`, taken when
  /// the free modules were a superset of today's): from `from`, step to a free neighbour one closer, down to `to`.
  /// Such a path has dist[from] links, and no path through today's free modules is shorter, so it is a shortest
  /// path; empty when a step finds no free neighbour (a module taken since), and the caller searches afresh. The
  /// chair 30 into chair 100 probe spent 40 % of its instructions in breadth-first searches that this replaces.
  std::vector<int> descend_path(int from, int to, const std::vector<int>& dist) const {
    const int length = dist[static_cast<std::size_t>(from)];
    if (length == kUnreached || length < 1) return {};
    std::vector<int> path{from};
    path.reserve(static_cast<std::size_t>(length) + 1);
    for (int d = length - 1; d > 0; --d) {
      const int x = path.back();
      int next = -1;
      for (const int w : adj2_[static_cast<std::size_t>(x)]) {
        const auto wi = static_cast<std::size_t>(w);
        if (owner_[wi] == kFree && dist[wi] == d) {
          next = w;
          break;
        }
      }
      if (next < 0) return {};
      path.push_back(next);
    }
    const auto& last = adj2_[static_cast<std::size_t>(path.back())];
    if (std::find(last.begin(), last.end(), to) == last.end()) return {};
    path.push_back(to);
    return path;
  }

  /// Labels the components of the subgraph the free super modules induce, 0, 1, ... into `component` (-1 for a
  /// taken module); returns their number. O(|M2| + |L2|).
  int label_free_components(std::vector<int>& component) {
    component.assign(n2_, -1);
    int count = 0;
    for (std::size_t s = 0; s < n2_; ++s) {
      if (owner_[s] != kFree || component[s] >= 0) continue;
      component[s] = count;
      queue_.assign(1, static_cast<int>(s));
      for (std::size_t head = 0; head < queue_.size(); ++head) {
        for (const int w : adj2_[static_cast<std::size_t>(queue_[head])]) {
          const auto wi = static_cast<std::size_t>(w);
          if (owner_[wi] == kFree && component[wi] < 0) {
            component[wi] = count;
            queue_.push_back(w);
          }
        }
      }
      ++count;
    }
    return count;
  }

  const graph::Design& sub_;
  const graph::Design& super_;
  const StageLimits& limits_;
  Adjacency adj1_;
  Adjacency adj2_;
  std::size_t n1_;
  std::size_t n2_;
  std::vector<char> compatible_;  // u * n2_ + v: 1 when sub module u may image to super module v
  std::vector<int> owner_;        // per super module: the sub module it images, kFree, or the search's own marks
  std::vector<int> queue_;        // the breadth-first searches' queue
};

/// The witness of a search that works on int ids: `image[u]` for each sub module, `paths[i]` for sub link i in
/// either direction (turned so that it runs from h(a) to h(b)).
inline proofs::EmbeddingWitness witness_from(const graph::Design& sub, const std::vector<int>& image,
                                             const std::vector<std::vector<int>>& paths) {
  proofs::EmbeddingWitness w;
  for (const int v : image) w.image.push_back(graph::ModuleId{static_cast<std::uint32_t>(v)});
  for (std::size_t i = 0; i < sub.links().size(); ++i) {
    const auto& link = sub.links()[i];
    std::vector<graph::ModuleId> path;
    for (const int v : paths[i]) path.push_back(graph::ModuleId{static_cast<std::uint32_t>(v)});
    if (!path.empty() && path.front().index() != static_cast<std::size_t>(image[link.a.index()]))
      std::reverse(path.begin(), path.end());
    w.paths.push_back(proofs::LinkPath{link.a, link.b, std::move(path)});
  }
  return w;
}

}  // namespace mrs::embedding::detail
