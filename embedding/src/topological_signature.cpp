// SPDX-License-Identifier: BSD-3-Clause
// The topological search's function-distance tie-break (topological_signature.hpp).

#include "topological_signature.hpp"

#include <algorithm>
#include <cstdlib>
#include <deque>

namespace mrs::embedding::detail {
namespace {

// A distance no module is from a function module (another component) counts this much, so that the sums stay small.
constexpr int kFar = 64;

// 0-1 breadth-first distances from `source`, a step onto a module with skip[w] != 0 costing 0, capped at kFar.
std::vector<int> skip_distances(const Adjacency& adj, const std::vector<char>& skip, std::size_t source) {
  std::vector<int> dist(adj.size(), kFar);
  dist[source] = 0;
  std::deque<std::size_t> work{source};
  while (!work.empty()) {
    const std::size_t x = work.front();
    work.pop_front();
    for (const int w : adj[x]) {
      const auto wi = static_cast<std::size_t>(w);
      const int cost = skip[wi] ? 0 : 1;
      if (dist[x] + cost >= dist[wi]) continue;
      dist[wi] = dist[x] + cost;
      if (cost == 0)
        work.push_front(wi);
      else
        work.push_back(wi);
    }
  }
  return dist;
}

}  // namespace

std::vector<std::uint8_t> signature_mismatch(const Adjacency& adj1, const Adjacency& adj2,
                                             const std::vector<char>& chain1, const std::vector<char>& plain2,
                                             const std::vector<int>& class_of_sub,
                                             const std::vector<std::vector<int>>& classes_of_super,
                                             std::size_t class_count, std::size_t max_pairs) {
  const std::size_t n1 = adj1.size();
  const std::size_t n2 = adj2.size();
  if (class_count == 0 || n1 * n2 > max_pairs) return {};
  // far2[c][v]: the sorted distances from v to the super modules having class c (each such module's search once).
  std::vector<std::vector<std::vector<int>>> far2(class_count, std::vector<std::vector<int>>(n2));
  for (std::size_t y = 0; y < n2; ++y) {
    if (classes_of_super[y].empty()) continue;
    const std::vector<int> d = skip_distances(adj2, plain2, y);
    for (const int c : classes_of_super[y]) {
      for (std::size_t v = 0; v < n2; ++v) far2[static_cast<std::size_t>(c)][v].push_back(d[v]);
    }
  }
  for (auto& per_class : far2) {
    for (auto& list : per_class) std::sort(list.begin(), list.end());
  }
  // far1[c][u]: the sorted distances from u to the sub modules of class c.
  std::vector<std::vector<std::vector<int>>> far1(class_count, std::vector<std::vector<int>>(n1));
  for (std::size_t x = 0; x < n1; ++x) {
    if (class_of_sub[x] < 0) continue;
    const std::vector<int> d = skip_distances(adj1, chain1, x);
    for (std::size_t u = 0; u < n1; ++u) far1[static_cast<std::size_t>(class_of_sub[x])][u].push_back(d[u]);
  }
  for (auto& per_class : far1) {
    for (auto& list : per_class) std::sort(list.begin(), list.end());
  }
  std::vector<std::uint8_t> mismatch(n1 * n2, 0);
  for (std::size_t u = 0; u < n1; ++u) {
    for (std::size_t v = 0; v < n2; ++v) {
      int sum = 0;
      for (std::size_t c = 0; c < class_count; ++c) {
        const auto& a = far1[c][u];
        const auto& b = far2[c][v];
        for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) sum += std::abs(a[i] - b[i]);
      }
      mismatch[u * n2 + v] = static_cast<std::uint8_t>(std::min(sum, 255));
    }
  }
  return mismatch;
}

}  // namespace mrs::embedding::detail
